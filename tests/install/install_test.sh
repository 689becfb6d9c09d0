#!/usr/bin/env bash
# The install as a user meets it: `cmake --install` into a fresh prefix, a
# program of their own built against it with find_package(isc), and the
# installed tool run from another folder, after the prefix was moved, with
# no source or build tree to fall back on for its default bank.
#   install_test.sh BUILD_DIR SCRATCH_DIR EXPECTED_VERSION [MAN.off]
# Without MAN.off (libcgal-demo's, unpacked by configure) the classification
# by the moved install cannot be checked: the rest runs, and then the script
# exits 77, which ctest reports as skipped (SKIP_RETURN_CODE), never as passed.
set -euo pipefail
build=$1 scratch=$2 version=$3 man=${4:-}
rm -rf "$scratch"
mkdir -p "$scratch"
here=$(cd "$(dirname "$0")" && pwd)

cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log"
for f in bin/isc include/isc/isc.h include/isc/core/version.h lib/cmake/isc/isc-config.cmake \
         share/isc/templates/shrec07-20class.iscbank share/isc/templates/shrec07-3class.iscbank; do
  [ -f "$scratch/prefix/$f" ] || { echo "install_test: $f not installed"; exit 1; }
done
ls "$scratch"/prefix/lib*/libisc.so* >/dev/null || { echo "install_test: no libisc.so installed"; exit 1; }
if find "$scratch/prefix/include/isc" -path "*/detail*" | grep -q .; then echo "install_test: a detail header is installed"; exit 1; fi

# Configure and build the consumer, with only the prefix to find isc in.
cmake -S "$here/consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" >"$scratch/consumer-configure.log" ||
  { cat "$scratch/consumer-configure.log"; exit 1; }
cmake --build "$scratch/consumer" >"$scratch/consumer-build.log" || { cat "$scratch/consumer-build.log"; exit 1; }
out=$("$scratch/consumer/consumer")
echo "$out"
[ "$(head -n 1 <<<"$out")" = "isc $version" ] || { echo "install_test: consumer printed another version"; exit 1; }
grep -qx "octahedron spectrum: ok" <<<"$out"

# The installed tool, moved with its prefix and run from elsewhere.
mv "$scratch/prefix" "$scratch/moved"
cd "$scratch"
unset ISC_TEMPLATES_DIR
"$scratch/moved/bin/isc" --version | grep -q "^isc $version" || { echo "install_test: isc --version"; exit 1; }
if [ -n "$man" ] && [ -f "$man" ]; then
  line=$("$scratch/moved/bin/isc" classify "$man" --no-cache)
  echo "installed: isc classify $(basename "$man"): $line"
  grep -q "human" <<<"$line" || { echo "install_test: expected human"; exit 1; }
fi

# The Python package (when built: ISC_PYTHON, ISC_PYTHON_DIR from ctest),
# imported from the moved prefix, finds the moved prefix's bank.
if [ -n "${ISC_PYTHON:-}" ]; then
  package="$scratch/moved/$ISC_PYTHON_DIR"
  ls "$package"/isc/_isc*.so "$package/isc/__init__.py" >/dev/null || { echo "install_test: no Python package"; exit 1; }
  bank=$(PYTHONPATH="$package" "$ISC_PYTHON" -c "import isc; print(isc.Bank().path)")
  [ "$bank" = "$scratch/moved/share/isc/templates/shrec07-20class.iscbank" ] ||
    { echo "install_test: the Python package found the bank at $bank"; exit 1; }
  if [ -n "$man" ] && [ -f "$man" ]; then
    predicted=$(PYTHONPATH="$package" "$ISC_PYTHON" -c \
      "import isc, sys; print(isc.Bank().classify(sys.argv[1])['predictions']['fused']['class'])" "$man")
    echo "installed: python isc.Bank().classify($(basename "$man")): $predicted"
    [ "$predicted" = "human" ] || { echo "install_test: expected human from Python"; exit 1; }
  fi
fi
if [ -z "$man" ] || [ ! -f "$man" ]; then
  echo "install_test: skipped: no ${man:-man.off} (libcgal-demo), so the installed tool's classification went unchecked"
  exit 77
fi
echo "install_test: ok"
