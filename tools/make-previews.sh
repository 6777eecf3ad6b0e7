#!/usr/bin/env bash
# Renders docs/previews/: the default scenario's first frame under every lighting preset, the README's
# pictures. All previews share one white level so the presets compare by brightness.
set -euo pipefail
cd "$(dirname "$0")/.."
leosim=${LEOSIM:-./build/release/tools/leosim}
mkdir -p docs/previews
for p in colocated_only colocated_earthshine colocated_sun sun_only no_light; do
  "$leosim" render "configs/scenarios/matrix/approach__${p}.yaml" --time 0 --spp 64 --white-cd-m2 2000 \
    --out "/tmp/leosim_preview_${p}.exr" --preview "docs/previews/${p}.png"
done
