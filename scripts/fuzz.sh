#!/usr/bin/env bash
# Runs each libFuzzer target of tests/fuzz for SECONDS (default 60) from its
# seed corpus in tests/fuzz/corpus/<target>/. The targets are built with
# clang, coverage, ASan and UBSan by scripts/sanitizer-build.sh, in the
# build folder that sanitize.sh uses too. Exits non-zero if any target finds
# a crash, a leak, a sanitizer report, a hang (-timeout) or an allocation past
# -rss_limit_mb; the input that did it is kept in build-sanitize/fuzz/artifacts/.
# Once it is fixed, keep each such input in tests/fuzz/regressions/<target>/:
# the fuzzer starts from them, and tests/hostile_input_test.cpp runs the
# bank ones through the command line.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   (default: every target)
#   ISC_SANITIZE_BUILD_DIR  build folder (default: build-sanitize)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_obj fuzz_mesh_stl fuzz_manifest fuzz_bank)
fi
build_dir="${ISC_SANITIZE_BUILD_DIR:-build-sanitize}"
bash scripts/sanitizer-build.sh "${targets[@]}"

artifacts="$build_dir/fuzz/artifacts"
mkdir -p "$artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
# One target per core at a time (ISC_FUZZ_JOBS, default: the core count);
# each reports when it is done, in target order.
jobs="${ISC_FUZZ_JOBS:-$(nproc)}"
fuzz_one() {
  local target=$1
  local seeds="tests/fuzz/corpus/$target"
  # Inputs that once crashed it (fixed since) start every run too.
  local regressions=()
  if [ -d "tests/fuzz/regressions/$target" ]; then regressions=("tests/fuzz/regressions/$target"); fi
  # New inputs go to a scratch corpus so that the committed seeds stay small.
  local work="$build_dir/fuzz/corpus/$target"
  mkdir -p "$work"
  # The targets that read files write them to a folder of their own under
  # TMPDIR (tests/fuzz/fuzz_file_input.h), which libFuzzer's exit leaves
  # behind: a scratch TMPDIR, removed after the run, keeps /tmp clean.
  local tmp="$build_dir/fuzz/tmp/$target" status=0
  rm -rf "$tmp" && mkdir -p "$tmp"
  TMPDIR="$tmp" "$build_dir/fuzz/$target" "$work" "$seeds" "${regressions[@]}" -max_total_time="$seconds" \
    -seed="${ISC_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" >"$build_dir/fuzz/$target.log" 2>&1 || status=$?
  rm -rf "$tmp"
  return "$status"
}
echo "fuzz: ${targets[*]}, ${seconds} s each, $jobs at a time"
pids=()
for i in "${!targets[@]}"; do
  fuzz_one "${targets[$i]}" &
  pids[$i]=$!
  if [ $(((i + 1) % jobs)) -eq 0 ] || [ $((i + 1)) -eq ${#targets[@]} ]; then
    # Wait for this round before starting the next.
    for j in "${!pids[@]}"; do
      target=${targets[$j]}
      if wait "${pids[$j]}"; then
        echo "fuzz: $target: $(grep -E "^stat::number_of_executed_units|^Done" "$build_dir/fuzz/$target.log" | tr '\n' ' ')"
      else
        failed+=("$target")
        echo "fuzz: $target FAILED:"
        tail -n 40 "$build_dir/fuzz/$target.log"
      fi
    done
    pids=()
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (inputs in $artifacts, logs in $build_dir/fuzz/)" >&2
  exit 1
fi
echo "fuzz: no crash in ${targets[*]}"
