#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Shared set-up for ci/demo and ci/test: install the Debian packages that are missing (apt-get
# update first), then configure and build in Release. Sourced, not run: sets $BUILD.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${DEMCHECK_BUILD_DIR:-$ROOT/build}"
PACKAGES=(cmake g++ make git libeigen3-dev libhdf5-dev hdf5-tools libyaml-cpp-dev libcli11-dev libfmt-dev
          nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libbenchmark-tools
          python3-h5py python3-numpy python3-scipy python3-matplotlib lammps libopenmpi-dev valgrind)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "ci: installing missing Debian packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
JOBS="$(nproc 2>/dev/null || echo 2)"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release ${DEMCHECK_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD" -j "$JOBS"
