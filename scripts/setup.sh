#!/usr/bin/env bash
# Installs what building, running and testing isc need from Debian's
# packages, then configures isc (Release) in ./build and builds the tool
# (the target isc: the library and the command line), which is what
# README's first command runs. The tests and the Python package are built
# by README's test command (`cmake --build build`, every target), when they
# are needed. Safe to run twice: installed packages are skipped and the
# build is incremental.
# The hardening scripts (sanitize.sh, fuzz.sh) install clang themselves.
#   ISC_BUILD_DIR  build folder (default: build)
#   ISC_CMAKE_ARGS extra arguments for cmake's configure step
#   ISC_TARGETS    what to build (default: isc; "all" for every target)
set -euo pipefail
cd "$(dirname "$0")/.."

# OpenCV's split packages (core, imgproc), not libopencv-dev, which pulls in
# VTK, Qt, GDAL, FFmpeg and more. libcgal-demo ships the sample meshes of
# README's first command and of the tests. pybind11, NumPy, SciPy (the
# sparse matrices' path), pytest and distributed (Dask) build and test the
# Python package (README, "Python"). nettle-dev: the descriptor cache's
# SHA-256 and HMAC.
bash scripts/apt-install.sh \
  build-essential cmake ninja-build git \
  libcgal-dev libcgal-demo libeigen3-dev libspectra-dev \
  libopencv-core-dev libopencv-imgproc-dev libpng-dev zlib1g-dev \
  libcli11-dev nlohmann-json3-dev nettle-dev pkg-config \
  libgtest-dev libgmock-dev libbenchmark-dev \
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest python3-distributed

build_dir="${ISC_BUILD_DIR:-build}"
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${ISC_CMAKE_ARGS:-}
# shellcheck disable=SC2086
cmake --build "$build_dir" -j "$(nproc)" --target ${ISC_TARGETS:-isc}
echo "setup: built $build_dir/isc (the tests and the Python package: cmake --build $build_dir)"
