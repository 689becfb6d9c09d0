#!/usr/bin/env bash
# Runs the foundation benchmarks side by side in one run and prints the
# figures that BENCHMARKS.md quotes. Needs a Release build in ./build
# (scripts/setup.sh) and the shared data unpacked there (configure with
# ../shared/data present); builds the benchmark programs into it and
# installs SciPy, the spectrum's reference, if they are missing.
#
#   bash bench/run.sh [repeats]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/apt-install.sh python3-scipy
cmake -S . -B build -DISC_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build >/dev/null
repeat="${1:-5}"
isc=./build/isc
data=build/data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
one_core="taskset -c 0"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1

median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
# Wall seconds and peak RSS (MB) of a command, median over $repeat runs.
measure() {
  local times=() rss=()
  for _ in $(seq "$repeat"); do
    /usr/bin/time -f "%e %M" -o "$out/time" "$@" >/dev/null 2>"$out/err" || { cat "$out/err"; return 1; }
    read -r t m <"$out/time"
    times+=("$t"); rss+=("$m")
  done
  printf '%s %s\n' "$(printf '%s\n' "${times[@]}" | median)" "$(printf '%s\n' "${rss[@]}" | median | awk '{printf "%.0f", $1/1024}')"
}

mesh10k="$data/shrec07-dev/meshes/394.off"   # SHREC 2007 bird, 9009 vertices
echo "== machine: $(getconf _NPROCESSORS_ONLN) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "== spectrum: 2000-vertex cotangent problem from $mesh10k, k = 300, one core"
$one_core ./build/bench/spectrum_bench "$mesh10k" --vertices 2000 -k 300 --laplacian cotan --repeat "$repeat" --export "$out" | tee "$out/isc.txt"
$one_core /usr/bin/python3 bench/scipy_eigsh.py "$out" -k 300 --repeat "$repeat" | tee "$out/scipy.txt"
t_isc=$(awk '/^isc default/ {print $(NF-1)}' "$out/isc.txt")
t_scipy=$(awk '/^scipy eigsh/ {print $5}' "$out/scipy.txt")
echo "isc default against SciPy in this run: ${t_isc} s vs ${t_scipy} s, $(awk -v a="$t_scipy" -v b="$t_isc" 'BEGIN{printf "%.2f", a/b}')x"
# The two runs above are a minute apart; on a shared machine the load can
# change in between, so also alternate the two solvers round by round.
echo "== spectrum: isc default and SciPy alternating, $repeat rounds of 3 runs each (median of rounds)"
for _ in $(seq "$repeat"); do
  $one_core ./build/bench/spectrum_bench "$mesh10k" --vertices 2000 -k 300 --laplacian cotan --repeat 3 --no-dense \
    --default-only | awk '/^isc default/ {print $(NF-1)}' >>"$out/isc_rounds"
  $one_core /usr/bin/python3 bench/scipy_eigsh.py "$out" -k 300 --repeat 3 | awk '{print $5}' >>"$out/scipy_rounds"
done
t_isc=$(median <"$out/isc_rounds")
t_scipy=$(median <"$out/scipy_rounds")
echo "isc ${t_isc} s, SciPy ${t_scipy} s: $(awk -v a="$t_scipy" -v b="$t_isc" 'BEGIN{printf "%.2f", a/b}')x" \
  "(rounds: $(paste -d' ' "$out/isc_rounds" "$out/scipy_rounds" | awk '{printf "%s%.2f", (NR > 1 ? " " : ""), $2 / $1}')x)"

echo "== isc hks end to end (read + resample + Laplacian + spectrum + HKS), one core, median of $repeat"
for lap in idt cotan graph; do
  read -r t m < <(measure $one_core $isc hks "$mesh10k" --laplacian "$lap" -o "$out/h.ply")
  echo "hks --laplacian $lap on $(head -2 "$mesh10k" | tail -1 | cut -d' ' -f1) vertices: ${t} s, peak ${m} MB"
done

echo "== -k auto against -k 300 (graph Laplacian, seed times), one core"
read -r t300 m < <(measure $one_core $isc hks "$mesh10k" --laplacian graph --times seed -k 300 -o "$out/h.ply")
read -r tauto m < <(measure $one_core $isc hks "$mesh10k" --laplacian graph --times seed -k auto -o "$out/h.ply")
kauto=$($isc hks "$mesh10k" --laplacian graph --times seed -k auto -o "$out/h.ply" 2>&1 | sed -n 's/.*chose k = \([0-9]*\).*/\1/p')
echo "-k 300: ${t300} s;  -k auto (k = $kauto): ${tauto} s;  speed-up $(awk -v a="$t300" -v b="$tauto" 'BEGIN{printf "%.2f", a/b}')x"

echo "== peak memory on a 50k-vertex input"
big="$out/big.ply"
$isc simplify "$data/tosca-dev/meshes/cat0.off" -n 50000 -o "$big" 2>/dev/null
read -r t m < <(measure $one_core $isc hks "$big" -o "$out/h.ply")
echo "hks on $($isc info "$big" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["vertices"])') vertices (cat0 refined): ${t} s, peak ${m} MB"

echo "== isc describe end to end (read + resample + spectrum + HKS + 500 geodesics + charts), one core"
read -r t m < <(measure $one_core $isc describe "$mesh10k" -o "$out/d")
echo "describe on $(head -2 "$mesh10k" | tail -1 | cut -d' ' -f1) vertices: ${t} s, peak ${m} MB"

echo "== heat method against exact geodesics, 2000 vertices, one core"
$one_core ./build/bench/geodesic_bench "$mesh10k" --vertices 2000 --sources 500 --exact-sources 50
