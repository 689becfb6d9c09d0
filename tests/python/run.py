"""ctest's entry to one pytest file: skips (exit 77) with a message when
NumPy or pytest is missing, instead of failing on an import."""

import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:
    print("skipped: %s (scripts/setup.sh installs python3-numpy and python3-pytest)" % e)
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
