"""Descriptors and template banks of many meshes on a Dask cluster.

    >>> from distributed import Client
    >>> import isc.dask
    >>> client = Client("scheduler:8786")        # or a LocalCluster
    >>> d = isc.dask.describe_many(paths, client, cache="/shared/isc-cache")
    >>> bank = isc.dask.build_bank("train.csv", "train.iscbank", client, cache="/shared/isc-cache")

Each mesh is one task; with ``client=None`` the same work runs here, one
mesh after the other, and gives the same arrays and the same bank file,
byte for byte (also the same as ``isc build-bank``). Options are those of
:func:`isc.describe`; ``threads`` (the charts of one mesh) defaults to 1
on a cluster, whose parallelism is its tasks. When the workers share a
filesystem, ``cache=FOLDER`` makes them share the descriptor cache: a mesh
described once, by any worker or by the command line, is not described
again. Needs Debian's python3-distributed for a client.
"""

import sys

from . import _isc

__all__ = ["build_bank", "describe_many"]


def _describe(path, options):
    return _isc.describe(path, **options)


def _member(path, points, options):
    # A failure is a value, so that one bad mesh does not lose the others.
    try:
        return None, _isc._describe_member(path, points, **options)
    except _isc.InvalidInput as e:
        return str(e), None


class _Progress:
    """'isc: described k/n' on stderr when it is a terminal (one line,
    rewritten as meshes finish, cleared at the end), as the command line
    shows it; nothing otherwise."""

    def __init__(self, total):
        self.total, self.done = total, 0
        self.shown = total > 1 and sys.stderr.isatty()

    def tick(self):
        self.done += 1
        if self.shown:
            sys.stderr.write("\r\033[Kisc: described %d/%d" % (self.done, self.total))
            sys.stderr.flush()

    def close(self):
        if self.shown:
            sys.stderr.write("\r\033[K")
            sys.stderr.flush()


def _map(function, items, client, **kwargs):
    progress = _Progress(len(items))
    try:
        if client is None:
            results = []
            for item in items:
                results.append(function(item, **kwargs))
                progress.tick()
            return results
        from distributed import as_completed

        kwargs["options"] = dict(kwargs["options"])
        kwargs["options"].setdefault("threads", 1)
        futures = client.map(function, items, **kwargs)
        for _ in as_completed(futures):
            progress.tick()
        return client.gather(futures)
    finally:
        progress.close()


def describe_many(paths, client=None, **options):
    """{path: descriptor} for every mesh file in `paths`, each as
    isc.describe(path, **options) gives it, computed on the cluster of
    `client` (a distributed.Client), or here when it is None. Raises the
    first mesh's error (isc.InvalidInput, naming the file) if any fails."""
    paths = list(paths)
    return dict(zip(paths, _map(_describe, paths, client, options=options)))


def build_bank(manifest, out, client=None, format="auto", skip_failed=False, **options):
    """Writes the template bank of a labelled manifest (CSV with header
    file,class, paths relative to it) to `out`, as `isc build-bank MANIFEST
    -o OUT` does with the same options, byte for byte; the members are
    described on the cluster of `client` (here when it is None). mode,
    normalization, points and format are build-bank's --mode,
    --normalization, --points and --format, with its defaults (points left
    out or None: 30, or every sample when there are fewer). When meshes fail no bank is
    written (isc.InvalidInput naming the manifest and the first failure)
    unless skip_failed, which builds it from the others and warns of each
    failure. Returns the bank written, as an isc.Bank."""
    from . import Bank

    # The bank's settings (mode, normalization, points: the module's table) apart from the describe options.
    settings = {name: options.pop(name) for name in _isc._bank_keywords if name in options}
    settings = {name: value for name, value in settings.items() if value is not None}
    points = _isc._bank_points(settings, **options)
    entries, classes = _isc._read_manifest(manifest)
    files = [file for file, _, _ in entries]
    # As build-bank -o: no bank replaces the manifest or a mesh it lists, by any path or link.
    _isc._check_outputs([("out", out)], [manifest] + files)
    results = _map(_member, files, client, points=points, options=options)
    errors = [error for error, _ in results if error is not None]
    members = [(file, classes.index(label), described)
               for (file, label, _), (error, described) in zip(entries, results) if error is None]
    # Refused, warned of and built as build-bank does (the library's protocol).
    _isc._write_bank(out, manifest, classes, members, errors, len(entries), settings, format,
                     skip_failed, **options)
    return Bank(out)
