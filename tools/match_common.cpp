#include "match_common.h"

namespace isc::cli {

void add_match_options(CLI::App& app, MatchOptions& options) {
  add_enum_option(app, "--method", options.method, "Matching method");
  Binding fmap;
  fmap.help_prefix = "fmap: ";
  add_parameter_options(app, options.dense, fmap);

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
    checked_options(options.dense);
    return options.descriptor;
  }
  if (options.descriptor.order == RowOrder::ColumnSorted)
    throw UsageError("matching needs one descriptor row per point: --order sampling or canonical, not sorted");
  return checked_descriptor_options(options.descriptor);
}

std::string match_settings(const MatchOptions& options) {
  if (options.method == MatchMethod::Assignment)
    return "method=assignment " + to_string(options.descriptor) + (options.dense_rows ? " dense" : "");
  return "method=fmap " + to_string(options.dense);
}

}  // namespace isc::cli
