#!/usr/bin/env bash
# Runs the kernel-vs-reference tests on tiny images under Oclgrind, which checks every kernel
# for out-of-bounds accesses, data races, uninitialised reads and API misuse. Oclgrind does not
# fail by itself: any line in its log fails this test.
#   oclgrind_check.sh TEST_BINARY LOG_FILE
set -euo pipefail
binary=$1
log=$2
rm -f "$log"
SSAO_DEVICE=oclgrind oclgrind --check-api --data-races --uninitialized --log "$log" \
  "$binary" --gtest_brief=1 \
  --gtest_filter='Sizes/*.*/1x1:Sizes/*.*/2x1:Sizes/*.*/1x9:Sizes/*.*/7x5:Sizes/*.*/64x32'
if [ -s "$log" ]; then
  echo "oclgrind reported problems (first lines of $log):" >&2
  head -n 20 "$log" >&2
  exit 1
fi
echo "oclgrind: no problems"
