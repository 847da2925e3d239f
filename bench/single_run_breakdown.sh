#!/usr/bin/env bash
# Where the wall time of one `ssao render` goes: runs it RUNS times (each a fresh process, the
# program cache warm after the first) with --report, and prints the minimum and the median of
# each wall-clock phase of the report, of the kernels' device time and of the process's whole
# wall time as the shell measures it (start to exit, the teardown included). On a shared
# machine the minimum is the better estimate of what the run itself costs.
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
def stat(values):
    values = list(values)
    return f"{min(values):8.1f} {statistics.median(values):8.1f}"
print(f"{reports[0]['width']}x{reports[0]['height']} {reports[0]['device']}, {runs} runs (ms):")
print(f"  {'':14s} {'min':>8s} {'median':>8s}")
for phase in reports[0]["wall_ms"]:
    print(f"  {phase:14s} {stat(r['wall_ms'][phase] for r in reports)}")
print(f"  {'(in main)':14s} {stat(r['total_wall_ms'] for r in reports)}")
print(f"  {'process':14s} {stat(process)}   (shell: exec to exit)")
print(f"  device kernels {stat(r['total_device_ms'] for r in reports)}   ({reports[0]['kernel_launch']})")
PY
