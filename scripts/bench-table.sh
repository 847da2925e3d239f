#!/usr/bin/env bash
# The speed table of the presets at 1920x1080: one column per ssao_bench binary given, the
# binaries taking turns config by config, so that a before/after comparison shares one run.
#   scripts/bench-table.sh [--device SELECTOR] [--repeat N] BENCH [BENCH...]
# Device time from OpenCL profiling events, median of N (default 9) after 2 warm-up frames.
set -euo pipefail
device=() repeat=9
while [ $# -gt 0 ]; do
  case $1 in
    --device) device=(--device "$2"); shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: $0 [--device SELECTOR] [--repeat N] BENCH [BENCH...]" >&2; exit 2; }

configs=(
  "Default|"
  "half scale|--set r_half_scale_ssao=1"
  "HQ (r_ssao_method=2)|--set r_ssao_method=2"
  "low (r_ssao_quality=1)|--set r_ssao_quality=1"
  "optimized randomization|--set r_optimized_ssao=1"
  "double depth|--set r_double_depth_ssao=1"
  "GTAO medium (r_ssao_method=3)|--set r_ssao_method=3"
)
# One row's figure: the total, or one kernel's time (blur: both directions and their tiles;
# raycast: with its first look and the look's tiles).
sum() { awk -v k="$2" '$1 ~ k {s += $2} END {if (NR) printf "%.2f\n", s}' <<<"$1"; }
figure() {  # figure OUTPUT WHAT
  case $2 in
    total) awk '/^  total/ {print $2}' <<<"$1" ;;
    blur) sum "$1" '^(blur_h|blur_v|shaded_tiles|blur_tiles)$' ;;
    raycast) sum "$1" '^(raycast|look|look_tiles|sample_tiles)$' ;;
    *) awk -v k="$2" '$1 == k {print $2}' <<<"$1" ;;
  esac
}

header="| preset |" rule="|---|"
for b in "$@"; do header+=" $(basename "$b") ms |"; rule+="---|"; done
echo "$header"
echo "$rule"
for c in "${configs[@]}"; do
  name=${c%%|*} args=${c#*|}
  row="| $name |" outputs=()
  for b in "$@"; do
    # shellcheck disable=SC2086  # args is a list of words
    outputs+=("$("$b" "${device[@]}" --repeat "$repeat" --warmup 2 $args)")
    row+=" $(figure "${outputs[-1]}" total) |"
  done
  echo "$row"
  [ "$name" = Default ] || continue
  for k in blur normals raycast; do  # the Default frame's kernels, from the same runs
    row="| Default: $k |"
    for out in "${outputs[@]}"; do row+=" $(figure "$out" "$k") |"; done
    echo "$row"
  done
done
