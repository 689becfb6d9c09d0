"""Ctrl-C during a long call: KeyboardInterrupt within half a second of
the signal, from any stage (the signal is sent at several moments of each
call), on one thread or several, and no output left behind."""

import os
import shutil
import signal
import threading
import time

import pytest

import isc
import isc.dask
from conftest import cgal_mesh

# Under half a second from the signal to the exception, as promised (README,
# "Python"); the calls below take 2 s to 10 s when not interrupted.
PROMPT = 0.5


def seconds_to_interrupt(call, delay):
    """Runs call() here, in the main thread, with SIGINT sent to the process
    (as Ctrl-C sends it) `delay` seconds in; the seconds from the signal to
    the KeyboardInterrupt."""
    sent = []

    def send():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(delay, send)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
        caught = time.monotonic()
    finally:
        timer.cancel()
        timer.join()
    assert sent, "the call ended before the signal"
    return caught - sent[0]


@pytest.fixture(scope="module")
def man():
    return cgal_mesh("man.off")


@pytest.fixture(scope="module")
def small_man(man):
    # The resampled man as arrays: describe's work without the intake's.
    return isc.simplify(man)


@pytest.fixture(scope="module")
def calls(man, small_man):
    """The long calls, by name, with how long each takes uninterrupted on
    this machine now (its load varies): the signal goes at fractions of it."""
    bank = isc.Bank()
    table = {
        "describe": lambda: isc.describe(man),
        "describe on one thread": lambda: isc.describe(small_man, vertices=0, threads=1),
        "match": lambda: isc.match(man, man, vertices=1000),
        "classify": lambda: bank.classify(small_man),
    }
    timed = {}
    for name, call in table.items():
        start = time.monotonic()
        call()
        timed[name] = (call, time.monotonic() - start)
    return timed


# The moments: describe's intake (resampling), spectrum, sampling and charts;
# match's intake and spectra of both meshes, then the maps' refinement.
@pytest.mark.parametrize("name", ["describe", "describe on one thread", "match", "classify"])
@pytest.mark.parametrize("moment", [0.1, 0.4, 0.7])
def test_a_long_call_stops_within_half_a_second(calls, name, moment):
    call, duration = calls[name]
    assert seconds_to_interrupt(call, moment * duration) < PROMPT


def test_spectrum_of_a_large_mesh_stops_within_half_a_second(man):
    mesh = isc.read_mesh(man)  # 17495 vertices: half a minute's solve
    assert seconds_to_interrupt(lambda: isc.spectrum(mesh), 1.0) < PROMPT


def test_an_interrupted_cache_and_bank_keep_nothing(calls, man, tmp_path):
    cache = tmp_path / "cache"
    duration = calls["describe"][1]
    assert seconds_to_interrupt(lambda: isc.describe(man, cache=str(cache)), 0.5 * duration) < PROMPT
    assert not cache.exists() or os.listdir(cache) == []
    meshes = tmp_path / "meshes"
    meshes.mkdir()
    shutil.copy(man, meshes / "a.off")
    shutil.copy(man, meshes / "b.off")
    manifest = meshes / "m.csv"
    manifest.write_text("file,class\na.off,human\nb.off,other\n")
    bank = tmp_path / "b.iscbank"
    # In the second member's description.
    assert seconds_to_interrupt(lambda: isc.dask.build_bank(str(manifest), str(bank)), 1.5 * duration) < PROMPT
    assert sorted(os.listdir(tmp_path)) in (["meshes"], ["cache", "meshes"])
    assert sorted(os.listdir(meshes)) == ["a.off", "b.off", "m.csv"]


def test_the_module_still_works_after_an_interrupt(small_man):
    seconds_to_interrupt(lambda: isc.describe(small_man, vertices=0), 0.5)
    d = isc.describe(small_man, vertices=0, samples=50, eigenpairs=60)
    assert d.shape == (50, 12)
