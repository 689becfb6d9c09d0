"""ctest's entry to one pytest file. Exit 77, which ctest reports as a skip
(SKIP_RETURN_CODE, tests/CMakeLists.txt), when NumPy or pytest is missing,
when no test ran, or when any test skipped (a package or data it needs is
absent: the file did not check all it checks), saying what and why; a
failure is still a failure (exit 1). Guarded by __main__: a Dask worker
process started by spawning imports this file again, and must not run the
tests once more."""

import sys

SKIPPED = 77


class Outcomes:
    """A pytest plugin counting the tests that passed and the skips, with reasons."""

    def __init__(self):
        self.passed = 0
        self.skips = []

    def _skip(self, report):
        where = report.nodeid or "the file"
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        self.skips.append("%s: %s" % (where, reason.replace("Skipped: ", "", 1)))

    def pytest_collectreport(self, report):
        if report.skipped:  # a whole module (pytest.importorskip)
            self._skip(report)

    def pytest_runtest_logreport(self, report):
        if report.skipped and report.when in ("setup", "call"):
            self._skip(report)
        elif report.passed and report.when == "call":
            self.passed += 1


def main():
    try:
        import numpy  # noqa: F401
        import pytest
    except ImportError as e:
        print("skipped: %s (scripts/setup.sh installs python3-numpy and python3-pytest)" % e)
        return SKIPPED
    # Tornado (under distributed) warns of its own use of asyncio.
    quiet = ["-W", "ignore:make_current is deprecated:DeprecationWarning"]
    outcomes = Outcomes()
    status = pytest.main(["-q", "-rs", "-p", "no:cacheprovider", *quiet, *sys.argv[1:]], plugins=[outcomes])
    if status not in (pytest.ExitCode.OK, pytest.ExitCode.NO_TESTS_COLLECTED):
        return int(status)  # failures, errors, an interrupt, a usage error
    if outcomes.skips or outcomes.passed == 0:
        print("skipped: %d test(s) passed, %d skipped:" % (outcomes.passed, len(outcomes.skips)))
        for line in outcomes.skips or ["no test ran"]:
            print("  " + line)
        return SKIPPED
    return 0


if __name__ == "__main__":
    sys.exit(main())
