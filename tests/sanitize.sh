#!/usr/bin/env bash
# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (-DSSAO_SANITIZE=ON)
# into build-asan/ and run through ctest: a memory error, a leak or undefined behaviour fails
# the test it happens in. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
# The kernels PoCL compiles do not depend on the host's instrumentation: share the caches of
# build/ when it is there (scripts/test.sh has just run its tests, so they hold every kernel).
cache_root="$PWD/build"
[ -d "$cache_root" ] || cache_root="$PWD/$build"
# -O1 and line tables only (-g1: enough for the sanitizers' reports) keep the build and the run
# short; no bench.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DSSAO_SANITIZE=ON -DSSAO_BUILD_BENCH=OFF -DSSAO_KERNEL_CACHE_ROOT="$cache_root" >/dev/null
cmake --build "$build" -j "$(nproc)"

export POCL_CACHE_DIR="$cache_root/pocl-cache"
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="${LSAN_OPTIONS:-}:suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:print_stacktrace=1"
# PoCL alone, the suite's device here. The ICD loader opens every driver it lists in every
# process that enumerates the platforms, and Mesa's two would fail tests that pass: Clover
# (mesa.icd) leaks 128 bytes from a library it unloads before the leak check, which no
# suppression can name, and with rusticl loaded LeakSanitizer's tracer crashes at exit
# (ProgramCache.DeviceRebuildsFromACorruptEntry, every run).
vendors="$PWD/$build/opencl-vendors"
rm -rf "$vendors" && mkdir -p "$vendors"
if [ -e /etc/OpenCL/vendors/pocl.icd ]; then cp /etc/OpenCL/vendors/pocl.icd "$vendors/"; fi
export OCL_ICD_VENDORS="$vendors"
# Not under the sanitizers: the Oclgrind test (it runs the suite inside Oclgrind's own binary);
# the installed-package test (programs built against the instrumented libssao.a would need the
# sanitizer runtimes, which the package does not ask for; scripts/test.sh checks the package in
# build/ and build-variant/); the rusticl tests (their driver is not listed, above). The
# 1921x1081 kernel cases run the same code as the smaller sizes on 20 times the pixels: they are
# left to the normal suite, to keep CI short.
# LeakSanitizer's end-of-process scan can crash in its own tracer ("Tracer caught signal 11")
# while PoCL's worker threads wind down, after the test has passed: a failed test gets one
# more run, and a real failure fails both.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -LE 'oclgrind|install|rusticl' -E '1921x1081' \
  --repeat until-pass:2 "$@"
