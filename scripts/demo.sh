#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then renders the bundled Blender G-buffer into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export POCL_CACHE_DIR="$PWD/build/pocl-cache"
mkdir -p out
build/ssao render data/blender/sphere_on_floor.exr -o out/sphere_on_floor_ao.exr \
  --png out/sphere_on_floor_ao.png --report out/sphere_on_floor_report.json
echo "wrote out/sphere_on_floor_ao.exr, out/sphere_on_floor_ao.png, out/sphere_on_floor_report.json"
