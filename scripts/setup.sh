#!/usr/bin/env bash
# Installs the Debian 12 packages ringtwist needs (run as root on a fresh machine; a no-op
# when everything is already installed).
#   scripts/setup.sh          everything: the main job, the tests, benchmarks, Python, fuzzing
#                             (scripts/test.sh)
#   scripts/setup.sh --main   only what the ringtwist executable needs (scripts/main.sh)
set -euo pipefail

MAIN_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev          # dense and sparse matrices
  libsuitesparse-dev     # CHOLMOD sparse Cholesky with rank update/downdate
  libopenblas0-pthread   # optimised BLAS for CHOLMOD's supernodal factorisation (~10x netlib)
  libtomlplusplus-dev    # TOML case files
  libcli11-dev           # command line
  nlohmann-json3-dev     # JSON results
  libvtk9-dev libosmesa6-dev  # headless rendering and VTK XML files (viz/)
  libsundials-dev        # CVODE stiff integrator (ringgas/)
  libopenmpi-dev openmpi-bin  # MPI ranks for studies (maps) under mpirun
  libnlopt-cxx-dev       # NLopt (SLSQP, COBYLA, BOBYQA) for ring-pack optimisation (studies/)
)
TEST_PACKAGES=(
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module (python/) and its tests
  clang-14 libclang-rt-14-dev  # libFuzzer targets of the case readers (fuzz/, scripts/test.sh --fuzz)
  chromium               # headless browser: the run reports (--report) are tested in it
)

case "${1:-}" in
  --main) PACKAGES=("${MAIN_PACKAGES[@]}") ;;
  "") PACKAGES=("${MAIN_PACKAGES[@]}" "${TEST_PACKAGES[@]}") ;;
  *) echo "usage: scripts/setup.sh [--main]" >&2; exit 2 ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
