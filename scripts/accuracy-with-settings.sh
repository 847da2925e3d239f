#!/usr/bin/env bash
# The effect's error against ground truth over data/ for one choice of settings: every scene of
# data/scenes ray traced once (256 spp, kept in CACHE_DIR) and the Blender fixtures against
# Cycles' AO, each rendered by `ssao render` with neutral settings (RadiusExpandCoef=0; the
# scenes' Radius, Brightness, Contrast and DepthRange are already 1) and the given --set
# options, then compared. Prints one line per scene (RMSE, bias, MAE_open) and the means over
# the fine_ scenes, the others and all; the same arguments give the same figures.
#   scripts/accuracy-with-settings.sh SSAO_BINARY CACHE_DIR [--set NAME=VALUE ...]
# e.g. scripts/accuracy-with-settings.sh build/ssao /tmp/truth --set r_ssao_method=2
set -euo pipefail
ssao=$1 cache=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$cache"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for scene in "$root"/data/scenes/*.json; do
  name=$(basename "$scene" .json)
  [ -f "$cache/$name.exr" ] || "$ssao" scene "$scene" -o "$cache/$name.exr" --spp 256 >/dev/null
done
for fixture in "$root"/data/blender/*.exr; do
  name=blender_$(basename "$fixture" .exr)
  cp "$fixture" "$cache/$name.exr"
  cp "${fixture%.exr}.json" "$cache/$name.json"
done
for truth in "$cache"/*.exr; do
  name=$(basename "$truth" .exr)
  reference=AO.Y
  [[ $name == blender_* ]] && reference=ViewLayer.AO.R
  "$ssao" render "$truth" -o "$out/$name.exr" --set RadiusExpandCoef=0 "$@"
  "$ssao" compare "$out/$name.exr" "$truth" --ref-channel "$reference" |
    awk -v n="$name" '$1 == "rmse" {r = $2} $1 == "bias" {b = $5} $1 == "mae_open" {o = $5}
                      END {printf "%-28s %.4f %+.4f %.4f\n", n, r, b, o}'
done | awk '{print} $1 ~ /^fine_/ {f += $2; nf++; next} {o += $2; no++}
            END {printf "mean RMSE: fine %.4f (%d)  others %.4f (%d)  all %.4f (%d)\n",
                        f / nf, nf, o / no, no, (f + o) / (nf + no), nf + no}'
