#!/usr/bin/env bash
# Runs the test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (clang; scripts/sanitizer-build.sh builds it into build-sanitize/).
#   scripts/sanitize.sh          CI's run: the unit and hostile-input suites
#                                (ctest labels unit, hostile) on procedural
#                                shapes and libcgal-demo's meshes
#   scripts/sanitize.sh --all    every test: the command-line suites (label
#                                cli) and the tests over whole shared
#                                collections too
#   scripts/sanitize.sh [--all] CTEST_ARGS...   e.g. -R Resample
#   ISC_SANITIZE_JOBS  build and test parallelism (default: 2)
set -euo pipefail
cd "$(dirname "$0")/.."

# Tests that run over the shared SHREC 2007 and TOSCA collections are named
# for them (Shrec, Tosca, Mech: SHREC's mech class; RealMeshes). They repeat,
# on dozens of large meshes, code paths that the procedural and
# libcgal-demo tests already take, and under the sanitizers they take most
# of the time: the release suite runs them every time, --all here.
selection=(-L 'unit|hostile' -E 'Shrec|Tosca|Mech|RealMeshes')
target=isc_sanitize_suite
if [ "${1:-}" = "--all" ]; then
  selection=()
  target=all
  shift
fi
bash scripts/sanitizer-build.sh "$target"
build_dir="${ISC_SANITIZE_BUILD_DIR:-build-sanitize}"

# detect_leaks: a leak is a bug too. Third-party code is not instrumented, so
# reports point at isc's own code or at how it calls a library.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build_dir" --output-on-failure -j "${ISC_SANITIZE_JOBS:-2}" "${selection[@]}" "$@"
