#!/usr/bin/env bash
# The main job: installs what is missing, builds, verifies the FE solver against beam theory
# and computes the area matrices of the default ring case.
#   scripts/main.sh [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
out="${1:-$root/out}"
mkdir -p "$out"
"$root/build/bin/ringtwist" verify --json "$out/verification.json"
"$root/build/bin/ringtwist" areas "$root/cases/top_ring_barrel.toml" --out "$out/top_ring"
