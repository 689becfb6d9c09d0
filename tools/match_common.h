#pragma once
// What match and evaluate-matches share: the choice of method and the
// options of each.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.h"
#include "isc/core/enum_table.h"
#include "isc/correspondence/dense_map.h"
#include "isc/correspondence/evaluation.h"
#include "isc/descriptor/descriptor.h"

namespace isc::cli {

enum class MatchMethod {
  FunctionalMap,  ///< dense: functional map from WKS probes, orientation term, ZoomOut
  Assignment,     ///< the χ² assignment between farthest-point samples' descriptor rows
};

}  // namespace isc::cli

namespace isc {
template <>
struct EnumTable<cli::MatchMethod> {
  static constexpr const char* what = "matching method";
  static constexpr EnumEntry<cli::MatchMethod> entries[] = {
      {cli::MatchMethod::FunctionalMap, "fmap",
       "functional map from wave-kernel probes with an orientation term, refined by ZoomOut; every input vertex"},
      {cli::MatchMethod::Assignment, "assignment",
       "minimum-cost one-to-one assignment of the samples' ISC-HKS rows (chi-squared)"},
  };
};
}  // namespace isc

namespace isc::cli {

/// The options of both methods.
struct MatchOptions {
  MatchMethod method = MatchMethod::FunctionalMap;
  DenseMatchOptions dense;       ///< fmap
  DescriptorOptions descriptor;  ///< assignment
  bool dense_rows = false;       ///< assignment: a descriptor row per vertex
  /// The options only the assignment reads, to refuse them with fmap.
  std::vector<CLI::Option*> assignment_only;
};

/// --method, the functional-map options (--basis, --select-at,
/// --zoomout-to, --zoomout-step, --orientation-weight) and the assignment's descriptor
/// options (those of describe, --order defaulting to sampling, plus
/// --dense).
void add_match_options(CLI::App& app, MatchOptions& options);

/// The options checked: a UsageError for an assignment option given with
/// fmap, a --basis beyond --select-at or that beyond --zoomout-to, the
/// sorted row order, or a bad descriptor combination.
/// Returns the assignment's descriptor options.
DescriptorOptions checked_match_options(const MatchOptions& options);

/// The settings a report shows: "method=fmap basis=30 ..." or
/// "method=assignment <descriptor settings>" (with " dense" for --dense).
std::string match_settings(const MatchOptions& options);

}  // namespace isc::cli
