#!/usr/bin/env bash
# Configures and builds isc with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (no recovery: any report is an error) into one
# build folder that both hardening scripts use: sanitize.sh runs the test
# suite from it, fuzz.sh the libFuzzer targets (built there too, with
# coverage in the sources they read). Installs clang first if it is missing.
#   scripts/sanitizer-build.sh [NINJA TARGET...]   (default: all)
#   ISC_SANITIZE_BUILD_DIR  build folder (default: build-sanitize)
#   ISC_SANITIZE_JOBS       build parallelism (default: 2)
#   ISC_SANITIZE_OPT        optimization flag (default: -O1)
#   ISC_SANITIZE_DEBUG      debug-information flag (default: -gline-tables-only,
#                           the reports' file and line; CI gives -g0, which
#                           compiles some 5% faster and still names functions)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/apt-install.sh clang-14 libclang-rt-14-dev lld-14
build_dir="${ISC_SANITIZE_BUILD_DIR:-build-sanitize}"
mkdir -p "$build_dir"
# -O1 (ISC_SANITIZE_OPT to change it): measured on 2 cores, the build takes
# 311 s instead of 425 s at -O2 and CI's suite 147 s instead of 138 s, so
# the stage is some 100 s shorter; line tables only, enough for the
# reports' stack traces (ISC_SANITIZE_DEBUG; CI builds without them). Warnings are
# not errors here: the release build with gcc enforces them, and a clang
# warning should not stop the hardening checks. Benchmarks are left out, and
# the Python package (an ASan module cannot load into a plain python3).
# Linked by lld: an instrumented test program links in 0.5 s instead of
# 1.2 s with GNU ld, some 30 s of the build's CPU time.
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${ISC_SANITIZE_OPT:--O1} ${ISC_SANITIZE_DEBUG--gline-tables-only} -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld -DISC_SANITIZE=address,undefined -DISC_FUZZ=ON -DISC_WERROR=OFF -DISC_BUILD_BENCHMARKS=OFF -DISC_INSTALL=OFF -DISC_PYTHON=OFF \
  >"$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log"; exit 1; }
cmake --build "$build_dir" -j "${ISC_SANITIZE_JOBS:-2}" ${1+--target "$@"}
