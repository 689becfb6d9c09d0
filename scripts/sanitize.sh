#!/usr/bin/env bash
# Builds isc and its tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc; -fno-sanitize-recover, so any report fails the test) into build-asan/
# and runs the whole test suite there. Benchmarks are left out.
#   scripts/sanitize.sh [CTEST ARGS...]   e.g. -R hostile
#   ISC_ASAN_BUILD_DIR  build folder (default: build-asan)
#   ISC_ASAN_JOBS       build and test parallelism (default: 2)
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir="${ISC_ASAN_BUILD_DIR:-build-asan}"
jobs="${ISC_ASAN_JOBS:-2}"
# RelWithDebInfo: optimized like the release build (the suite stays fast
# enough), with line numbers in the reports.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DISC_SANITIZE=address,undefined -DISC_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j "$jobs"

# detect_leaks: a leak is a bug too. Third-party code is not instrumented, so
# reports point at isc's own code or at how it calls a library.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
