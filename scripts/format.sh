#!/usr/bin/env bash
# Formats isc's C++ sources with clang-format-14 and the repository's
# .clang-format (Google style, 120 columns).
#   scripts/format.sh           rewrite the files in place
#   scripts/format.sh --check   change nothing; list each misformatted line
#                               and exit non-zero if there is one (CI)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/apt-install.sh clang-format-14
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--check" ]; then
  clang-format-14 --dry-run --Werror "${files[@]}"
  echo "format: ${#files[@]} files formatted as .clang-format says"
else
  clang-format-14 -i "${files[@]}"
fi
