#!/bin/bash
# Rebuilds the shipped template banks from the shared SHREC 2007 set, which
# the build unpacks into build/data/shrec07-dev (from ../shared/data).
#
#   bash templates/build.sh [DATA_DIR] [ISC_BINARY]
#
# The parameters are the ones docs/RESULTS.md found best on the shared set
# (leave-one-out); descriptors come from isc's cache when it has them. The
# banks keep their members' first 30 farthest-point samples (build-bank's
# default --points) and global descriptors, so classify defaults to the
# fused distance with them.
set -euo pipefail
cd "$(dirname "$0")/.."
data="${1:-build/data/shrec07-dev}"
isc="${2:-build/isc}"
options=(--field all --times log:10 --quantiles 50 --mode all --normalization zscore)

[ -f "$data/manifest.csv" ] || { echo "templates/build.sh: $data/manifest.csv not found (is ../shared/data beside the checkout?)" >&2; exit 1; }

# The report's experiment: human, teddy (the report's "Bear") and ant.
{ head -n 1 "$data/manifest.csv"; grep -E ',(human|teddy|ant)$' "$data/manifest.csv"; } > "$data/manifest-3class.csv"

"$isc" build-bank "$data/manifest.csv" -o templates/shrec07-20class.iscbank "${options[@]}"
"$isc" build-bank "$data/manifest-3class.csv" -o templates/shrec07-3class.iscbank "${options[@]}"
