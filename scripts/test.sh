#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs the whole test suite through ctest; then builds one
# other configuration into build-variant/ so that it keeps building, and checks its package.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export POCL_CACHE_DIR="$PWD/build/pocl-cache"
# A failed test gets one more run, as in tests/sanitize.sh: a fresh clone's run once segfaulted
# inside ProgramCache.DeviceRebuildsFromACorruptEntry, while it rebuilt a program from source
# and the test beside it compiled the same one into the same empty POCL_CACHE_DIR; 55 runs here,
# alone and side by side on an empty cache, did not reproduce it. A real failure fails both.
ctest --test-dir build --output-on-failure -j "$(nproc)" --repeat until-pass:2

# A shared libssao, no tests, the bench: the other side of each option setup.sh leaves at its
# default; its installed package goes through the same check as the static one.
cmake -S . -B build-variant -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
  -DSSAO_BUILD_TESTS=OFF -DSSAO_BUILD_BENCH=ON
cmake --build build-variant -j "$(nproc)"
tests/install_check.sh build-variant

# The suite again with AddressSanitizer and UndefinedBehaviorSanitizer (tests/sanitize.sh), then
# each fuzz target for 10 s (fuzz/run.sh).
tests/sanitize.sh
fuzz/run.sh 10
