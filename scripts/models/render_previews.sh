#!/usr/bin/env bash
# Renders the preview images of every model with Glint itself:
#   assets/models/<name>/preview.png              lit view (automatic exposure)
#   assets/models/<name>/preview_false_colour.png same view, log radiance in false colour
#   assets/models/<name>/preview_parts.png        raster engine: parts in false colour, legend
#   assets/models/<name>/preview_overlay.png      raster engine: axes, Sun/observer, joints
# (--views-only: just the two raster views, seconds instead of minutes)
# Usage: scripts/models/render_previews.sh <glint-binary>   (from the repository root)
set -euo pipefail
GLINT="$1"
VIEWS_ONLY="${2:-}"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
export GLINT_ASSETS="$ROOT/assets"
# name | model or preset | Sun direction (B) | observer direction (B)
# (views near a glint of the specular bus/array so the mostly specular models are visible)
views=(
  "goes|goes8|0.45,1,0.25|0.15,1,-0.1"
  "envisat|envisat|0.3,0.6,1|-0.2,0.2,1"
  "boxwing|boxwing|0.3,1,0.3|0.4,1,-0.15"
  "rocket_stage|rocket_stage|1,0.3,0.4|1,1,0.25"
  "sphere|sphere|1,0,0|1,0.6,0.3"
  "plate|plate|0.3,0,1|-0.3,0.4,1"
  "cube|cube|1,0.6,0.8|0.6,1,0.7"
  "vgroove|vgroove|0.2,0.1,1|-0.3,0.3,1"
)
for v in "${views[@]}"; do
  IFS='|' read -r dir model sun obs <<<"$v"
  out="$ROOT/assets/models/$dir"
  for view in parts overlay; do
    "$GLINT" render --model "$model" --sun-dir "$sun" --obs-dir "$obs" --view $view --resolution 384 \
      --out "$out/preview_$view.png" >/dev/null
  done
  echo "$dir: sun $sun, observer $obs -> preview_parts.png, preview_overlay.png"
  [ "$VIEWS_ONLY" = "--views-only" ] && continue
  common=(render --model "$model" --sun-dir "$sun" --obs-dir "$obs" --spp 128 --resolution 384 --max-depth 4 --seed 1)
  "$GLINT" "${common[@]}" --out "$out/preview.png" >/dev/null
  "$GLINT" "${common[@]}" --false-colour --out "$out/preview_false_colour.png" >/dev/null
  echo "$dir: sun $sun, observer $obs -> preview.png, preview_false_colour.png"
done
