#include "match_common.h"

namespace isc::cli {

void add_point_descriptor_options(CLI::App& app, DescriptorOptions& options, bool& dense) {
  options.order = RowOrder::Sampling;
  add_descriptor_options(app, options);
  app.add_flag("--dense", dense,
               "One descriptor row per vertex of the resampled mesh instead of --samples farthest-point samples");
}

DescriptorOptions to_point_descriptor_options(const DescriptorOptions& options) {
  if (options.order == RowOrder::ColumnSorted)
    throw UsageError("matching needs one descriptor row per point: --order sampling or canonical, not sorted");
  return checked_descriptor_options(options);
}

}  // namespace isc::cli
