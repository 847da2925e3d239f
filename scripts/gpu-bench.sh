#!/usr/bin/env bash
# The effect on a GPU: finds an OpenCL GPU platform, builds, runs the kernel tests (every kernel
# against its C++ reference, every mode) and the bench on it, and prints the speed table.
#   scripts/gpu-bench.sh [DEVICE_SELECTOR]     (default: the first GPU `ssao devices` lists)
# Builds with what the machine has (no package installs: GPU machines are often offline); an
# NVIDIA driver whose OpenCL library is present but unregistered is registered with the ICD
# loader first. The work-group shape comes from host/src/opencl/device_tuning.cpp; try others
# with SSAO_LOCAL_SIZE=WxH.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -e /etc/OpenCL/vendors/nvidia.icd ] && ldconfig -p 2>/dev/null | grep -q libnvidia-opencl.so.1; then
  mkdir -p /etc/OpenCL/vendors
  echo libnvidia-opencl.so.1 >/etc/OpenCL/vendors/nvidia.icd
  echo "registered libnvidia-opencl.so.1 in /etc/OpenCL/vendors/nvidia.icd"
fi

for tool in cmake c++; do
  command -v $tool >/dev/null || { echo "gpu-bench: $tool is missing (scripts/setup.sh installs it)" >&2; exit 1; }
done
build=build-gpu
cmake -S . -B $build -DCMAKE_BUILD_TYPE=Release -DSSAO_BUILD_TESTS=ON -DSSAO_BUILD_BENCH=ON >/dev/null
cmake --build $build -j "$(nproc)" >/dev/null

selector=${1:-}
if [ -z "$selector" ]; then
  # The first device of type GPU: its "platform / device" line precedes its "type GPU" line.
  selector=$($build/ssao devices | awk '/^  type GPU/ {print prev; exit} {prev = $0}')
  [ -n "$selector" ] || { echo "gpu-bench: no OpenCL GPU (ssao devices):" >&2; $build/ssao devices >&2; exit 1; }
fi
echo "device: $selector"
export SSAO_DEVICE=$selector POCL_CACHE_DIR=$PWD/$build/pocl-cache

$build/tests/ssao_tests --gtest_brief=1 \
  --gtest_filter='*KernelVsReference*:*ResampleVsReference*:*EveryMode*:*Gtao*'
scripts/bench-table.sh --device "$selector" --repeat 21 $build/bench/ssao_bench
