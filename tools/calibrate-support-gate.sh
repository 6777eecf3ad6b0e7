#!/usr/bin/env bash
# Chooses detect.refine.min_support for a model on sequences it never trained on (never on the
# benchmark): detects once with no gate, then for each gate drops the detections below it and
# scores what is left with `leosim eval`. Prints, per gate, the rings found in windows with the ring,
# the false rings in windows with it and without it. Resumable: a sequence already detected is kept.
#   tools/calibrate-support-gate.sh MODEL OUT SEQUENCE_DIR...   (GATES="0.3 0.35 0.4 0.45 0.5")
# A SEQUENCE_DIR holds events.h5 and labels.csv (a dataset's sequences/NAME, a run's folder).
set -euo pipefail
cd "$(dirname "$0")/.."
leosim=${LEOSIM:-./build/release/tools/leosim}
gates=${GATES:-0.3 0.35 0.4 0.45 0.5}
[ $# -ge 3 ] || { echo "usage: $0 MODEL OUT SEQUENCE_DIR..." >&2; exit 2; }
model=$(realpath "$1") out=$2
shift 2
mkdir -p "$out"
cat > "$out/no_gate.yaml" <<EOF
extends: [$(pwd)/configs/scenarios/default.yaml]
detect:
  model: $model
  refine:
    min_support: 0.0
EOF
for seq in "$@"; do
  name=$(basename "$seq")
  [ -f "$out/$name/detections.csv" ] && continue
  mkdir -p "$out/$name.part"
  "$leosim" -q detect --events "$seq/events.h5" --scenario "$out/no_gate.yaml" --out "$out/$name.part/detections.csv"
  cp "$seq/labels.csv" "$out/$name.part/labels.csv"
  mv "$out/$name.part" "$out/$name"
done
for gate in $gates; do
  found=0 visible=0 fp_visible=0 fp_absent=0 absent=0
  for seq in "$@"; do
    dir=$out/$(basename "$seq")
    mkdir -p "$dir/gate_$gate"
    awk -F, -v OFS=, -v gate="$gate" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; print; next }
      { if ($col["found"] == 1 && $col["support"] + 0 < gate) $col["found"] = 0; print }' \
      "$dir/detections.csv" > "$dir/gate_$gate/detections.csv"
    "$leosim" -q eval --detections "$dir/gate_$gate/detections.csv" --labels "$dir/labels.csv" --out "$dir/gate_$gate/eval" > /dev/null
    json=$(tr -d ' \n' < "$dir/gate_$gate/eval/evaluation.json")
    count() { grep -o "\"$1\":[0-9]*" <<< "$json" | head -1 | cut -d: -f2; }
    tp=$(count true_positives) vis=$(count visible_windows) fpv=$(count false_positives_visible)
    fpn=$(count false_positives_not_visible) nvis=$(count not_visible_windows)
    found=$((found + tp)) visible=$((visible + vis)) fp_visible=$((fp_visible + fpv)) fp_absent=$((fp_absent + fpn)) absent=$((absent + nvis))
  done
  awk -v g="$gate" -v f="$found" -v v="$visible" -v fv="$fp_visible" -v fa="$fp_absent" -v a="$absent" 'BEGIN {
    printf "min_support %s: rings found %d of %d (%.1f %%), false rings %d in those windows, %d of %d windows without the ring (%.1f %%)\n",
      g, f, v, v ? 100 * f / v : 0, fv, fa, a, a ? 100 * fa / a : 0 }'
done
