# Sourced by the Slurm tests: starts munged, slurmctld and slurmd on this host with a generated
# slurm.conf under $1 (two CPUs, one partition), exports SLURM_CONF, and stops all three on exit.
# Returns 77 (the tests' "skipped") when the packages are missing or this is not root.
cluster_dir=$1
for program in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$program" > /dev/null || { echo "skipped: $program not installed (tools/install-deps.sh installs slurm-wlm and munge)"; exit 77; }
done
[ "$(id -u)" = 0 ] || { echo "skipped: slurmd must run as root"; exit 77; }
mkdir -p "$cluster_dir"/{munge,state,spool,log}
chmod 700 "$cluster_dir/munge"
# The node and the controller go by names and addresses that work on any machine: a clean root (a
# debootstrap image, a container) may have no /etc/hosts line for its own hostname, and a slurmd that
# looks itself up there logs "Unable to resolve" every second while the node never comes up.
node=leosimnode
# Ports of our own, so a cluster already on this machine is not disturbed.
port=$((20000 + RANDOM % 20000))
mungekey --create --keyfile="$cluster_dir/munge/munge.key" --force > /dev/null
munged --key-file="$cluster_dir/munge/munge.key" --socket="$cluster_dir/munge/munge.socket" \
  --pid-file="$cluster_dir/munge/munged.pid" --log-file="$cluster_dir/log/munged.log" --seed-file="$cluster_dir/munge/seed" --force
cat > "$cluster_dir/slurm.conf" <<CONF
ClusterName=leosimtest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$cluster_dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$cluster_dir/state
SlurmdSpoolDir=$cluster_dir/spool
SlurmctldPidFile=$cluster_dir/slurmctld.pid
SlurmdPidFile=$cluster_dir/slurmd.pid
SlurmctldLogFile=$cluster_dir/log/slurmctld.log
SlurmdLogFile=$cluster_dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$node NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=leosim Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$cluster_dir/slurm.conf
stop_cluster() {
  for pid_file in "$cluster_dir/slurmd.pid" "$cluster_dir/slurmctld.pid" "$cluster_dir/munge/munged.pid"; do
    [ -f "$pid_file" ] && kill "$(cat "$pid_file")" 2> /dev/null || true
  done
  sleep 1
}
trap stop_cluster EXIT
trap 'exit 1' TERM INT  # so that the EXIT trap stops the daemons when ctest times the test out
slurmctld -f "$SLURM_CONF" -i || { echo "skipped: slurmctld did not start"; cat "$cluster_dir/log/slurmctld.log"; exit 77; }
slurmd -f "$SLURM_CONF" -N "$node" || { echo "skipped: slurmd did not start"; cat "$cluster_dir/log/slurmd.log"; exit 77; }
# A client command that cannot reach the controller retries for minutes: each one is bounded.
node_up() { timeout 10 sinfo -h -o %t 2> /dev/null | grep -q -E '^(idle|mix|alloc)'; }
for _ in $(seq 30); do
  node_up && break
  sleep 1
done
node_up || { echo "skipped: the node did not come up in 30 s"; timeout 10 sinfo; tail -20 "$cluster_dir/log/slurmctld.log" "$cluster_dir/log/slurmd.log"; exit 77; }

# Waits until no job of ours is queued or running (at most $1 seconds).
wait_for_jobs() {
  for _ in $(seq "$1"); do
    [ -z "$(timeout 10 squeue -h -o %i || echo unreachable)" ] && return 0
    sleep 1
  done
  echo "jobs still queued after $1 s:"; timeout 10 squeue
  return 1
}
