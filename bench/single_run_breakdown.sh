#!/usr/bin/env bash
# Where the wall time of one `ssao render` goes: runs it RUNS times (each a fresh process, the
# program cache warm after the first) with --report, and prints the median of each wall-clock
# phase of the report, the kernels' device time and the process's whole wall time as the
# shell measures it (start to exit, the teardown included).
#
#   bench/single_run_breakdown.sh SSAO_BINARY IN.exr [RUNS=7] [extra render options...]
set -euo pipefail
ssao=$1 input=$2 runs=${3:-7}
shift $(( $# < 3 ? $# : 3 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$ssao" render "$input" -o "$work/warm.exr" "$@" >/dev/null  # fills the program cache
for i in $(seq "$runs"); do
  start=$(date +%s%N)
  "$ssao" render "$input" -o "$work/out.exr" --report "$work/r$i.json" "$@"
  end=$(date +%s%N)
  echo "$(( (end - start) / 1000 ))" >"$work/t$i"
done
python3 - "$work" "$runs" <<'PY'
import json, statistics, sys
work, runs = sys.argv[1], int(sys.argv[2])
reports = [json.load(open(f"{work}/r{i}.json")) for i in range(1, runs + 1)]
process = [int(open(f"{work}/t{i}").read()) / 1000 for i in range(1, runs + 1)]
median = statistics.median
print(f"{reports[0]['width']}x{reports[0]['height']} {reports[0]['device']}, median of {runs} runs (ms):")
for phase in reports[0]["wall_ms"]:
    print(f"  {phase:14s} {median(r['wall_ms'][phase] for r in reports):8.1f}")
print(f"  {'(in main)':14s} {median(r['total_wall_ms'] for r in reports):8.1f}")
print(f"  {'process':14s} {median(process):8.1f}   (shell: exec to exit)")
print(f"  device kernels {median(r['total_device_ms'] for r in reports):8.1f}   ({reports[0]['kernel_launch']})")
PY
