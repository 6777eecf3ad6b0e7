#!/usr/bin/env bash
# Renders docs/previews/: the default scenario's first frame under every lighting preset, the README's
# pictures, and the same frame with each augmentation panel. All previews share one white level so
# they compare by brightness.
set -euo pipefail
cd "$(dirname "$0")/.."
leosim=${LEOSIM:-./build/release/tools/leosim}
mkdir -p docs/previews
for p in colocated_only colocated_earthshine colocated_sun sun_only no_light; do
  "$leosim" render "configs/scenarios/matrix/approach__${p}.yaml" --time 0 --spp 64 --max-depth 6 --white-cd-m2 2000 \
    --out "/tmp/leosim_preview_${p}.exr" --preview "docs/previews/${p}.png"
done
# The augmentation panels on the default scenario's mock-up, at the same white level.
for p in printed_checker white_paint kapton_tape fabric gold_foil noise; do
  cfg="/tmp/leosim_preview_aug_${p}.yaml"
  printf 'extends: [%s/configs/scenarios/default.yaml, %s/configs/presets/augmentation/%s.yaml]\n' "$PWD" "$PWD" "$p" > "$cfg"
  "$leosim" render "$cfg" --time 0 --spp 64 --max-depth 6 --white-cd-m2 2000 --out "/tmp/leosim_preview_aug_${p}.exr" --preview "docs/previews/augmentation_${p}.png"
done
