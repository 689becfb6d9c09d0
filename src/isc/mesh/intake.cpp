#include "isc/mesh/intake.h"

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"

namespace isc {

std::string intake_key_text(const IntakeOptions& intake) {
  std::string text;
  for_each_intake_parameter([&](const auto& p) {
    if (p.key != nullptr)
      text += (text.empty() ? "" : " ") + std::string(p.key) + "=" + std::to_string(intake.*p.member);
  });
  return text;
}

TriMesh intake_mesh(const TriMesh& raw, const IntakeOptions& options, const RepairNotes& notes) {
  const auto n = static_cast<std::size_t>(raw.V.rows());
  if (options.max_input_vertices != 0 && n > options.max_input_vertices)
    throw InvalidInput(std::to_string(n) + " vertices, more than the maximum of " +
                       std::to_string(options.max_input_vertices) + " (max_input_vertices)");
  RepairOptions repair_options;
  repair_options.strict = options.strict;
  RepairResult repaired = repair_mesh(raw, repair_options);
  check_cancelled();
  if (notes)
    for (const auto& note : repaired.notes) notes(note);
  ResampleOptions resample_options;
  resample_options.vertices = options.vertices;
  check_cancelled();
  return resample(repaired.mesh, resample_options);
}

TriMesh intake_mesh(const std::string& path, const IntakeOptions& options, const RepairNotes& notes) {
  return with_file(path, "reading, repairing and resampling it",
                   [&] { return intake_mesh(read_mesh(path), options, notes); });
}

}  // namespace isc
