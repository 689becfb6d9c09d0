#include "match_common.h"

#include <sstream>

namespace isc::cli {

void add_match_options(CLI::App& app, MatchOptions& options) {
  add_enum_option(app, "--method", options.method, "Matching method");
  FunctionalMapOptions& fmap = options.dense.fmap;
  app.add_option("--basis", options.dense.bases,
                 "fmap: basis sizes of the initial functional maps tried (comma-separated); each is refined to "
                 "--select-at and the one that best commutes with the Laplacians is kept")
      ->delimiter(',')
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--select-at", options.dense.select_at,
                 "fmap: basis size at which the candidate maps are compared (at least every --basis)")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--zoomout-to", options.dense.zoomout.to,
                 "fmap: basis size ZoomOut refines the map up to (at most the shapes' eigenpairs)")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  app.add_option("--zoomout-step", options.dense.zoomout.step, "fmap: eigenfunctions ZoomOut adds per step")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--orientation-weight", fmap.orientation_weight,
                 "fmap: weight of the orientation-preserving term, relative to the probes' commutativity (0: off; "
                 "left and right of a symmetric shape are then told apart by chance)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();

  options.descriptor.order = RowOrder::Sampling;
  const std::size_t before = app.get_options().size();
  add_descriptor_options(app, options.descriptor);
  app.add_flag("--dense", options.dense_rows,
               "assignment: one descriptor row per vertex of the resampled mesh instead of --samples farthest-point "
               "samples");
  const std::vector<CLI::Option*> all = app.get_options();
  options.assignment_only.assign(all.begin() + static_cast<std::ptrdiff_t>(before), all.end());
}

DescriptorOptions checked_match_options(const MatchOptions& options) {
  if (options.method == MatchMethod::FunctionalMap) {
    for (const CLI::Option* option : options.assignment_only)
      if (option->count() > 0)
        throw UsageError(option->get_name() + " applies to --method assignment only (the functional map uses " +
                         "wave-kernel probes, not ISC-HKS descriptors)");
    const DenseMatchOptions& d = options.dense;
    if (d.select_at > d.zoomout.to)
      throw UsageError("--select-at " + std::to_string(d.select_at) + " is beyond --zoomout-to " +
                       std::to_string(d.zoomout.to));
    for (const int k : d.bases)
      if (k > d.select_at)
        throw UsageError("--basis " + std::to_string(k) + " is beyond --select-at " + std::to_string(d.select_at) +
                         " (every candidate is refined to that size before they are compared)");
    return options.descriptor;
  }
  if (options.descriptor.order == RowOrder::ColumnSorted)
    throw UsageError("matching needs one descriptor row per point: --order sampling or canonical, not sorted");
  return checked_descriptor_options(options.descriptor);
}

std::string match_settings(const MatchOptions& options) {
  if (options.method == MatchMethod::Assignment)
    return "method=assignment " + to_string(options.descriptor) + (options.dense_rows ? " dense" : "");
  const DenseMatchOptions& d = options.dense;
  std::ostringstream out;
  out << "method=fmap basis=";
  for (std::size_t i = 0; i < d.bases.size(); ++i) out << (i ? "," : "") << d.bases[i];
  out << " select-at=" << d.select_at << " probes=wks:" << d.fmap.probes.energies << '/' << d.fmap.probes.stride
      << " zoomout-to=" << d.zoomout.to << " zoomout-step=" << d.zoomout.step
      << " orientation-weight=" << d.fmap.orientation_weight;
  return out.str();
}

}  // namespace isc::cli
