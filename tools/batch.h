#pragma once
// What build-bank, classify and compare-metrics share: describing many
// meshes (descriptor cache, threads across meshes, a progress line on a
// terminal, per-mesh failures that do not stop the run) and finding and
// checking template banks.

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common.h"
#include "isc/classify/template_bank.h"
#include "isc/descriptor/descriptor.h"

namespace isc::cli {

struct BatchOptions {
  std::string cache;      ///< cache folder; empty: default_cache_folder()
  bool no_cache = false;  ///< describe everything afresh, store nothing
  int threads = 0;        ///< meshes described at once (0: one per core)
  /// Long names (without "--") of the options given on the command line,
  /// set from the parsed subcommand (given_options) before it runs.
  std::vector<std::string> given;
  bool was_given(const std::string& name) const;
};
void add_batch_options(CLI::App& app, BatchOptions& options);

/// $ISC_CACHE_DIR, else $XDG_CACHE_HOME/isc, else $HOME/.cache/isc, else ""
/// (none: describe_meshes then runs without a cache and says so, rather
/// than fill whatever folder it was started in).
std::string default_cache_folder();

struct BatchResult {
  std::vector<std::optional<cv::Mat>> descriptors;  ///< per input; empty where it failed
  /// per input, when points were asked for: the first `points` rows of the
  /// sampling-order descriptor (a `points`-point farthest-point sampling)
  std::vector<cv::Mat> points;
  /// per input: its global descriptor (Descriptor::global); empty where it failed
  std::vector<GlobalDescriptor> globals;
  std::vector<std::string> errors;  ///< per input; the one-line reason where it failed
  std::size_t failed = 0;
};

/// Describes every mesh (read, repair, resample, describe), taking what the
/// cache holds and storing what it computes. Results do not depend on the
/// thread count. Failures are collected, not thrown, and each is printed on
/// stderr ("isc: <file>: <reason>") as it happens. With points > 0 also the
/// per-point rows for matching (from the same cache entry); throws
/// UsageError for points with the canonical row order (its cache entry has
/// no sampling order) or more points than samples.
BatchResult describe_meshes(const std::vector<std::string>& paths, const MeshOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch, int points = 0);

/// A labelled manifest's meshes, described.
struct LabelledSet {
  std::vector<std::string> classes;       ///< the labels index these
  std::vector<LabelledDescriptor> items;  ///< the meshes that worked, in manifest order (source: the file)
  std::vector<std::string> truths;        ///< per item, its class name
  std::size_t listed = 0;                 ///< rows of the manifest
  std::size_t failed = 0;                 ///< meshes that failed (each reported as it happened)
};

/// Reads `manifest` (CSV file,class), labels each row by `classes` (empty:
/// the manifest's own, manifest_classes; a class not among them is an
/// InvalidInput naming the manifest's line) and describes the meshes with
/// describe_meshes, `points` per-point rows each. Throws AlreadyReported
/// when the manifest's only mesh failed, Error when every mesh failed.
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

/// Makes queries be prepared like the bank's templates: refuses
/// (UsageError) a descriptor option or --vertices given (batch.given) that
/// differs from what the bank was built with, then sets intake.vertices to
/// the bank's.
void conform_to_bank(const std::string& bank_path, const TemplateBank& bank, const BatchOptions& batch,
                     const DescriptorOptions& descriptor, MeshOptions& intake);

/// Indices of `names` in `classes`; throws InvalidInput naming `where` and
/// the first unknown class.
std::vector<int> labels_in(const std::vector<std::string>& classes, const std::vector<std::string>& names,
                           const std::vector<std::string>& where);

}  // namespace isc::cli
