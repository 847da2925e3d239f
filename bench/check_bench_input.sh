#!/usr/bin/env bash
# ssao_bench --input: a G-buffer of one's own is timed at its size with its camera, and a file
# that cannot be read is a one-line error naming it.
#   bench/check_bench_input.sh SSAO_BENCH IN.exr
set -euo pipefail
bench=$1 input=$2
out=$("$bench" --input "$input" --repeat 1 --warmup 0)
grep -q "^frame: $input, [0-9]*x[0-9]*," <<<"$out" || { echo "no frame line for $input: $out" >&2; exit 1; }
grep -q "^ *raycast  [0-9.]* ms$" <<<"$out" || { echo "no raycast time: $out" >&2; exit 1; }
grep -q "^ *tiles  [0-9.]* ms$" <<<"$out" || { echo "no tiles time: $out" >&2; exit 1; }
missing=$(mktemp -u).exr
if err=$("$bench" --input "$missing" --repeat 1 --warmup 0 2>&1); then
  echo "a missing input did not fail: $err" >&2
  exit 1
fi
[ "$(wc -l <<<"$err")" -eq 1 ] && grep -q "$missing" <<<"$err" ||
  { echo "not a one-line error naming the file: $err" >&2; exit 1; }
echo "ssao_bench --input: ok"
