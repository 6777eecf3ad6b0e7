#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each from its seeds:
#   tests/fuzz/run.sh SECONDS [BUILD_DIR]        each target for SECONDS (CI's smoke: 5)
#   tests/fuzz/run.sh --runs N [BUILD_DIR]       each target for N executions (a campaign's shard)
# A campaign is sharded: each --runs shard goes on from the corpus the last one left, and appends a
# line (date, commit, target, executions, outcome) to BUILD_DIR/campaign.tsv; the line printed for
# a target adds up its shards since the corpus was seeded (the long run: 10^6 a target).
# Corpora grow in BUILD_DIR/corpus/TARGET (seeded from tests/fuzz/seeds/TARGET), findings land in
# BUILD_DIR/findings/. FUZZ_TARGETS="config gltf" runs only those. Prints one line per target: executions, and any finding; exit 1 on a finding,
# 77 (CTest's skip) where clang or libFuzzer is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [[ ${1:-} == --runs ]]; then limit=(-runs="$2"); shift 2; else limit=(-max_total_time="${1:-5}"); shift || true; fi
build=${1:-$here/../../build/fuzz}
cxx=$(command -v clang++-14 || command -v clang++ || true)
cc=$(command -v clang-14 || command -v clang || true)
if [[ -z $cxx || -z $cc ]] || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz: clang++ or libFuzzer (libclang-rt-14-dev) missing; skipped"
  exit 77
fi
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" >"$build.build.log" 2>&1 || { tail -30 "$build.build.log"; exit 1; }
mkdir -p "$build/findings"
found=0
for seeds in "$here"/seeds/*/; do
  target=$(basename "$seeds")
  [[ -n ${FUZZ_TARGETS:-} && " $FUZZ_TARGETS " != *" $target "* ]] && continue
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  cp -n "$seeds"* "$corpus"/ 2>/dev/null || true
  # libhdf5 allocates what a corrupt header claims before it reads that far (exabytes, or 16 GiB
  # for an object header): malloc fails there with NULL, or reserves memory never touched, and
  # libhdf5 reports the error. Under ASan every byte reserved costs shadow memory, and poisoning it
  # again when it is freed costs time (at a 256 MiB cap, half an events_h5 campaign's CPU went to
  # poisoning libhdf5's metadata-cache entries for headers claiming 64-256 MiB: 50 inputs/s a
  # worker), so allocations past 64 MiB fail as they would on a machine without overcommit (C's
  # malloc returns NULL; C++'s new still aborts, a finding): no reader allocates that much for an
  # input of a few kilobytes (the HDF5 reader's largest, a 2^20-row slab, is 32 MiB). The RSS limit
  # still catches memory really used. libhdf5's own leaks are suppressed (lsan.supp).
  export ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=64 LSAN_OPTIONS=suppressions=$here/lsan.supp
  # A campaign's shards leave ASan's reports unsymbolized: the bag readers' children that a corrupt
  # bag crashes (one input in 25) each had it start llvm-symbolizer for a report whose last line is
  # all the parent keeps. A finding's report is made again, symbolized, from its artifact (below).
  [[ ${limit[0]} == -runs=* ]] && ASAN_OPTIONS+=:symbolize=0
  # -timeout is the clock's, not the CPU's: generous, so that a campaign run at a low priority beside
  # builds is not stopped for waiting (each target bounds its own inputs' CPU time where it can).
  log="$build/findings/$target.log"
  if "$build/fuzz_$target" "$corpus" "${limit[@]}" -rss_limit_mb=4096 -timeout=600 -print_final_stats=1 \
      -artifact_prefix="$build/findings/$target-" >"$log" 2>&1; then status=ok; else status="FINDING (see $log)"; found=1; fi
  if [[ $status != ok && $ASAN_OPTIONS == *symbolize=0 ]]; then
    artifact=$(ls -t "$build/findings/$target-"* 2>/dev/null | grep -v '\.log$' | head -1 || true)
    [[ -n $artifact ]] && { echo "== $artifact again, symbolized"; ASAN_OPTIONS=${ASAN_OPTIONS%:symbolize=0} "$build/fuzz_$target" "$artifact" || true; } >>"$log" 2>&1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  if [[ ${limit[0]} == -runs=* ]]; then
    commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
    printf '%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$commit" "$target" "$runs" "${status%% *}" >>"$build/campaign.tsv"
    total=$(awk -F'\t' -v t="$target" '$3 == t { n += $4 } END { print n + 0 }' "$build/campaign.tsv")
    printf '%-16s %10s executions  %s  (campaign: %s)\n' "$target" "$runs" "$status" "$total"
  else
    printf '%-16s %10s executions  %s\n' "$target" "$runs" "$status"
  fi
done
exit $found
