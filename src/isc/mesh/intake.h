#pragma once
// Mesh intake, the first stage of every pipeline: read a file, check it and
// repair it (or refuse it), resample it to a fixed vertex count.

#include <cstddef>
#include <functional>
#include <string>

#include "isc/core/mesh.h"
#include "isc/core/parameter.h"
#include "isc/mesh/resample.h"

namespace isc {

struct IntakeOptions {
  /// Resampling target; 0 keeps the repaired mesh as it is. The default is
  /// resample()'s, the report's 2000 (resample.h).
  std::size_t vertices = ResampleOptions{}.vertices;
  /// Refuse a mesh with problems (mesh_check.h) instead of repairing it.
  bool strict = false;
  /// Inputs with more vertices are refused before any computation: the
  /// documented maximum (README, "Mesh intake"). Peak memory is about
  /// 0.5 KB per input vertex, so 10 million vertices stay near 5 GB.
  /// 0: no limit.
  std::size_t max_input_vertices = 10'000'000;
};

/// One parameter of IntakeOptions, as for_each_intake_parameter declares it
/// (parameter.h): T is std::size_t or bool. Its key, when not null, puts
/// it in intake_key_text: it decides whether a mesh is taken at all (the
/// resampling target is keyed on its own).
template <typename T>
using IntakeParameter = Parameter<IntakeOptions, T>;

/// Calls visit(parameter) for each parameter of IntakeOptions, in the
/// command line's order.
template <typename Visit>
void for_each_intake_parameter(Visit&& visit) {
  using O = IntakeOptions;
  visit(IntakeParameter<std::size_t>{
      "vertices", nullptr, "Resample to this many vertices with CGAL's quadric edge collapse (0 keeps the mesh)",
      &O::vertices, 0, static_cast<long long>(kMaxResampleVertices)});
  visit(IntakeParameter<bool>{"strict", "strict",
                              "Refuse a mesh with problems (several components, non-manifold, degenerate faces, ...) "
                              "instead of repairing it",
                              &O::strict});
  visit(IntakeParameter<std::size_t>{"max-input-vertices", "max-input-vertices",
                                     "Refuse an input mesh with more vertices than this (peak memory is about 0.5 KB "
                                     "per input vertex; 0: no limit)",
                                     &O::max_input_vertices});
}

template <>
struct ParameterTable<IntakeOptions> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_intake_parameter(visit);
  }
};

/// The keyed parameters as "name=value" separated by spaces, values as
/// decimal numbers (a flag is 0 or 1): "strict=0 max-input-vertices=10000000",
/// the text a descriptor cache key takes, so that a cached run refuses what
/// an uncached one refuses.
std::string intake_key_text(const IntakeOptions& intake);

/// Receives each repair made to a mesh, as one line without the file name
/// ("merged 3 duplicate vertices").
using RepairNotes = std::function<void(const std::string& note)>;

/// Reads `path` (read_mesh), refuses it when it has more than
/// options.max_input_vertices vertices, repairs it (repair_mesh; with
/// options.strict a mesh with problems is refused), passing each repair to
/// `notes`, and resamples it to options.vertices. Throws what those stages
/// throw, each message beginning with "<path>: ".
TriMesh intake_mesh(const std::string& path, const IntakeOptions& options, const RepairNotes& notes = {});

/// The same intake for a mesh already in memory (`raw`, as read_mesh gives
/// it): refused beyond options.max_input_vertices, repaired, resampled.
/// intake_mesh(path) is read_mesh(path) and this, so both give the same
/// mesh, bit for bit. Messages carry no file name.
TriMesh intake_mesh(const TriMesh& raw, const IntakeOptions& options, const RepairNotes& notes = {});

}  // namespace isc
