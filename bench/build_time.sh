#!/usr/bin/env bash
# The CPU time (user + sys) and wall time of a fresh build of a commit, as
# scripts/setup.sh builds it (Release, Ninja, every default target), with
# no compiler cache. Configuring (and unpacking data) is not counted.
#   bash bench/build_time.sh REV [REV...]     e.g. 2670676 HEAD
# Each REV is cloned from this checkout into a temporary folder; prints one
# line per REV: "<rev> cpu <s> wall <s> (user <s> sys <s>) steps <n>".
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
jobs=${ISC_BUILD_JOBS:-$(nproc)}
for rev in "$@"; do
  d=$(mktemp -d)
  git clone -q "$src" "$d/isc"
  git -C "$d/isc" checkout -q "$rev"
  (cd "$d/isc" && CCACHE_DISABLE=1 cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null)
  /usr/bin/time -f "%U %S %e" -o "$d/time" env CCACHE_DISABLE=1 cmake --build "$d/isc/build" -j "$jobs" >"$d/log" 2>&1 \
    || { echo "$rev: build failed, see $d/log" >&2; exit 1; }
  read -r u s e <"$d/time"
  steps=$(grep -c '^\[' "$d/log" || true)
  printf "%s cpu %.0f wall %.0f (user %.0f sys %.0f) steps %s\n" "$(git -C "$d/isc" rev-parse --short HEAD)" \
    "$(echo "$u + $s" | bc)" "$e" "$u" "$s" "$steps"
  rm -rf "$d"
done
