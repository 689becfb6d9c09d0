#!/usr/bin/env bash
# Installs isc's dependencies from Debian's packages, then configures and
# builds isc (Release) into ./build. Safe to run twice: installed packages are
# skipped and the build is incremental.
#   ISC_BUILD_DIR  build folder (default: build)
#   ISC_CMAKE_ARGS extra arguments for cmake's configure step
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libcgal-demo libeigen3-dev libspectra-dev libopencv-dev libpng-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtbb-dev
  python3-scipy
  clang-14 libclang-rt-14-dev
)
# clang-14 and libclang-rt-14-dev (libFuzzer, clang's sanitizer runtimes) are
# for scripts/fuzz.sh only; gcc's ASan/UBSan runtimes (scripts/sanitize.sh)
# come with build-essential.

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all dependencies present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build_dir="${ISC_BUILD_DIR:-build}"
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${ISC_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$(nproc)"
echo "setup: built $build_dir/isc"
