#pragma once
// What match and evaluate-matches share: their descriptor options.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.h"
#include "isc/correspondence/evaluation.h"
#include "isc/descriptor/descriptor.h"

namespace isc::cli {

/// Descriptor options for per-point matching: those of describe, with
/// --order defaulting to sampling (sorted is refused later), plus --dense.
void add_point_descriptor_options(CLI::App& app, DescriptorOptions& options, bool& dense);

/// checked_descriptor_options, refusing (UsageError) the sorted row order.
DescriptorOptions to_point_descriptor_options(const DescriptorOptions& options);

}  // namespace isc::cli
