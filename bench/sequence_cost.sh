#!/usr/bin/env bash
# The per-frame cost of a sequence beyond device time: N frames of a 640x360 Blender G-buffer
# (data/blender/sphere_on_floor.exr, hard-linked N times with its camera) rendered by one
# `ssao render` run, whose wall time per frame (the process's, start-up and first-frame
# compilation lookup included) is set against its device time per frame (the summary line's
# mean of the frames' kernel times).
#
#   bench/sequence_cost.sh SSAO_BINARY [FRAMES=100] [extra render options...]
set -euo pipefail
ssao=$1 frames=${2:-100}
shift $(( $# < 2 ? $# : 2 ))
data=$(cd "$(dirname "$0")/../data/blender" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for f in $(seq 1 "$frames"); do
  n=$(printf %04d "$f")
  ln "$data/sphere_on_floor.exr" "$work/in.$n.exr" 2>/dev/null || cp "$data/sphere_on_floor.exr" "$work/in.$n.exr"
  cp "$data/sphere_on_floor.json" "$work/in.$n.json"
done
"$ssao" render "$work/in.0001.exr" -o "$work/warm.exr" "$@"  # the program cache, as on a farm node
start=$(date +%s%N)
"$ssao" render "$work/in.####.exr" -o "$work/out.####.exr" --frames "1-$frames" "$@" 2>"$work/log"
end=$(date +%s%N)
summary=$(tail -1 "$work/log")
echo "$summary"
device=$(sed -n 's/.* ms wall, \([0-9.]*\) ms device per frame done.*/\1/p' <<<"$summary")
[[ -n $device ]] || { echo "sequence_cost.sh: no summary with device time per frame" >&2; exit 1; }
awk -v ns=$((end - start)) -v n="$frames" -v device="$device" 'BEGIN {
  wall = ns / 1e6 / n
  printf "%d frames at 640x360: %.1f ms wall per frame (whole process), %.1f ms device per frame, ratio %.2f\n", n, wall, device, wall / device
}'
