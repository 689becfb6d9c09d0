#!/usr/bin/env bash
# Every kind of output the tool writes, for a before/after comparison of a
# change that must not change behaviour (a refactor, a build flag):
#
#   scripts/snapshot-outputs.sh OLD/isc /tmp/before
#   scripts/snapshot-outputs.sh build/isc /tmp/after
#   diff -r /tmp/before /tmp/after && echo identical
#
# It runs each subcommand with default and non-default options on the shared
# SHREC 2007 and TOSCA sets (unpacked into DATA, default build/data) and on
# libcgal-demo meshes: descriptor files and pictures of all 240 SHREC meshes,
# banks (all three modes, with point sets and pictures), classification under
# every metric, leave-one-out tables and plots, matches, the geodesic-error
# curve, signatures, spectra, mesh reports, resampled meshes, cache entries,
# stdout, stderr and exit statuses, and every subcommand's --help. About 5
# minutes on 2 cores.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 ISC OUT_DIR [DATA]" >&2
  exit 2
fi
isc=$(realpath "$1")
out=$2
data=$(realpath "${3:-build/data}")
shrec=$data/shrec07-dev
tosca=$data/tosca-dev
cgal=$data/cgal
for folder in "$shrec" "$tosca" "$cgal"; do
  [[ -d $folder ]] || { echo "$0: $folder is missing (configure a build with ../shared beside the checkout)" >&2; exit 1; }
done
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
cache=$out/cache
export ISC_CACHE_DIR=$cache

# run NAME ARGS...: the command's stdout, stderr and status under NAME, with
# the absolute folders replaced so that two snapshots compare.
run() {
  local name=$1
  shift
  local status=0
  (cd "$out" && "$isc" "$@") >"$out/$name.stdout" 2>"$out/$name.stderr" || status=$?
  echo "$status" >"$out/$name.status"
  sed -i -e "s#$out#OUT#g" -e "s#$data#DATA#g" -e "s#$isc#ISC#g" "$out/$name.stdout" "$out/$name.stderr"
}

# A small labelled set: three classes of four meshes.
small=$out/small.csv
{
  echo file,class
  grep -E ',(human|cup|plier)$' "$shrec/manifest.csv" | awk -F, '{ n[$2]++; if (n[$2] <= 4) print }' |
    sed "s#^#$shrec/#"
} >"$small"
pairs=$out/pairs.csv
{
  echo file,class
  grep -E '^meshes/(cat0|cat1|cat2|dog0|dog1)\.off,' "$tosca/manifest.csv" | sed "s#^#$tosca/#"
} >"$pairs"

for command in "" info simplify spectrum hks describe build-bank classify compare-metrics evaluate-retrieval match evaluate-matches; do
  run "help-${command:-isc}" $command --help
done

echo "snapshot: describe, all of SHREC" >&2
run describe-shrec describe "$shrec"/meshes/*.off -o describe-shrec --json
echo "snapshot: describe, other options" >&2
mapfile -t some < <(awk -F, 'NR > 1 && !seen[$2]++ { print dir "/" $1 }' dir="$shrec" "$shrec/manifest.csv" | head -n 3)
run describe-sampling describe "${some[@]}" -o describe-sampling --order sampling
run describe-canonical describe "${some[@]}" -o describe-canonical --order canonical --field all
run describe-quantiles describe "${some[@]}" -o describe-quantiles --quantiles 64 --angular-bins 8 --radii 0.05 0.1 0.2 0.4
run describe-single describe "${some[@]}" -o describe-single --field single --time-index 7 --times log:20 -k 120
run describe-absolute describe "$cgal/man.off" -o describe-absolute --absolute-radii --radii 0.05 0.1 --laplacian cotan
run describe-exact describe "$cgal/bear.off" -o describe-exact --geodesic exact --samples 100 --vertices 800
run describe-graph describe "$cgal/bear.off" -o describe-graph --laplacian graph --times seed --vertices 0
run describe-normalized describe "$cgal/bear.off" -o describe-normalized --laplacian normalized --times 0.1,1,10
run describe-chart describe "$cgal/man.off" -o describe-chart --chart-vertex 17 --chart-ply describe-chart.ply

echo "snapshot: banks and classification" >&2
run bank-all build-bank "$small" -o bank-all.yml.gz --points 40 --png bank-all-png
run bank-mean build-bank "$small" -o bank-mean.yml.gz --mode mean --normalization none
run bank-exemplar build-bank "$small" -o bank-exemplar.yml.gz --mode exemplar --samples 200 --order canonical
run classify-default classify "$cgal/man.off" "$cgal/bear.off" "$cgal/homer.off" --json --metric all
run classify-text classify "$cgal/man.off" "$cgal/elephant.off"
run classify-matching classify "$shrec/meshes/2.off" "$cgal/man.off" --bank bank-all.yml.gz --by matching --json
run classify-mean classify "${some[@]}" --bank bank-mean.yml.gz --metric all
run classify-exemplar classify "${some[@]}" --bank bank-exemplar.yml.gz --json
run classify-3class classify "$cgal/man.off" --bank "$(dirname "$isc")/share/isc/templates/shrec07-3class.iscbank" --by matching
run compare-loo compare-metrics --loo "$small" --points 30 --json --plot compare-loo-plot --predictions compare-loo.csv
run compare-markdown compare-metrics --loo "$small" --mode mean --markdown
run compare-test compare-metrics --bank bank-exemplar.yml.gz --test "$small"
run retrieval evaluate-retrieval "$small" --bank bank-all.yml.gz --json --distances retrieval.csv --plot retrieval.png
run retrieval-template evaluate-retrieval "$small" --bank bank-all.yml.gz --by template --metric sqdiff

echo "snapshot: correspondence" >&2
run match-csv match "$tosca/meshes/cat0.off" "$tosca/meshes/cat1.off" -o match.csv --ply match.ply
run match-json match "$tosca/meshes/dog0.off" "$tosca/meshes/dog1.off" --json --top 25 --samples 200 --method assignment
run match-dense match "$cgal/bear.off" "$cgal/bear.off" --dense --vertices 600 --top 10 --method assignment
run match-fmap-json match "$tosca/meshes/dog0.off" "$tosca/meshes/dog1.off" --json --top 25 --basis 10,20 --zoomout-to 80
run evaluate evaluate-matches "$pairs" --json --plot evaluate.png --vertices 1000
run evaluate-text evaluate-matches "$pairs" --vertices 800 --samples 150 --seed 4 --method assignment
run evaluate-fmap-text evaluate-matches "$pairs" --vertices 800 --error-samples 300 --seed 4

echo "snapshot: signatures, spectra, meshes" >&2
run hks hks "$cgal/man.off" -o hks.ply --csv hks.csv
run hks-seed hks "$cgal/bear.off" -o hks-seed.ply --times seed -k auto
for laplacian in graph normalized cotan idt; do
  run "spectrum-$laplacian" spectrum "$cgal/bear.off" --laplacian "$laplacian" -k 30 --json
done
run spectrum-dense spectrum "$cgal/man.off" --solver dense --vertices 300 -k 12
run info-json info "$cgal/elephant-with-holes.off" --json
run info-text info "$cgal/blobby_3cc.off"
run simplify-ply simplify "$cgal/man.off" -n 700 -o simplify.ply
run simplify-off simplify "$cgal/bear.off" -n 3000 -o simplify.off

echo "snapshot: errors" >&2
printf 'OFF\n4 2 0\n0 0 0\n' >"$out/truncated.off"
run error-truncated classify truncated.off
run error-usage describe --samples 0x10 "$cgal/man.off"
run error-missing build-bank missing.csv -o never.yml.gz
rm -f "$out/truncated.off"

# Cache entries are named by their key: the same names and bytes, or the
# cache changed.
echo "snapshot: done in $out" >&2
