#pragma once
// Mesh intake, the first stage of every pipeline: read a file, check it and
// repair it (or refuse it), resample it to a fixed vertex count.

#include <cstddef>
#include <functional>
#include <string>

#include "isc/core/mesh.h"

namespace isc {

struct IntakeOptions {
  /// Resampling target (resample.h); 0 keeps the repaired mesh as it is.
  std::size_t vertices = 2000;
  /// Refuse a mesh with problems (mesh_check.h) instead of repairing it.
  bool strict = false;
  /// Inputs with more vertices are refused before any computation: the
  /// documented maximum (README, "Mesh intake"). Peak memory is about
  /// 0.5 KB per input vertex, so 10 million vertices stay near 5 GB.
  /// 0: no limit.
  std::size_t max_input_vertices = 10'000'000;
};

/// Receives each repair made to a mesh, as one line without the file name
/// ("merged 3 duplicate vertices").
using RepairNotes = std::function<void(const std::string& note)>;

/// Reads `path` (read_mesh), refuses it when it has more than
/// options.max_input_vertices vertices, repairs it (repair_mesh; with
/// options.strict a mesh with problems is refused), passing each repair to
/// `notes`, and resamples it to options.vertices. Throws what those stages
/// throw, each message beginning with "<path>: ".
TriMesh intake_mesh(const std::string& path, const IntakeOptions& options, const RepairNotes& notes = {});

}  // namespace isc
