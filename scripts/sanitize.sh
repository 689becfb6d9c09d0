#!/usr/bin/env bash
# Runs the test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (clang; scripts/sanitizer-build.sh builds it into build-sanitize/).
#   scripts/sanitize.sh          CI's run: the unit and hostile-input suites
#                                (ctest labels unit, hostile) on procedural
#                                shapes and libcgal-demo's meshes (label
#                                numeric, tests/CMakeLists.txt, waits for --all)
#   scripts/sanitize.sh --all    every test: the command-line suites (label
#                                cli), the numeric ones and the tests over
#                                whole shared collections too
#   scripts/sanitize.sh [--all] CTEST_ARGS...   e.g. -R Resample
#   ISC_SANITIZE_JOBS  build and test parallelism (default: 2)
set -euo pipefail
cd "$(dirname "$0")/.."

# Left out of CI's run, because under the sanitizers they cost minutes and
# take no code path that the others do not:
# - the tests over the shared SHREC 2007 and TOSCA collections, named for
#   them (Shrec, Tosca, Mech: SHREC's mech class; RealMeshes), which repeat
#   on dozens of large meshes what the procedural and libcgal-demo tests do,
#   and 500 heat-method samples on the CGAL elephant, whose code the
#   descriptor tests take;
# - four numeric properties of the whole pipeline (the descriptor's and the
#   global descriptor's invariance, the row orders, the sphere's closed
#   forms), each one or several full describe() runs
#   (Descriptor.DefaultShapeIs500By12AndDeterministic runs that pipeline
#   here, at several thread counts; the shell harmonics have tests of their
#   own);
# - the resampling run twice for the same bytes (Resample.Deterministic:
#   the other resampling tests take its code);
# - the heat method's accuracy against exact geodesics from 20 sources on a
#   2000-vertex torus (23 s here), whose code both solvers' other tests take;
# - the refusal of exact sampling on a 2000-vertex cone (17 costly exact
#   fields), whose limit the sphere's refusal test takes too.
# The release suite runs them every time; --all runs them here.
selection=(-L 'unit|hostile' -E 'Shrec|Tosca|Mech|RealMeshes|Descriptor\.InvariantUnder|Descriptor\.RowOrders|GlobalDescriptor\.DoesNotChange|GlobalDescriptor\.OfTheSphere|Resample\.Deterministic|HeatAgreesWithExact|ConeIsRefusedEarly|FiveHundredSamplesOnRealMesh')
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
