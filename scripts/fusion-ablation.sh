#!/bin/bash
# The channel ablation of docs/RESULTS.md: a bank of the shared SHREC set
# followed by the TOSCA four-legged poses and six libcgal-demo meshes (with
# $POINTS points per member, default 50), its template and matching
# distances, then scripts/fusion-ablation.py. Extra arguments are
# descriptor options (e.g. --signature hks+sihks); results go to $OUT.
#   bash scripts/fusion-ablation.sh [descriptor options]
set -euo pipefail
cd "$(dirname "$0")/.."
data=${ISC_DATA:-build/data}
out=${OUT:-build/fusion-ablation}
isc=${ISC:-build/isc}
mkdir -p "$out"
manifest=$out/manifest.csv
{
  echo file,class
  tail -n +2 "$data/shrec07-dev/manifest.csv" | sed "s#^#$PWD/$data/shrec07-dev/#"
  grep -E '^meshes/(cat|dog|horse|wolf)[0-9]*\.off,' "$data/tosca-dev/manifest.csv" | sed "s#^#$PWD/$data/tosca-dev/#; s#,.*#,fourleg#"
  for pair in man:human bear:teddy camel:fourleg homer:human elephant:fourleg hand:hand; do
    echo "$PWD/$data/cgal/${pair%%:*}.off,${pair##*:}"
  done
} >"$manifest"
members=$(tail -n +2 "$data/shrec07-dev/manifest.csv" | wc -l)
"$isc" build-bank "$manifest" -o "$out/bank.yml.gz" --field all --times log:10 --quantiles 50 --points "${POINTS:-50}" "$@"
"$isc" evaluate-retrieval "$manifest" --bank "$out/bank.yml.gz" --by template --distances "$out/template.csv" >/dev/null
"$isc" evaluate-retrieval "$manifest" --bank "$out/bank.yml.gz" --by matching --distances "$out/matching.csv" >/dev/null
python3 scripts/fusion-ablation.py "$out/bank.yml.gz" "$out/template.csv" "$manifest" "$members" "$out/matching.csv"
