"""isc.dask on a LocalCluster of 2 worker processes: the same arrays and
the same bank file as the local path and as the command line, a cache the
workers share, and failures that name their file."""

import io
import os
import sys

import numpy as np
import pytest

import isc
import isc.dask
from conftest import run_tool, torus, write_off

distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed")

OPTIONS = dict(vertices=300, samples=60, eigenpairs=60)
CLI_OPTIONS = ["--vertices", "300", "--samples", "60", "--eigenpairs", "60"]


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


@pytest.fixture(scope="module")
def collection(tmp_path_factory):
    folder = tmp_path_factory.mktemp("collection")
    shapes = {"thin-1": torus(30, 10, 1.0, 0.25), "thin-2": torus(26, 11, 1.2, 0.3), "fat-1": torus(24, 12, 1.0, 0.5),
              "fat-2": torus(22, 14, 0.9, 0.55)}
    paths = {name: write_off(folder / (name + ".off"), *mesh) for name, mesh in shapes.items()}
    manifest = folder / "train.csv"
    manifest.write_text("file,class\n" + "".join("%s.off,%s\n" % (n, n.split("-")[0]) for n in paths))
    return folder, paths, str(manifest)


def test_describe_many_on_the_cluster_is_the_local_path(client, collection):
    _, paths, _ = collection
    files = list(paths.values())
    remote = isc.dask.describe_many(files, client, **OPTIONS)
    local = isc.dask.describe_many(files, **OPTIONS)
    assert list(remote) == files
    for f in files:
        assert remote[f].dtype == np.float32 and remote[f].shape == (60, 12)
        assert remote[f].tobytes() == local[f].tobytes() == isc.describe(f, **OPTIONS).tobytes()


def test_the_workers_share_the_cache_with_each_other_and_the_command_line(client, collection, tmp_path):
    folder, paths, manifest = collection
    cache = tmp_path / "cache"
    files = list(paths.values())
    first = isc.dask.describe_many(files, client, cache=str(cache), **OPTIONS)
    entries = sorted(os.listdir(cache))
    assert len([e for e in entries if e.endswith(".isc")]) == len(files)  # and the cache's secret
    again = isc.dask.describe_many(files, client, cache=str(cache), **OPTIONS)
    assert all(first[f].tobytes() == again[f].tobytes() for f in files)
    # build-bank finds every entry: the cache is unchanged.
    run_tool("build-bank", manifest, "-o", str(tmp_path / "cli.iscbank"), "--cache", str(cache), *CLI_OPTIONS)
    assert sorted(os.listdir(cache)) == entries


@pytest.mark.parametrize("points, name", [(0, "bank.iscbank"), (12, "bank.yml.gz"), (None, "default.iscbank")])
def test_build_bank_writes_the_bytes_of_isc_build_bank(client, collection, tmp_path, points, name):
    _, _, manifest = collection
    cli = tmp_path / ("cli-" + name)
    given = [] if points is None else ["--points", str(points)]
    run_tool("build-bank", manifest, "-o", str(cli), "--no-cache", *given, *CLI_OPTIONS)
    remote = isc.dask.build_bank(manifest, str(tmp_path / ("dask-" + name)), client, points=points, **OPTIONS)
    local = isc.dask.build_bank(manifest, str(tmp_path / ("local-" + name)), points=points, **OPTIONS)
    expected = 30 if points is None else points  # unless given, build-bank's default
    assert isinstance(remote, isc.Bank) and remote.classes == ["thin", "fat"] and remote.points == expected
    assert remote.has_global == (expected > 0)  # the fused distance needs the point sets
    assert (tmp_path / ("dask-" + name)).read_bytes() == cli.read_bytes()
    assert (tmp_path / ("local-" + name)).read_bytes() == cli.read_bytes()
    assert local.templates == remote.templates == 4


def test_a_failed_mesh_is_named_and_stops_the_bank_unless_skipped(client, collection, tmp_path):
    folder, paths, _ = collection
    broken = folder / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n")
    manifest = tmp_path / "with-broken.csv"
    manifest.write_text("file,class\n%s,thin\n%s,fat\n%s,fat\n" % (paths["thin-1"], broken, paths["fat-1"]))
    out = tmp_path / "b.iscbank"
    with pytest.raises(isc.InvalidInput) as e:
        isc.dask.build_bank(str(manifest), str(out), client, **OPTIONS)
    assert str(e.value).startswith("%s: 1 of 3 meshes failed; no bank written" % manifest)
    assert str(broken) in str(e.value)
    assert not out.exists()
    with pytest.warns(UserWarning, match=str(broken)):
        bank = isc.dask.build_bank(str(manifest), str(out), client, skip_failed=True, **OPTIONS)
    assert bank.templates == 2
    with pytest.raises(isc.InvalidInput, match="^" + str(broken) + ": "):
        isc.dask.describe_many([str(broken)], client, **OPTIONS)


def test_progress_is_shown_on_a_terminal_only(client, collection, monkeypatch):
    _, paths, _ = collection
    files = list(paths.values())

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    for where in (None, client):
        terminal = Terminal()
        monkeypatch.setattr(sys, "stderr", terminal)
        isc.dask.describe_many(files, where, **OPTIONS)
        shown = terminal.getvalue()
        assert "isc: described 1/4" in shown and "isc: described 4/4" in shown, shown
        assert shown.endswith("\r\033[K"), "the line is cleared at the end"
        plain = io.StringIO()
        monkeypatch.setattr(sys, "stderr", plain)
        isc.dask.describe_many(files, where, **OPTIONS)
        assert plain.getvalue() == ""


def test_build_bank_never_writes_over_its_manifest_or_a_mesh_it_lists(collection, tmp_path):
    # As build-bank -o: named directly, through a symbolic link or a hard link, before any work.
    folder, paths, manifest = collection
    member = paths["fat-1"]
    before = open(member, "rb").read()
    soft, hard = tmp_path / "soft.off", tmp_path / "hard.off"
    os.symlink(member, soft)
    os.link(member, hard)
    for out in (member, str(soft), str(hard), manifest):
        with pytest.raises(isc.UsageError, match="is an input of this call"):
            isc.dask.build_bank(manifest, out, **OPTIONS)
    assert open(member, "rb").read() == before


def test_build_bank_checks_out_before_any_mesh_is_described(collection, tmp_path):
    # As build-bank -o, by the same library check: a destination that cannot be written fails
    # at once, not after the meshes (here one that fails too) were described.
    folder, paths, _ = collection
    broken = folder / "broken-early.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n")
    manifest = tmp_path / "early.csv"
    manifest.write_text("file,class\n%s,thin\n%s,fat\n" % (paths["thin-1"], broken))
    for out in (tmp_path / "no" / "such" / "b.iscbank", tmp_path):
        with pytest.raises(isc.InvalidInput, match="^" + str(out) + ": "):
            isc.dask.build_bank(str(manifest), str(out), **OPTIONS)
