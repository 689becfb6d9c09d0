"""What the Python tests share: the tool and data locations ctest passes in
the environment (tests/CMakeLists.txt), procedural meshes, and the CLI run
the results are compared with."""

import json
import os
import subprocess

import numpy as np
import pytest

TOOL = os.environ.get("ISC_TOOL", "")
DATA = os.environ.get("ISC_DATA_DIR", "")


def torus(nu=24, nv=12, major=1.0, minor=0.4):
    """A closed torus of nu x nv vertices, outward normals: (V, F)."""
    u = 2 * np.pi * np.arange(nu) / nu
    v = 2 * np.pi * np.arange(nv) / nv
    uu, vv = np.meshgrid(u, v, indexing="ij")
    V = np.stack([(major + minor * np.cos(vv)) * np.cos(uu), (major + minor * np.cos(vv)) * np.sin(uu),
                  minor * np.sin(vv)], axis=-1).reshape(-1, 3)
    F = []
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            F += [(a, b, c), (a, c, d)]
    return V, np.array(F, dtype=np.int32)


def write_off(path, V, F):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in V:
            out.write("%r %r %r\n" % tuple(float(x) for x in p))
        for f in F:
            out.write("3 %d %d %d\n" % tuple(int(i) for i in f))
    return str(path)


def cgal_mesh(name):
    """A libcgal-demo mesh unpacked into the build tree, or a skip."""
    path = os.path.join(DATA, "cgal", name)
    if not os.path.isfile(path):
        pytest.skip("%s is absent (install libcgal-demo and reconfigure)" % path)
    return path


def run_tool(*args):
    """Runs the isc tool; returns its stdout, failing the test with its stderr."""
    if not TOOL:
        pytest.skip("ISC_TOOL is not set (run the tests through ctest)")
    done = subprocess.run([TOOL, *args], capture_output=True, text=True)
    assert done.returncode == 0, "isc %s failed: %s" % (" ".join(args), done.stderr)
    return done.stdout


def run_tool_json(*args):
    return json.loads(run_tool(*args))
