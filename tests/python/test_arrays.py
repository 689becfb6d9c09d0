"""The module on arrays: meshes in and out, the operators' invariants on a
torus, options and errors."""

import threading
import time
import warnings

import numpy as np
import pytest

import isc
from conftest import torus, write_off

SMALL = dict(vertices=0, samples=60, eigenpairs=60, quantiles=12)


def test_read_mesh_gives_the_file_as_written(tmp_path):
    V, F = torus(8, 6)
    V, F = isc.read_mesh(write_off(tmp_path / "t.off", V, F))
    assert V.dtype == np.float64 and V.shape == (48, 3)
    assert F.dtype == np.int32 and F.shape == (96, 3)
    expected_V, expected_F = torus(8, 6)
    assert np.array_equal(V, expected_V) and np.array_equal(F, expected_F)
    # A path-like object is a path too.
    V2, _ = isc.read_mesh(tmp_path / "t.off")
    assert np.array_equal(V2, V)


def test_arrays_and_their_file_give_the_same_descriptor(tmp_path):
    V, F = torus()
    path = write_off(tmp_path / "t.off", V, F)
    a = isc.describe(path, **SMALL)
    b = isc.describe((V, F), **SMALL)
    # Lists, other integer types and Fortran order are the same mesh.
    c = isc.describe((np.asfortranarray(V), F.astype(np.uint64)), **SMALL)
    d = isc.describe((V.tolist(), F.tolist()), **SMALL)
    assert a.dtype == np.float32 and a.shape == (12, 12)
    assert a.tobytes() == b.tobytes() == c.tobytes() == d.tobytes()
    # The result views the library's matrix: no copy was made.
    assert not a.flags.owndata and a.flags.c_contiguous


def test_descriptor_does_not_depend_on_threads():
    mesh = torus()
    one = isc.describe(mesh, threads=1, **SMALL)
    assert one.tobytes() == isc.describe(mesh, threads=2, **SMALL).tobytes()
    assert one.tobytes() == isc.describe(mesh, threads=0, **SMALL).tobytes()


def test_options_take_the_command_lines_spellings_and_python_values():
    mesh = torus()
    as_text = isc.describe(mesh, radii="0.1,0.2", times="log:5", signature="hks+wks", **SMALL)
    as_lists = isc.describe(mesh, radii=[0.1, 0.2], times="log:5", signature=["hks", "wks"], **SMALL)
    assert as_text.tobytes() == as_lists.tobytes()
    # 2 rings x 4 bins x 2 fields (one per signature).
    assert as_text.shape == (12, 16)
    explicit = isc.describe(mesh, times=[0.5, 1.0, 2.0], field="all", order="sampling", vertices=0, samples=30,
                            eigenpairs=40)
    assert explicit.shape == (30, 3 * 4 * 3)


def test_laplacian_invariants_on_a_torus():
    V, F = torus()
    W, M = isc.laplacian((V, F))
    W, M = W.toarray(), M.toarray()
    assert np.allclose(W, W.T, atol=1e-12)
    assert np.allclose(W.sum(axis=1), 0.0, atol=1e-10)
    # The mass sums to the surface area, computed here from the triangles.
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1).sum()
    assert np.isclose(np.diag(M).sum(), area, rtol=1e-12)
    assert np.count_nonzero(M - np.diag(np.diag(M))) == 0
    # Without SciPy: the same matrices as CSR tuples.
    Wc, Mc = isc._laplacian_as((V, F), "cotan", use_scipy=False)
    assert isinstance(Wc, isc.CsrMatrix) and Wc.shape == (len(V), len(V))
    dense = np.zeros(Wc.shape)
    for r in range(Wc.shape[0]):
        for k in range(Wc.indptr[r], Wc.indptr[r + 1]):
            dense[r, Wc.indices[k]] = Wc.data[k]
    Ws, _ = isc.laplacian((V, F), kind="cotan")
    assert np.array_equal(dense, Ws.toarray())


def test_spectrum_solves_the_generalized_problem():
    mesh = torus()
    values, vectors = isc.spectrum(mesh, eigenpairs=12)
    assert values.shape == (12,) and vectors.shape == (len(mesh[0]), 12)
    assert abs(values[0]) < 1e-8 and np.all(np.diff(values) >= 0)
    W, M = isc.laplacian(mesh)
    assert np.allclose(vectors.T @ (M @ vectors), np.eye(12), atol=1e-8)
    residual = W @ vectors - (M @ vectors) * values
    assert np.abs(residual).max() < 1e-6 * max(1.0, values[-1])


def test_hks_is_the_sum_over_the_spectrum():
    mesh = torus()
    times = [0.05, 0.2, 1.0]
    h, t = isc.hks(mesh, times=times, eigenpairs=40)
    assert np.array_equal(t, times)
    values, vectors = isc.spectrum(mesh, eigenpairs=40)
    expected = (vectors ** 2) @ np.exp(-np.outer(values, t))
    assert np.allclose(h, expected, rtol=1e-10, atol=1e-14)


def test_simplify_resamples_and_warns_of_repairs(tmp_path):
    V, F = torus()
    # A second copy of the torus far away: intake keeps the larger component
    # (here the first) and says so.
    V2 = np.vstack([V, V * 0.5 + 10.0])
    F2 = np.vstack([F, F[: len(F) // 2 * 2] + len(V)])
    path = write_off(tmp_path / "two.off", V2, F2)
    with pytest.warns(isc.RepairWarning) as caught:
        out_V, out_F = isc.simplify(path, vertices=100)
    assert out_V.shape == (100, 3) and out_F.dtype == np.int32
    assert all(str(w.message).startswith(path + ": ") for w in caught)
    with pytest.warns(isc.RepairWarning) as caught:
        isc.simplify((V2, F2), vertices=0)
    assert all(str(w.message).startswith("(V, F): ") for w in caught)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        kept_V, _ = isc.simplify((V, F), vertices=0)  # a clean mesh: no warning
    assert np.array_equal(kept_V, V)


def test_computation_releases_the_gil():
    mesh = torus(60, 30)
    span = {}

    def work():
        span["start"] = time.monotonic()
        isc.describe(mesh, vertices=0, samples=400, eigenpairs=200)
        span["end"] = time.monotonic()

    worker = threading.Thread(target=work)
    worker.start()
    ticks = []
    while worker.is_alive():
        ticks.append(time.monotonic())
        time.sleep(0.005)
    worker.join()
    # With the GIL held throughout, this thread could not run between the
    # two stamps at all.
    inside = [t for t in ticks if span["start"] + 0.05 < t < span["end"] - 0.05]
    assert span["end"] - span["start"] > 0.2, "too quick to tell"
    assert len(inside) >= 10


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda m: isc.describe(m, samplez=3), "describe: unknown option 'samplez' (it takes absolute_radii,"),
        (lambda m: isc.describe(m, samples="many"), "samples: expected an integer, not str"),
        (lambda m: isc.describe(m, samples=True), "samples: expected an integer, not bool"),
        (lambda m: isc.describe(m, samples=0), "samples: 0 is not in [1, 1000000]"),
        (lambda m: isc.describe(m, threads=-1), "threads: -1 is not in [0, 1024]"),
        (lambda m: isc.describe(m, radii="0.1,x"), "radii: 'x' is not a number"),
        (lambda m: isc.describe(m, order="random"), "order: unknown row order 'random'"),
        (lambda m: isc.describe(m, absolute_radii=1), "absolute_radii: expected True or False, not int"),
        (lambda m: isc.describe(m, radii=[0.3, 0.2]), "descriptor: radii must be positive, increasing"),
        (lambda m: isc.describe(m, cache="/tmp/isc-cache"), "cache: descriptors of arrays are not cached"),
        (lambda m: isc.laplacian(m, kind="bogus"), "kind: unknown Laplacian 'bogus'"),
        (lambda m: isc.hks(m, eigenpairs="auto"), "eigenpairs='auto' needs times that do not depend on the"),
        (lambda m: isc.describe(42), "mesh: expected a file path or a (V, F) pair of arrays, not int"),
        (lambda m: isc.describe((m[0][:, :2], m[1])), "V: expected a real array of shape (n, 3), not an array of "
                                                         "shape (288, 2)"),
        (lambda m: isc.describe((m[0], m[1].astype(float))), "F: expected an integer array of shape (m, 3), not an "
                                                               "array of dtype float64"),
        (lambda m: isc.match(m, m, basis=[50]), "basis 50 is beyond select_at 40"),
        # Every real option refuses NaN and infinity, naming itself, before any work.
        (lambda m: isc.describe(m, radii=[0.1, float("nan")]), "radii: nan is not a finite number"),
        (lambda m: isc.describe(m, radii="0.1,inf"), "radii: inf is not a finite number"),
        (lambda m: isc.describe(m, radii="-inf"), "radii: -inf is not a finite number"),
        (lambda m: isc.hks(m, times=[1.0, float("inf")]), "times: inf is not a finite number"),
        (lambda m: isc.describe(m, times=(float("nan"),)), "times: nan is not a finite number"),
        (lambda m: isc.match(m, m, orientation_weight=float("nan")), "orientation_weight: nan is not a finite number"),
        (lambda m: isc.match(m, m, orientation_weight=float("-inf")), "orientation_weight: -inf is not a finite "),
    ],
)
def test_wrong_calls_are_usage_errors(call, message):
    with pytest.raises(isc.UsageError) as e:
        call(torus())
    assert str(e.value).startswith(message), str(e.value)
    assert isinstance(e.value, ValueError)


def test_bad_meshes_and_files_are_invalid_input_naming_the_file(tmp_path):
    V, F = torus()
    with pytest.raises(isc.InvalidInput, match=r"^face 0 has index 1000 out of range \(288 vertices\)$"):
        isc.describe((V, np.vstack([[0, 1, 1000], F])))
    with pytest.raises(isc.InvalidInput, match=r"^face 5 has index -1 out of range"):
        F2 = F.copy()
        F2[5, 2] = -1
        isc.simplify((V, F2))
    missing = str(tmp_path / "missing.off")
    with pytest.raises(isc.InvalidInput) as e:
        isc.describe(missing)
    assert str(e.value).startswith(missing + ": cannot open")
    assert isinstance(e.value, ValueError)
    garbage = tmp_path / "garbage.off"
    garbage.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    for call in (isc.read_mesh, isc.describe, isc.simplify, isc.laplacian, isc.spectrum, isc.hks):
        with pytest.raises(isc.InvalidInput) as e:
            call(str(garbage))
        assert str(e.value).startswith(str(garbage) + ": "), str(e.value)
        assert "\n" not in str(e.value)
    with pytest.raises(isc.InvalidInput, match="^" + str(garbage) + ": "):
        isc.read_descriptor(str(garbage))
    with pytest.raises(isc.InvalidInput, match="^" + str(garbage) + ": "):
        isc.Bank(str(garbage))


@pytest.mark.parametrize("path, why", [
    (b"/tmp/\xff\xfe.off", r"mesh: the path b'/tmp/\\xff\\xfe.off' is not UTF-8"),
    ("/tmp/\udcff.off", r"mesh: the path b'/tmp/\\xff.off' is not UTF-8"),  # os.fsdecode's spelling of it
    ("/tmp/a\0b.off", r"mesh: the path b'/tmp/a\\x00b.off' holds a NUL byte, which no file name can$"),
    (b"/tmp/a\0b.off", r"mesh: the path b'/tmp/a\\x00b.off' holds a NUL byte"),
])
def test_paths_no_file_can_have_are_invalid_input_with_a_reason(path, why):
    for call in (isc.describe, isc.simplify, isc.read_mesh, lambda p: isc.match(p, torus())):
        with pytest.raises(isc.InvalidInput, match="^" + why.replace("mesh: ", "(mesh|path|a): ")) as e:
            call(path)
        assert "\n" not in str(e.value)
    with pytest.raises(isc.InvalidInput, match="^path: the path"):
        isc.Bank(path)
    with pytest.raises(isc.InvalidInput, match="^cache: the path"):
        isc.describe("/tmp/x.off", cache=path)


def test_match_names_each_meshes_repairs(tmp_path):
    V, F = torus()
    clean = write_off(tmp_path / "clean.off", V, F)
    two = write_off(tmp_path / "two.off", np.vstack([V, V * 0.5 + 10.0]), np.vstack([F, F + len(V)]))
    with pytest.warns(isc.RepairWarning) as caught:
        pairs, costs = isc.match(clean, two, vertices=200, zoomout_to=40, select_at=30, basis=[10, 20])
    assert caught and all(str(w.message).startswith(two + ": ") for w in caught)
    assert pairs.shape == (len(V), 2) and pairs.dtype == np.int64 and costs.shape == (len(V),)
    assert pairs[:, 1].min() >= 0 and pairs[:, 1].max() < 2 * len(V)
