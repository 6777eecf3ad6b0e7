#!/usr/bin/env bash
# Times `leosim events` end to end (process start to the event file written) on the default run's
# 307 EXR frames, rendering them first when DIR has none (about two minutes on 2 cores), then the
# emulator alone on the same frames. Prints each run's wall time and the median.
#   tools/bench-events.sh [DIR] [RUNS]     (default DIR runs/bench-events, RUNS 5)
set -euo pipefail
cd "$(dirname "$0")/.."
leosim=${LEOSIM:-./build/release/tools/leosim}
dir=${1:-runs/bench-events}
runs=${2:-5}
if [ ! -f "$dir/frames/timestamps.csv" ]; then
  "$leosim" run configs/benchmarks/events_default_run.yaml --out "$dir"
fi
times=()
for _ in $(seq "$runs"); do
  start=$(date +%s%N)
  "$leosim" -q events -i "$dir/frames" --sensor configs/scenarios/default.yaml --out "$dir/bench_events.h5" > "$dir/bench_events.log"
  end=$(date +%s%N)
  times+=($(((end - start) / 1000000)))
  echo "leosim events: ${times[-1]} ms"
done
echo "median of $runs: $(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p") ms; $(cut -c1-100 "$dir/bench_events.log")"
LEOSIM_EVENTS_BENCH_FRAMES="$dir/frames" ./build/release/tests/bench/leo_benchmarks --benchmark_filter=DvsDefaultRunFrames \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
