"""The module's results are the command line's, bit for bit: descriptors,
classifications, signatures and dense maps, on libcgal-demo's meshes and a
procedural torus."""

import csv
import os
import shutil

import numpy as np
import pytest

import isc
from conftest import cgal_mesh, run_tool, run_tool_json, torus, write_off

FAST = ["--vertices", "500", "--samples", "100", "--eigenpairs", "80"]
FAST_KW = dict(vertices=500, samples=100, eigenpairs=80)


@pytest.mark.parametrize("order", ["sorted", "canonical", "sampling"])
def test_describe_writes_the_bytes_of_isc_describe(tmp_path, order):
    mesh = cgal_mesh("man.off")
    run_tool("describe", mesh, "-o", str(tmp_path), "--order", order, *FAST)
    written = isc.read_descriptor(str(tmp_path / "man.yml.gz"))
    mine = isc.describe(mesh, order=order, **FAST_KW)
    assert written.dtype == mine.dtype == np.float32
    assert written.shape == mine.shape == (100, 12)
    assert written.tobytes() == mine.tobytes()


def entries_of(cache):
    """The descriptor entries in a cache folder (not its secret), sorted."""
    return sorted(e for e in os.listdir(cache) if e.endswith(".isc"))


def test_the_cache_gives_the_same_bytes_and_is_the_command_lines(tmp_path):
    mesh = cgal_mesh("man.off")
    cache = tmp_path / "cache"
    first = isc.describe(mesh, cache=str(cache), **FAST_KW)
    entries = os.listdir(cache)
    assert len([e for e in entries if e.endswith(".isc")]) == 1  # and the cache's secret
    again = isc.describe(mesh, cache=cache, **FAST_KW)
    assert first.tobytes() == again.tobytes() == isc.describe(mesh, **FAST_KW).tobytes()
    assert os.listdir(cache) == entries
    # build-bank finds the entry the module stored: nothing new is written.
    manifest = tmp_path / "m.csv"
    manifest.write_text("file,class\n%s,human\n" % mesh)
    run_tool("build-bank", str(manifest), "-o", str(tmp_path / "b.iscbank"), "--cache", str(cache), *FAST)
    assert os.listdir(cache) == entries


def test_classify_returns_what_isc_classify_json_prints(tmp_path):
    mesh = cgal_mesh("man.off")
    bank = isc.Bank()
    assert len(bank.classes) == 20 and "human" in bank.classes
    assert bank.path.endswith("shrec07-20class.iscbank") and bank.has_global
    # Each side describes the man once at the bank's 2000 vertices, into a
    # cache of its own; the other metrics then read that cache, as they
    # would the same description made again (test_the_cache_gives_...).
    cli_cache, module_cache = str(tmp_path / "cli"), str(tmp_path / "module")
    cli = run_tool_json("classify", mesh, "--json", "--cache", cli_cache)
    # The module's cache gets the same secret, so that its entry, whose MAC
    # the secret keys, can be compared byte for byte.
    os.makedirs(module_cache)
    shutil.copyfile(os.path.join(cli_cache, "secret"), os.path.join(module_cache, "secret"))
    os.chmod(os.path.join(module_cache, "secret"), 0o600)
    assert bank.classify(mesh, cache=module_cache) == cli[0]
    assert cli[0]["predictions"]["fused"]["class"] == "human"
    # The two descriptions, stored under the same key, are the same bytes.
    entries = entries_of(cli_cache)
    assert len(entries) == 1 and entries_of(module_cache) == entries
    with open(os.path.join(cli_cache, entries[0]), "rb") as a, open(os.path.join(module_cache, entries[0]), "rb") as b:
        assert a.read() == b.read()
    all_metrics = run_tool_json("classify", mesh, "--json", "--cache", cli_cache, "--metric", "all")
    assert bank.classify(mesh, metric="all", cache=module_cache) == all_metrics[0]
    V, F = isc.read_mesh(mesh)
    from_arrays = bank.classify((V, F), by="template")
    assert from_arrays["file"] == "(V, F)"
    assert from_arrays["predictions"] == run_tool_json("classify", mesh, "--json", "--cache", cli_cache, "--by",
                                                       "template")[0]["predictions"]


def test_classify_refuses_what_the_command_line_refuses(tmp_path):
    bank = isc.Bank()
    mesh = torus()
    with pytest.raises(isc.UsageError, match="^metric goes with by='template'$"):
        bank.classify(mesh, metric="sqdiff", by="fused")
    # A bank without point sets (the fuzzers' seed, built with --points 0).
    plain = isc.Bank(os.path.join(os.path.dirname(__file__), "..", "fuzz", "corpus", "fuzz_bank", "tiny.yml"))
    assert plain.points == 0 and not plain.has_global
    with pytest.raises(isc.UsageError, match=r": the bank holds no per-point descriptors for by='matching'"):
        plain.classify(mesh, by="matching")
    with pytest.raises(isc.UsageError, match=r": the bank holds no per-point descriptors for by='fused'"):
        plain.classify(mesh, by="fused")
    with pytest.raises(isc.UsageError, match="^by: unknown scoring 'nearest'"):
        bank.classify(mesh, by="nearest")
    with pytest.raises(isc.UsageError, match="^Bank.classify: unknown option 'samples'"):
        bank.classify(mesh, samples=10)
    # As isc classify --vertices: the bank's count is the only one.
    with pytest.raises(isc.UsageError, match=r": the bank's meshes were resampled to 2000 vertices, not 500$"):
        bank.classify(mesh, vertices=500)
    # ISC_TEMPLATES_DIR names the folder, as for the command line.
    os.environ["ISC_TEMPLATES_DIR"] = str(tmp_path)
    try:
        with pytest.raises(isc.InvalidInput) as e:
            isc.Bank()
    finally:
        del os.environ["ISC_TEMPLATES_DIR"]
    assert str(e.value) == str(tmp_path / "shrec07-20class.iscbank") + ": cannot open bank file"


def test_a_bank_with_points_classifies_by_matching_as_the_command_line(tmp_path):
    mesh = cgal_mesh("man.off")
    other = write_off(tmp_path / "torus.off", *torus())
    manifest = tmp_path / "m.csv"
    manifest.write_text("file,class\n%s,human\n%s,torus\n" % (mesh, other))
    bank_path = str(tmp_path / "b.iscbank")
    # The man described once per side: by build-bank into the command line's
    # cache (where its classify finds it), and by the module's first classify.
    cli_cache, module_cache = str(tmp_path / "cli"), str(tmp_path / "module")
    run_tool("build-bank", str(manifest), "-o", bank_path, "--points", "20", "--cache", cli_cache, *FAST)
    bank = isc.Bank(bank_path)
    assert bank.classes == ["human", "torus"] and bank.points == 20 and bank.vertices == 500
    assert bank.options["samples"] == "100"
    for by in ("matching", "template", "fused"):
        cli = run_tool_json("classify", mesh, "--bank", bank_path, "--json", "--cache", cli_cache, "--by", by)
        assert bank.classify(mesh, by=by, cache=module_cache) == cli[0]
    assert len(entries_of(cli_cache)) == 2 and len(entries_of(module_cache)) == 1


def test_hks_of_the_simplified_mesh_is_isc_hks(tmp_path):
    mesh = cgal_mesh("man.off")
    run_tool("hks", mesh, "-o", str(tmp_path / "h.ply"), "--csv", str(tmp_path / "h.csv"), "--vertices", "400",
             "--times", "log:8", "-k", "60")
    with open(tmp_path / "h.csv") as f:
        rows = list(csv.reader(f))
    times = np.array([float(t) for t in rows[0][1:]])
    table = np.array([[float(x) for x in r[1:]] for r in rows[1:]])
    h, t = isc.hks(isc.simplify(mesh, vertices=400), times="log:8", eigenpairs=60)
    # The CSV has 9 significant digits.
    assert h.shape == table.shape == (400, 8)
    assert np.allclose(t, times, rtol=1e-8, atol=0)
    assert np.allclose(h, table, rtol=1e-8, atol=1e-300)


def test_match_is_isc_match(tmp_path):
    a = cgal_mesh("man.off")
    V, F = isc.read_mesh(a)
    # B: the same man turned and moved, its vertices renumbered.
    rng = np.random.default_rng(3)
    order = rng.permutation(len(V))
    inverse = np.argsort(order)
    c, s = np.cos(0.7), np.sin(0.7)
    Vb = (V[order] @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T) + [0.3, -1.0, 2.0]
    b = write_off(tmp_path / "b.off", Vb, inverse[F])
    run_tool("match", a, b, "-o", str(tmp_path / "map.csv"), "--vertices", "400", "--zoomout-to", "60",
             "--select-at", "30", "--basis", "10,20")
    with open(tmp_path / "map.csv") as f:
        rows = list(csv.DictReader(f))
    pairs, costs = isc.match(a, b, vertices=400, zoomout_to=60, select_at=30, basis=[10, 20])
    assert pairs.shape == (len(V), 2) and costs.shape == (len(V),)
    assert np.array_equal(pairs[:, 0], np.arange(len(V)))
    assert np.array_equal(pairs[:, 1], [int(r["b"]) for r in rows])
    assert np.array_equal(costs, [float(r["cost"]) for r in rows])
    # Most vertices land on (near) their own image.
    assert np.mean(np.linalg.norm(Vb[pairs[:, 1]] - Vb[inverse], axis=1) < 0.05 * np.ptp(V, axis=0).max()) > 0.8
