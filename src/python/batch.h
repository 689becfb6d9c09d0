#pragma once
// The pieces isc.dask (isc/dask.py) spreads over a cluster and gathers
// again: a manifest read as build-bank reads it, one member's descriptors
// as build-bank computes them, and the bank built and written from the
// gathered members, byte for byte what `isc build-bank` writes.

#include <pybind11/pybind11.h>

namespace isc::python {

/// Adds _read_manifest, _describe_member and _write_bank to the module.
void add_batch_functions(pybind11::module_& m);

}  // namespace isc::python
