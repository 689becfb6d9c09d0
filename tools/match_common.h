#pragma once
// What match and evaluate-matches share: a mesh described per point, with
// each descriptor row carried back to a vertex id of the input file.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.h"
#include "isc/core/mesh.h"
#include "isc/descriptor/descriptor.h"

namespace isc::cli {

/// A mesh as the matching commands use it.
struct PointShape {
  std::string path;
  TriMesh input;          ///< the file as read (its vertex ids are the ones reported)
  TriMesh mesh;           ///< repaired and resampled: what was described
  Descriptor descriptor;  ///< per-point rows; descriptor.samples[r]: vertex of `mesh`
  /// Per row r: the input vertex nearest (Euclidean) to the row's resampled
  /// vertex, an id valid in the file. Exact with --vertices 0 on a clean mesh.
  std::vector<int> input_ids;
};

/// Reads, prepares, describes per point (point_descriptor) and maps rows to
/// input ids. Errors carry the file name.
PointShape describe_points(const std::string& path, const MeshOptions& intake, const DescriptorOptions& options,
                           bool every_vertex, int threads);

/// Descriptor options for per-point matching: those of describe, with
/// --order defaulting to sampling (sorted is refused later), plus --dense.
void add_point_descriptor_options(CLI::App& app, DescriptorOptions& options, bool& dense);

/// checked_descriptor_options, refusing (UsageError) the sorted row order.
DescriptorOptions to_point_descriptor_options(const DescriptorOptions& options);

}  // namespace isc::cli
