#!/usr/bin/env bash
# Times two isc binaries against each other, run for run alternating, so that
# the load of a shared machine falls on both alike; prints each one's median
# and the ratio. For a change that should make a command faster:
#
#   cp build/isc /tmp/isc-before   (on the old commit)   ... rebuild ...
#   bash bench/side_by_side.sh /tmp/isc-before build/isc [repeats] [which]
#
# which: describe (isc describe of the 10k-vertex SHREC mesh 394, one core),
# match (isc match of two 10k-vertex chairs, one core), loo (warm
# compare-metrics --loo over the 240 shared meshes, 2 threads; the cache is
# filled first, outside the timing, separately for each binary), classify
# (isc classify of one cached mesh with each binary's own default bank, so
# pass binaries that sit in their build folders), or all.
set -euo pipefail
cd "$(dirname "$0")/.."
a="$1" b="$2" repeat="${3:-5}" which="${4:-all}"
data=build/data/shrec07-dev
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { sort -n | awk '{x[NR]=$1} END {print (NR%2 ? x[(NR+1)/2] : (x[NR/2]+x[NR/2+1])/2)}'; }

# compare NAME COMMAND...: COMMAND with ISC standing for each binary, OUT
# for an output path and CACHE for a cache folder of that binary's own.
compare() {
  local name="$1"; shift
  : >"$out/a" ; : >"$out/b"
  for _ in $(seq "$repeat"); do
    for side in a b; do
      local bin; bin=$([ "$side" = a ] && echo "$a" || echo "$b")
      local cmd=("${@//ISC/$bin}")
      cmd=("${cmd[@]//OUT/$out/run-$side}")
      cmd=("${cmd[@]//CACHE/$out/cache-$side}")
      /usr/bin/time -f "%e" -o "$out/t" "${cmd[@]}" >/dev/null 2>"$out/err" || { cat "$out/err"; return 1; }
      cat "$out/t" >>"$out/$side"
    done
  done
  local ta tb; ta=$(median <"$out/a"); tb=$(median <"$out/b")
  echo "$name: $a $ta s, $b $tb s (medians of $repeat, alternating; runs: $(paste -sd' ' "$out/a") | $(paste -sd' ' "$out/b")); ratio $(awk -v x="$tb" -v y="$ta" 'BEGIN{printf "%.2f", x/y}')"
}

if [ "$which" = describe ] || [ "$which" = all ]; then
  compare "describe 394.off (9009 vertices), --threads 1, taskset -c 0" \
    taskset -c 0 ISC describe "$data/meshes/394.off" -o OUT --threads 1
fi
if [ "$which" = match ] || [ "$which" = all ]; then
  compare "match 115.off 120.off (10,043 and 10,121 vertices), --threads 1, taskset -c 0" \
    taskset -c 0 ISC match "$data/meshes/115.off" "$data/meshes/120.off" --threads 1 -o OUT.csv
fi
if [ "$which" = loo ] || [ "$which" = all ]; then
  loo=(compare-metrics --loo "$data/manifest.csv" --field all --times log:10 --quantiles 50 --mode all --threads 2)
  "$a" "${loo[@]}" --cache "$out/cache-a" >/dev/null   # fill each binary's cache
  "$b" "${loo[@]}" --cache "$out/cache-b" >/dev/null
  compare "warm compare-metrics --loo, 240 meshes, --threads 2" ISC "${loo[@]}" --cache CACHE
fi
if [ "$which" = classify ] || [ "$which" = all ]; then
  "$a" classify "$data/meshes/394.off" --cache "$out/cache-a" >/dev/null   # fill each binary's cache
  "$b" classify "$data/meshes/394.off" --cache "$out/cache-b" >/dev/null
  compare "classify 394.off, cached, the default bank" ISC classify "$data/meshes/394.off" --cache CACHE
fi
