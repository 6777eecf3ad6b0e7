#!/usr/bin/env bash
# A real single-host Slurm cluster (munged, slurmctld, slurmd from Debian's slurm-wlm and munge),
# started and stopped here: a two-shard dataset and a two-shard lighting study submitted with
# `leosim slurm ... --submit` equal the single-process builds byte for byte, `leosim slurm status`
# reads the state from the folder, and an array task killed mid-shard and submitted again finishes
# the set with the same bytes. Exit 77 (skipped) where the cluster cannot be started.
#   tests/slurm/slurm_test.sh LEOSIM SOURCE_DIR
set -euo pipefail
leosim=$1
source_dir=$2
work=$(mktemp -d /tmp/leosim-slurm-test.XXXXXX)
cleanup_work() { rm -rf "$work"; }
source "$source_dir/tests/slurm/cluster.sh" "$work/cluster"
trap 'stop_cluster; cleanup_work' EXIT
cd "$work"

fail() { echo "FAIL: $*"; exit 1; }
# The files a user diffs: everything but the manifests and summaries (their wall-clock fields) and the Slurm folder.
same_tree() {
  local a=$1 b=$2 files other
  files=$(cd "$a" && find . -type f ! -path './slurm/*' ! -name manifest.json ! -name summary.json ! -path '*/.resume/*' | sort)
  [ -n "$files" ] || fail "$a holds no files"
  other=$(cd "$b" && find . -type f ! -path './slurm/*' ! -name manifest.json ! -name summary.json ! -path '*/.resume/*' | sort)
  [ "$files" = "$other" ] || fail "$a and $b hold different files: $(diff <(echo "$files") <(echo "$other") | grep '^[<>]' | tr '\n' ' ')"
  while read -r f; do cmp -s "$a/$f" "$b/$f" || fail "$a/$f differs from $b/$f"; done <<< "$files"
}

scenario=$source_dir/configs/scenarios/fly_around.yaml
quality="render_rate_hz: 100, time_sampling: fixed, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}, diffuse_filter_radius_px: 0"
cat > dataset.yaml <<CONF
dataset:
  events_per_window: 200
  held_out: none
  sequences:
    - {name: a, scenario: $scenario, start_s: 1.0, end_s: 1.15, $quality}
    - {name: b, scenario: $scenario, start_s: 2.0, end_s: 2.15, $quality}
    - {name: c, scenario: $scenario, start_s: 3.0, end_s: 3.15, $quality}
    - {name: d, scenario: $scenario, start_s: 4.0, end_s: 4.15, $quality}
CONF
cat > study.yaml <<CONF
study:
  scenario: $source_dir/configs/scenarios/default.yaml
  run: {start_s: 0.0, end_s: 0.01, samples_per_pixel: 1, max_depth: 1, adaptive_sampling: {enabled: false}, diffuse_filter_radius_px: 0}
  sun_azimuth_deg: [90, 180, 270]
  sun_elevation_deg: [30]
CONF

"$leosim" -q dataset dataset.yaml --out local/dataset --threads 1 > /dev/null
"$leosim" -q study lighting study.yaml --out local/study --threads 1 > /dev/null

timeout 60 "$leosim" -q slurm dataset dataset.yaml --out cluster/dataset --shards 2 --cpus-per-task 1 --submit | tee submit.log
timeout 60 "$leosim" -q slurm study study.yaml --out cluster/study --shards 2 --cpus-per-task 1 --submit | tee -a submit.log
grep -q "array job [0-9]* (2 tasks), finish job [0-9]*" submit.log || fail "no job ids printed"
wait_for_jobs 120
for job in dataset study; do
  "$leosim" -q slurm status "cluster/$job" > "status-$job.log"
  grep -q "2 of 2 shards finished, finish job done" "status-$job.log" || { cat "status-$job.log" cluster/$job/slurm/logs/*; fail "$job did not finish"; }
  same_tree "local/$job" "cluster/$job"
done
echo "two-shard dataset and study through Slurm equal the single-process builds"

# Kill array task 0 in its first sequence, then submit index 0 again.
timeout 60 "$leosim" -q slurm dataset dataset.yaml --out killed --shards 2 --cpus-per-task 1 --submit > submit-killed.log
array=$(sed -n 's/^array job \([0-9]*\).*/\1/p' submit-killed.log)
for _ in $(seq 200); do
  [ -f killed/slurm/state/shard-0.started ] && break
  sleep 0.1
done
[ -f killed/slurm/state/shard-0.started ] || fail "task 0 never started"
sleep 1
timeout 20 scancel "${array}_0"
wait_for_jobs 120
"$leosim" -q slurm status killed > status-killed.log
grep -q "shard 0/2: started, not finished" status-killed.log || { cat status-killed.log; fail "the killed task is not reported"; }
grep -q "sbatch --array=0 " status-killed.log || { cat status-killed.log; fail "no resubmit hint"; }
timeout 30 sbatch --array=0 killed/slurm/array.sbatch > /dev/null
wait_for_jobs 120
timeout 30 sbatch killed/slurm/finish.sbatch > /dev/null
wait_for_jobs 120
"$leosim" -q slurm status killed | grep -q "2 of 2 shards finished, finish job done" || fail "the resubmitted set did not finish"
same_tree local/dataset killed
echo "a task killed mid-shard and submitted again finishes the set with the same bytes"
