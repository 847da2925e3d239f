#!/usr/bin/env bash
# Renders every method and mode of the effect on five inputs (two Blender fixtures, three
# scene renders with terrain), OpenCL and reference, seed 7, plus every r_ssao_quality level.
# Two builds' renders, compared file by file, say whether a change kept the output
# bit-identical.
#   scripts/render-every-mode.sh SSAO_BINARY OUT_DIR
#   scripts/render-every-mode.sh --compare DIR_A DIR_B     (lists the files that differ)
set -euo pipefail
if [ "${1:-}" = --compare ]; then
  a=$2 b=$3 n=0 differ=0
  for f in "$a"/*.exr; do
    n=$((n + 1))
    cmp -s "$f" "$b/$(basename "$f")" || { differ=$((differ + 1)); echo "differs: $(basename "$f")"; }
  done
  echo "$differ of $n differ"
  [ "$differ" = 0 ]
  exit
fi
[ $# = 2 ] || { echo "usage: $0 SSAO_BINARY OUT_DIR | --compare DIR_A DIR_B" >&2; exit 2; }
bin=$(realpath "$1") out=$2 data=$(cd "$(dirname "$0")/../data" && pwd)
mkdir -p "$out/inputs"
for s in coarse_terrain terrain_rocks contact; do  # the same scene render for every build
  [ -f "$out/inputs/$s.exr" ] ||
    "$bin" scene "$data/scenes/$s.json" -o "$out/inputs/$s.exr" --width 320 --height 180 --spp 4 >/dev/null
done
for device in "" reference; do
  for in in "$data/blender/sphere_on_floor.exr" "$data/blender/pillars_wall.exr" \
            "$out/inputs/coarse_terrain.exr" "$out/inputs/terrain_rocks.exr" "$out/inputs/contact.exr"; do
    b=$(basename "$in" .exr) extra=() dds="0"
    case $b in coarse_terrain|terrain_rocks) extra=(--terrain-depth terrain.Z) dds="0 1" ;; esac
    [ -n "$device" ] && extra+=(--device reference)
    for m in 1 2 3; do for h in 0 1; do for o in 0 1; do for dd in $dds; do
      "$bin" render "$in" -o "$out/${b}_m${m}h${h}o${o}d${dd}${device:+_ref}.exr" "${extra[@]}" \
        --set r_ssao_method=$m --set r_half_scale_ssao=$h --set r_optimized_ssao=$o \
        --set r_double_depth_ssao=$dd --seed 7
    done; done; done; done
    for q in 0 1 2 3 4; do
      "$bin" render "$in" -o "$out/${b}_q$q${device:+_ref}.exr" "${extra[@]}" --set r_ssao_quality=$q
    done
    [ -n "$device" ] && break  # the reference: the first input only
  done
done
"$bin" render "$data/depth_only/sphere_on_floor_depth.exr" --fov-x 60 -o "$out/depth_only.exr"
