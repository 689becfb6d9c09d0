"""The keywords of each function are its option families' tables (the
module's _parameters, read from the library's tables), with the tables'
ranges, and the command line states the same ranges."""

import re

import pytest

import isc
from isc import _isc
from conftest import run_tool, torus

TABLES = _isc._parameters

# Each function's keywords: the tables it binds, and what it adds of its own.
FUNCTIONS = {
    "simplify": (lambda **kw: isc.simplify(torus(), **kw), ["intake"], []),
    "spectrum": (lambda **kw: isc.spectrum(torus(), **kw), ["spectral"], []),
    "hks": (lambda **kw: isc.hks(torus(), **kw), ["spectral"], ["times"]),
    "describe": (lambda **kw: isc.describe(torus(), **kw), ["descriptor", "intake"], ["threads", "cache"]),
    "match": (lambda **kw: isc.match(torus(), torus(), **kw), ["dense_match", "intake"], ["threads"]),
}


def names_taken(call):
    with pytest.raises(isc.UsageError) as e:
        call(no_such_option=1)
    taken = re.search(r"\(it takes (.*)\)$", str(e.value)).group(1)
    return set(taken.split(", "))


@pytest.mark.parametrize("function", sorted(FUNCTIONS))
def test_each_function_takes_exactly_its_tables_names(function):
    call, tables, extra = FUNCTIONS[function]
    expected = set(extra)
    for table in tables:
        expected |= {name for name, _, _ in TABLES[table]}
    assert names_taken(call) == expected


@pytest.mark.parametrize("function", sorted(FUNCTIONS))
def test_each_range_is_the_tables(function):
    call, tables, _ = FUNCTIONS[function]
    checked = 0
    for table in tables:
        for name, lo, hi in TABLES[table]:
            if lo > hi or name in ("radii",):
                continue
            for bad in (lo - 1, hi + 1):
                with pytest.raises(isc.UsageError, match=r"^%s: .* is not in \[%d, %d\]" % (name, lo, hi)):
                    call(**{name: [bad] if name == "basis" else bad})
            checked += 1
    assert checked > 0


def test_the_command_line_states_the_same_ranges():
    for command, table in (("match", "dense_match"), ("spectrum", "spectral"), ("simplify", "intake")):
        help_text = run_tool(command, "--help")
        for name, lo, hi in TABLES[table]:
            if lo > hi:
                continue
            flag = name.replace("_", "-")
            line = next(l for l in help_text.splitlines() if re.search(r"(^|,)--%s " % flag, l.strip()))
            bound = "%g - %g" % (lo, hi) if flag == "orientation-weight" else "%d - %d" % (lo, hi)
            assert ("in [%s]" % bound) in line, (command, line)


def test_the_dense_cross_checks_are_the_librarys_in_keyword_spelling():
    with pytest.raises(isc.UsageError, match=r"^select_at 50 is beyond zoomout_to 40$"):
        isc.match(torus(), torus(), select_at=50, zoomout_to=40)
    with pytest.raises(isc.UsageError, match=r"^basis 50 is beyond select_at 40 "):
        isc.match(torus(), torus(), basis=[50])


def test_the_bank_keywords_are_the_bank_table():
    assert sorted(_isc._bank_keywords) == sorted(name for name, _, _ in TABLES["bank"])


def test_the_scoring_table_is_the_command_lines():
    # evaluate-retrieval binds the whole scoring table, with its ranges.
    assert [name for name, _, _ in TABLES["scoring"]] == ["by", "metric", "normalization", "points"]
    help_text = run_tool("evaluate-retrieval", "--help")
    for name, lo, hi in TABLES["scoring"]:
        line = next(l for l in help_text.splitlines() if l.strip().startswith("--%s " % name))
        if lo <= hi:
            assert ("in [%d - %d]" % (lo, hi)) in line, line


def test_bank_classify_reads_metric_and_by_as_the_scoring_table():
    bank = isc.Bank()
    mesh = torus()
    with pytest.raises(isc.UsageError, match=r"^metric: unknown metric 'nearest' \(expected .*ccoeff_normed\) \(or all\)$"):
        bank.classify(mesh, metric="nearest", by="template")
    with pytest.raises(isc.UsageError, match=r"^by: expected"):
        bank.classify(mesh, by=3)
    # The metric's name is read once it is known to go with the method.
    with pytest.raises(isc.UsageError, match="^metric goes with by='template'$"):
        bank.classify(mesh, metric="nearest", by="fused")
