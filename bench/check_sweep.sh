#!/usr/bin/env bash
# Runs `ssao_sweep --quick` into a temporary directory and checks what it wrote: sweep.csv,
# sweep.json and every chart as PNG and SVG; one CSV row per configuration (the names of
# `ssao_sweep --quick --list`, in order) and a finite number in every numeric field.
#   check_sweep.sh SSAO_SWEEP
set -euo pipefail
sweep=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$sweep" --quick --out "$out" > "$out/summary.txt"

fail() { echo "check_sweep: $*" >&2; exit 1; }
for f in sweep.csv sweep.json pareto.png pareto.svg passes.png passes.svg scaling.png scaling.svg; do
  [ -s "$out/$f" ] || fail "$f is missing or empty"
done
grep -q '"configurations"' "$out/sweep.json" || fail "sweep.json has no configurations"

"$sweep" --quick --list > "$out/expected.txt"
tail -n +2 "$out/sweep.csv" | cut -d, -f1 > "$out/rows.txt"
diff "$out/expected.txt" "$out/rows.txt" > /dev/null ||
  fail "the CSV rows are not the configurations: $(diff "$out/expected.txt" "$out/rows.txt" | head -5)"

# Fields 3.. are numbers: no nan, inf or empty fields.
awk -F, 'NR == 1 { columns = NF; next }
  NF != columns { printf "row %d has %d fields, the header %d\n", NR, NF, columns; bad = 1 }
  { for (i = 3; i <= NF; ++i)
      if ($i !~ /^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) {
        printf "row %d (%s), column %d: \"%s\" is not a finite number\n", NR, $1, i, $i; bad = 1 } }
  END { exit bad }' "$out/sweep.csv" || fail "sweep.csv has bad fields"
echo "check_sweep: $(wc -l < "$out/rows.txt") configurations, all outputs written"
