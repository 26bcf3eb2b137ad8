#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs ringtwist on the default case.
#   scripts/main.sh [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build"
out="${1:-$root/out}"
mkdir -p "$out"
"$root/build/bin/ringtwist" verify --json "$out/verification.json"
