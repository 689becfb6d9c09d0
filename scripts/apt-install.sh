#!/usr/bin/env bash
# Installs the Debian packages named on the command line that are not
# installed yet (apt-get, as root or through sudo; `apt-get update` once, only
# when something is missing). The project's scripts call it for what each
# needs: setup.sh for building, running and testing; sanitize.sh and fuzz.sh
# for clang and its sanitizer runtimes.
#   scripts/apt-install.sh PACKAGE...
set -euo pipefail

missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "apt-install: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
