#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (coverage, ASan and
# UBSan) into build-fuzz/ and runs each for SECONDS (default 60) from its seed
# corpus in tests/fuzz/corpus/<target>/. Exits non-zero if any target finds a
# crash, a leak, a sanitizer report, a hang (-timeout) or an allocation past
# -rss_limit_mb; the input that did it is kept in build-fuzz/fuzz/artifacts/.
# Once it is fixed, keep each such input in tests/fuzz/regressions/<target>/:
# the fuzzer starts from them, and tests/hostile_input_test.cpp runs the
# bank ones through the command line.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   (default: every target)
#   ISC_FUZZ_BUILD_DIR  build folder (default: build-fuzz)
#   ISC_FUZZ_JOBS       build parallelism (default: 2)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_obj fuzz_mesh_stl fuzz_manifest fuzz_bank)
fi
build_dir="${ISC_FUZZ_BUILD_DIR:-build-fuzz}"

# No test data (ISC_SHARED_DATA_DIR points nowhere) and no tests: only the
# libraries the targets need are built. Warnings are not errors here: the
# release build with gcc enforces them, and a new clang warning should not
# stop the fuzzing.
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DISC_FUZZ=ON -DISC_SANITIZE=address,undefined -DISC_WERROR=OFF \
  -DISC_BUILD_TESTS=OFF -DISC_BUILD_BENCHMARKS=OFF -DISC_SHARED_DATA_DIR="$PWD/$build_dir/no-data" >/dev/null
cmake --build "$build_dir" -j "${ISC_FUZZ_JOBS:-2}" --target "${targets[@]}"

artifacts="$build_dir/fuzz/artifacts"
mkdir -p "$artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for target in "${targets[@]}"; do
  seeds="tests/fuzz/corpus/$target"
  # Inputs that once crashed it (fixed since) start every run too.
  regressions=()
  if [ -d "tests/fuzz/regressions/$target" ]; then regressions=("tests/fuzz/regressions/$target"); fi
  # New inputs go to a scratch corpus so that the committed seeds stay small.
  work="$build_dir/fuzz/corpus/$target"
  mkdir -p "$work"
  echo "fuzz: $target for ${seconds}s (seeds: $seeds)"
  if ! "$build_dir/fuzz/$target" "$work" "$seeds" "${regressions[@]}" -max_total_time="$seconds" -seed="${ISC_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
      >"$build_dir/fuzz/$target.log" 2>&1; then
    failed+=("$target")
    tail -n 40 "$build_dir/fuzz/$target.log"
  else
    grep -E "^stat::number_of_executed_units|^Done" "$build_dir/fuzz/$target.log" | tr '\n' ' ' || true
    echo
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $artifacts, logs in $build_dir/fuzz/)" >&2
  exit 1
fi
echo "fuzz: no crash in ${targets[*]}"
