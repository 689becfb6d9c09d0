#pragma once
// Describing many meshes: the descriptor cache, threads across meshes,
// progress through callbacks, and per-mesh failures that do not stop the
// run; and a labelled manifest described so.

#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "isc/classify/template_bank.h"
#include "isc/descriptor/descriptor.h"
#include "isc/mesh/intake.h"
#include "isc/pipeline/errors.h"
#include "isc/pipeline/progress.h"

namespace isc {

/// How a batch runs (plain data; nothing here changes a result).
struct BatchOptions {
  std::string cache;      ///< cache folder; empty: default_cache_folder()
  bool no_cache = false;  ///< describe everything afresh, store nothing
  int threads = 0;        ///< meshes described at once (0: one per core)
};

/// $ISC_CACHE_DIR, else $XDG_CACHE_HOME/isc, else $HOME/.cache/isc, else ""
/// (none: describe_meshes then runs without a cache and warns
/// kNoCacheWarning, rather than fill whatever folder it was started in).
std::string default_cache_folder();

/// The warning of a batch that wanted a cache and found no folder for it.
inline const std::string kNoCacheWarning = "no descriptor cache: none of ISC_CACHE_DIR, XDG_CACHE_HOME and HOME is set";

struct BatchResult {
  std::vector<std::optional<cv::Mat>> descriptors;  ///< per input; empty where it failed
  /// per input, when points were asked for: the first `points` rows of the
  /// sampling-order descriptor (matching_rows of a `points`-point
  /// farthest-point sampling)
  std::vector<cv::Mat> points;
  /// per input: its global descriptor (Descriptor::global); empty where it failed
  std::vector<GlobalDescriptor> globals;
  std::vector<std::string> errors;  ///< per input; the one-line reason where it failed
  std::size_t failed = 0;
};

/// Describes every mesh (describe_file: read, repair, resample, describe),
/// taking what the cache holds and storing what it computes, `batch.threads`
/// meshes at once (threads left over go to each mesh's charts). Results do
/// not depend on the thread count or the cache. One stage "described" of
/// paths.size() items: each mesh's end, with its error where it failed
/// ("<file>: <reason>", collected in the result, not thrown); repairs
/// ("<file>: <repair>") and cache entries not written ("cache not written:
/// <why>") are warnings. With points > 0 also the per-point rows for
/// matching (from the same cache entry). Throws ParameterError
/// (point_rows_unavailable) for points with the canonical row order or
/// more points than samples, before any work.
BatchResult describe_meshes(const std::vector<std::string>& paths, const IntakeOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch,
                            const ProgressCallbacks& callbacks = {}, int points = 0);

/// A labelled manifest's meshes, described.
struct LabelledSet {
  std::vector<std::string> classes;       ///< the labels index these
  std::vector<LabelledDescriptor> items;  ///< the meshes that worked, in manifest order (source: the file)
  std::vector<std::string> truths;        ///< per item, its class name
  std::size_t listed = 0;                 ///< rows of the manifest
  std::size_t failed = 0;                 ///< meshes that failed (each passed to on_progress)
};

/// Reads `manifest` (read_manifest: CSV file,class), labels each row by
/// `classes` (empty: the manifest's own, manifest_classes; a class not
/// among them is an InvalidInput naming the manifest's line, labels_in)
/// and describes the meshes with describe_meshes, `points` per-point rows
/// each. Throws EveryMeshFailed when every mesh failed.
LabelledSet describe_manifest(const std::string& manifest, const std::vector<std::string>& classes,
                              const IntakeOptions& intake, const DescriptorOptions& options, const BatchOptions& batch,
                              const ProgressCallbacks& callbacks = {}, int points = 0);

/// Indices of `names` in `classes`; throws InvalidInput "<where>: class
/// '<name>' is not in the bank" for the first unknown class.
std::vector<int> labels_in(const std::vector<std::string>& classes, const std::vector<std::string>& names,
                           const std::vector<std::string>& where);

/// The threads each of `items` jobs may use when `threads` run them at
/// once: the threads left over when there are fewer jobs than threads go to
/// each job (the charts of one mesh); at least 1.
int threads_per_item(int threads, std::size_t items);

}  // namespace isc
