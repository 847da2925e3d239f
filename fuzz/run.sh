#!/usr/bin/env bash
# Builds the fuzz targets (clang, libFuzzer, ASan + UBSan) into build-fuzz/ and runs each for
# SECONDS_PER_TARGET seconds (default 10) from its seed corpus. Fails on any finding: a crash,
# a sanitizer report, an exception other than ssao::Error, a broken invariant, a leak, an input
# taking over 10 s, more than 2 GiB of memory or a single allocation over 1 GiB. Inputs found
# are kept in build-fuzz/fuzz-corpus/TARGET (later runs start from them), findings go to
# build-fuzz/fuzz-findings/; rerun one with `build-fuzz/fuzz/TARGET FILE`.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
build=build-fuzz
targets=(exr_camera camera_json scene_json set)

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSSAO_BUILD_FUZZ=ON -DSSAO_BUILD_TESTS=OFF -DSSAO_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_all

# Seeds: the committed JSON inputs, small crops of the committed EXRs, generated EXRs covering
# what those do not, one --set per name, and the inputs of past findings (tests/data/fuzz).
seeds="$build/fuzz-seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{camera_json,scene_json}
"$build/fuzz/ssao_fuzz_seeds" "$seeds" data/blender/*.exr data/depth_only/*.exr
cp tests/data/fuzz/exr_*.exr "$seeds/exr_camera/"
cp data/blender/*.json "$seeds/camera_json/"
cp data/scenes/*.json "$seeds/scene_json/"

export ASAN_OPTIONS="${ASAN_OPTIONS:-}:abort_on_error=1"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:print_stacktrace=1"
failed=()
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus" "$build/fuzz-findings"
  echo "fuzz: $t for ${seconds} s"
  if ! "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$build/fuzz-findings/$t-" \
    "$corpus" "$seeds/$t" 2>"$build/fuzz-$t.log"; then
    tail -n 60 "$build/fuzz-$t.log"
    failed+=("$t")
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+ *DONE' "$build/fuzz-$t.log" || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs in $build/fuzz-findings/)" >&2
  exit 1
fi
echo "fuzz: no findings"
