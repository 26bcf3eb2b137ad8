#!/usr/bin/env bash
# Configures and builds ringtwist into a build directory.
#   scripts/build.sh [BUILD_DIR] [extra CMake arguments...]
# RINGTWIST_TARGET=NAME builds only that target (and what it needs), e.g. ringtwist.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
shift || true
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
else
  cmake -S "$root" -B "$build" "$@" >/dev/null
fi
target=()
if [ -n "${RINGTWIST_TARGET:-}" ]; then target=(--target "$RINGTWIST_TARGET"); fi
cmake --build "$build" -j "$(nproc)" "${target[@]}"
