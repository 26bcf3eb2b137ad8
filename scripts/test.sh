#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite.
#   scripts/test.sh              Release build in build/, all tests
#   scripts/test.sh --werror     the same with warnings as errors (CI)
#   scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-asan/ (CI)
#   scripts/test.sh --fuzz       clang + libFuzzer build of the case readers in build-fuzz/,
#                                each fuzz target run for a fixed number of executions (CI)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
build="$root/build"
# The tests, benchmarks and Python module on (a build directory first configured by
# scripts/main.sh has them off).
args=(-DRINGTWIST_BUILD_TESTS=ON -DRINGTWIST_BUILD_BENCH=ON -DRINGTWIST_BUILD_PYTHON=ON)
case "${1:-}" in
  --werror) args+=(-DRINGTWIST_WERROR=ON) ;;
  --sanitize)
    build="$root/build-asan"
    args=(-DRINGTWIST_SANITIZE=ON -DRINGTWIST_WERROR=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
          -DRINGTWIST_BUILD_BENCH=OFF)
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
    export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    ;;
  --fuzz)
    build="$root/build-fuzz"
    export CC=clang-14 CXX=clang++-14
    args=(-DRINGTWIST_FUZZ=ON -DRINGTWIST_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo)
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    generator=()
    if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
    cmake -S "$root" -B "$build" "${generator[@]}" "${args[@]}" >/dev/null
    cmake --build "$build" -j "$(nproc)" --target fuzz_ring_case fuzz_engine_case fuzz_pressure_trace
    ctest --test-dir "$build" --output-on-failure -L fuzz
    exit 0
    ;;
  "") ;;
  *) echo "usage: scripts/test.sh [--werror|--sanitize|--fuzz]" >&2; exit 2 ;;
esac
bash "$root/scripts/build.sh" "$build" "${args[@]}"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
