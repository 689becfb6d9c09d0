#pragma once
// What build-bank, classify, compare-metrics and evaluate-retrieval share
// on the command line: the batch options (--cache, --no-cache, --threads),
// the options given, the default bank, and the pipeline's batch functions
// (isc/pipeline/) with their errors in the command line's terms (flags).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "common.h"
#include "isc/classify/template_bank.h"
#include "isc/pipeline/describe_batch.h"

namespace isc::cli {

/// The pipeline's BatchOptions as options, and the options given.
struct BatchOptions : isc::BatchOptions {
  /// Long names (without "--") of the options given on the command line,
  /// set from the parsed subcommand (given_options) before it runs.
  std::vector<std::string> given;
  bool was_given(const std::string& name) const;
};
void add_batch_options(CLI::App& app, BatchOptions& options);

/// isc::describe_meshes with a progress line on a terminal (ProgressLine):
/// each failure printed on stderr ("isc: <file>: <reason>") as it happens,
/// repairs and unwritten cache entries as warnings. Points the descriptor
/// cannot give are a UsageError ("--points ...").
BatchResult describe_meshes(const std::vector<std::string>& paths, const MeshOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch, int points = 0);

/// isc::describe_manifest so; a manifest whose only mesh failed is
/// AlreadyReported (its error is on stderr), one whose every mesh failed an
/// Error.
LabelledSet describe_manifest(const std::string& manifest, const std::vector<std::string>& classes,
                              const MeshOptions& intake, const DescriptorOptions& options, const BatchOptions& batch,
                              int points = 0);

/// The 20-class bank shipped in templates/ (used when --bank is not given):
/// $ISC_TEMPLATES_DIR/shrec07-20class.iscbank if that variable is set, else
/// share/isc/templates/ beside the executable's folder (an installed isc,
/// PREFIX/bin/isc) or in it (the build tree). Found from the executable, not
/// from where it was built, so a moved build or install still finds it.
/// Throws IoError saying where it looked when neither holds the bank.
std::string default_bank_path();

/// Long names (without "--") of the options of `app` that were given.
std::vector<std::string> given_options(const CLI::App& app);

/// isc::conform_to_bank with the options given (batch.given) and
/// `descriptor` checked (checked_descriptor_options); a difference is a
/// UsageError naming the bank and the flags ("--samples 10 (bank: 500)").
void conform_to_bank(const std::string& bank_path, const TemplateBank& bank, const BatchOptions& batch,
                     const DescriptorOptions& descriptor, MeshOptions& intake);

}  // namespace isc::cli
