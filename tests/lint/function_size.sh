#!/usr/bin/env bash
# Every function in sim/ (the module that joins the others, where long functions grew before), and in
# the files named below, stays under 80 lines, counted by clang-tidy's readability-function-size on the build's own compile
# commands, so that each step reads at a glance (issue 19). clang-tidy counts from the line of the
# opening brace to that of the closing one: 78 is a function of 79 lines with its signature.
#   tests/lint/function_size.sh BUILD_DIR SOURCE_DIR [MAX_LINES]
set -euo pipefail
build=$1 src=$(cd "$2" && pwd) max=${3:-78}
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
if [ -z "$tidy" ]; then
  echo "function_size.sh: clang-tidy not found (tools/install-deps.sh installs clang-tidy-14)" >&2
  exit 1
fi
[ -f "$build/compile_commands.json" ] || { echo "function_size.sh: no $build/compile_commands.json" >&2; exit 1; }
# sim/ whole, and the files of the other modules whose long functions were split (the renderer's frame,
# the DVS pixel, the detector's region).
mapfile -t files < <({ find "$src/sim/src" -name '*.cpp'; printf '%s\n' "$src/render/src/path_tracer.cpp" "$src/eventcam/src/dvs.cpp" \
  "$src/detect/src/pipeline.cpp"; } | sort)
config="{Checks: '-*,readability-function-size', CheckOptions: [{key: readability-function-size.LineThreshold, value: $max}]}"
out=$(printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet --config="$config" \
        --header-filter="^$src/sim/.*" 2>/dev/null | grep -E "warning: function .* exceeds|note: [0-9]+ lines" || true)
if [ -n "$out" ]; then
  echo "functions over $max lines:" >&2
  echo "$out" >&2
  exit 1
fi
echo "function_size.sh: ${#files[@]} files, every function within $max lines"
