#!/usr/bin/env bash
# The main job: installs what is missing, builds, verifies the FE solver against beam theory,
# computes the area matrices of the default ring case with their surface pictures and VTK grid,
# and draws that ring in its groove (snapshot and 3D view) for the seed's Fig. 82 load pair.
#   scripts/main.sh [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# Only the packages and the one executable the job needs (with its renderer module): the tests,
# benchmarks and Python module are scripts/test.sh's. A build directory configured by
# scripts/test.sh keeps its options.
bash "$root/scripts/setup.sh" --main
options=()
if [ ! -f "$root/build/CMakeCache.txt" ]; then
  options=(-DRINGTWIST_BUILD_TESTS=OFF -DRINGTWIST_BUILD_BENCH=OFF -DRINGTWIST_BUILD_PYTHON=OFF)
fi
RINGTWIST_TARGET=ringtwist bash "$root/scripts/build.sh" "$root/build" "${options[@]}"
out="${1:-$root/out}"
mkdir -p "$out"
rt="$root/build/bin/ringtwist"
case="$root/cases/top_ring_barrel.toml"
"$rt" verify --json "$out/verification.json"
"$rt" areas "$case" --out "$out/top_ring" --png --vtk
"$rt" position "$case" --force 66.85 --moment 0.1495 --json "$out/top_ring/position.json" \
  --png "$out/top_ring" --vtk "$out/top_ring/ring.vtu" > "$out/top_ring/position.txt"
echo "pictures: $out/top_ring/areas_above.png areas_below.png groove.png ring_3d.png"
