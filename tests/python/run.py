"""ctest's entry to one pytest file: skips (exit 77) with a message when
NumPy or pytest is missing, instead of failing on an import. Guarded by
__main__: a Dask worker process started by spawning imports this file
again, and must not run the tests once more."""

import sys


def main():
    try:
        import numpy  # noqa: F401
        import pytest
    except ImportError as e:
        print("skipped: %s (scripts/setup.sh installs python3-numpy and python3-pytest)" % e)
        return 77
    # Tornado (under distributed) warns of its own use of asyncio.
    quiet = ["-W", "ignore:make_current is deprecated:DeprecationWarning"]
    return pytest.main(["-q", "-p", "no:cacheprovider", *quiet, *sys.argv[1:]])


if __name__ == "__main__":
    sys.exit(main())
