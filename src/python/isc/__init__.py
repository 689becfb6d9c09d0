"""isc: intrinsic shape context (ISC-HKS) descriptors of triangle meshes,
their classification against template banks, and dense correspondence.

Every function that takes a mesh takes a file path (.off, .ply, .obj, .stl)
or a pair (V, F) of arrays: V real (n, 3), F integer (m, 3). Options have
the command line's names, underscored (``angular_bins`` for
``--angular-bins``), and its defaults; the results are the command line's,
bit for bit. Errors raise :class:`InvalidInput` (bad files and meshes, with
the command line's one-line message naming the file) or :class:`UsageError`
(a wrong call), both ``ValueError``; repairs made to a mesh are
:class:`RepairWarning` warnings.

    >>> import isc
    >>> d = isc.describe("man.off")                 # float32 (500, 12)
    >>> isc.Bank().classify("man.off")["predictions"]
    {'fused': {'class': 'human', 'score': ..., 'unknown': False}}
"""

import collections as _collections
import os as _os

from . import _layout
from ._isc import (
    InvalidInput,
    RepairWarning,
    UsageError,
    __version__,
    describe,
    hks,
    match,
    read_descriptor,
    read_mesh,
    simplify,
    spectrum,
)
from ._isc import _Bank, _laplacian

__all__ = [
    "Bank",
    "CsrMatrix",
    "InvalidInput",
    "RepairWarning",
    "UsageError",
    "default_bank_path",
    "describe",
    "hks",
    "laplacian",
    "match",
    "read_descriptor",
    "read_mesh",
    "simplify",
    "spectrum",
]

DEFAULT_BANK = "shrec07-20class.iscbank"

CsrMatrix = _collections.namedtuple("CsrMatrix", ["data", "indices", "indptr", "shape"])
CsrMatrix.__doc__ = """A sparse matrix in compressed sparse row form, as
scipy.sparse.csr_matrix((data, indices, indptr), shape) reads it: what
laplacian() returns when SciPy is not installed."""


def default_bank_path():
    """The shipped 20-class SHREC 2007 bank: $ISC_TEMPLATES_DIR/<bank> when
    that variable is set, else the share/isc/templates folder of the build
    tree or of the install this package belongs to."""
    folder = _os.environ.get("ISC_TEMPLATES_DIR")
    if folder:
        return _os.path.join(folder, DEFAULT_BANK)
    here = _os.path.dirname(_os.path.abspath(__file__))
    tried = []
    for relative in _layout.TEMPLATE_FOLDERS:
        candidate = _os.path.normpath(_os.path.join(here, relative, DEFAULT_BANK))
        if _os.path.isfile(candidate):
            return candidate
        tried.append(_os.path.dirname(candidate))
    raise InvalidInput(
        "cannot find the default bank %s in %s; give Bank(path) or set ISC_TEMPLATES_DIR"
        % (DEFAULT_BANK, " or ".join(tried))
    )


class Bank(_Bank):
    """A template bank (binary .iscbank or YAML), read once: ``Bank()`` is
    the shipped 20-class bank, ``Bank(path)`` one that ``isc build-bank``
    wrote. ``classes``, ``options`` (the descriptor parameters, as the
    command line spells them), ``vertices``, ``templates``, ``points`` and
    ``has_global`` describe it; ``classify(mesh, metric=None, by=None,
    **options)`` classifies a mesh as ``isc classify --json`` does."""

    def __init__(self, path=None):
        super().__init__(default_bank_path() if path is None else path)

    def __repr__(self):
        return "isc.Bank(%r: %d classes, %d templates)" % (self.path, len(self.classes), self.templates)


def _sparse(csr, use_scipy):
    if use_scipy:
        import scipy.sparse

        return scipy.sparse.csr_matrix((csr.data, csr.indices, csr.indptr), shape=csr.shape)
    return csr


def _have_scipy():
    try:
        import scipy.sparse  # noqa: F401
    except ImportError:
        return False
    return True


def laplacian(mesh, kind="idt"):
    """The Laplace-Beltrami operator of the mesh as given (no repair or
    resampling: see simplify), as (W, M) with W phi = lambda M phi: W the
    symmetric positive semi-definite stiffness (W = -Delta), M the diagonal
    mass. kind: 'graph', 'normalized', 'cotan' or 'idt' (the intrinsic
    Delaunay cotangent operator, the default). Both are scipy.sparse CSR
    matrices when SciPy is installed, CsrMatrix tuples otherwise."""
    return _laplacian_as(mesh, kind, _have_scipy())


def _laplacian_as(mesh, kind, use_scipy):
    import numpy

    data, indices, indptr, n, mass = _laplacian(mesh, kind)
    W = CsrMatrix(data, indices, indptr, (n, n))
    M = CsrMatrix(numpy.asarray(mass, dtype=numpy.float64), numpy.arange(n, dtype=numpy.int32),
                  numpy.arange(n + 1, dtype=numpy.int32), (n, n))
    return _sparse(W, use_scipy), _sparse(M, use_scipy)
