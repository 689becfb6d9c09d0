#pragma once
// The protocol of evaluate-matches: on a labelled manifest whose classes
// share their vertex numbering (TOSCA poses), every unordered same-class
// pair (A the earlier row) is matched A to B and each match scored by its
// geodesic error on B (evaluation.h), pooled into the cumulative curve
// beside the chance level.

#include <cstddef>
#include <string>
#include <vector>

#include "isc/correspondence/correspondence.h"
#include "isc/correspondence/dense_map.h"
#include "isc/correspondence/evaluation.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/io/manifest.h"
#include "isc/mesh/intake.h"
#include "isc/pipeline/progress.h"

namespace isc {

/// How the pairs are scored (plain data).
struct MatchEvaluationOptions {
  unsigned long long seed = 1;    ///< pair k's chance level shuffles with seed + k
  int threads = 0;                ///< meshes described, and pairs scored, at once (0: one per core)
  std::size_t error_samples = 0;  ///< dense maps: input vertices of A scored per pair, drawn with the seed (0: all)
};

/// One pair's outcome.
struct PairResult {
  std::size_t a = 0, b = 0;  ///< manifest rows
  PairScore score;
  /// Non-empty when the pair failed: its error, or "skipped: <file> failed"
  /// when one of its meshes did.
  std::string error;
};

struct MatchEvaluation {
  std::vector<ManifestEntry> entries;  ///< the manifest's rows
  std::vector<PairResult> pairs;       ///< same_class_pairs order
  ErrorCurve curve, chance;            ///< over every match of the pairs that worked
  std::size_t failed_pairs = 0;        ///< pairs that failed or were skipped
};

/// Dense maps (dense_match) between the pairs' read_dense_shape shapes,
/// each scored by score_dense_map. Stages: "described" (each mesh some
/// pair uses; its failure is passed on and skips its pairs), then "matched
/// pairs:" (each pair, with its own failure; a skipped pair passes none).
/// Repairs are warnings "<file>: <repair>". Throws what read_manifest
/// throws, InvalidInput "<manifest>: no two meshes share a class, so
/// nothing to match", Error "<manifest>: every pair failed".
MatchEvaluation evaluate_dense_matches(const std::string& manifest, const IntakeOptions& intake,
                                       const DenseMatchOptions& options, const MatchEvaluationOptions& run,
                                       const ProgressCallbacks& callbacks = {});

/// The same protocol with the χ² assignment between per-point descriptors
/// (describe_points with `descriptor`, a row per vertex with
/// `every_vertex`), each pair scored by score_pair.
MatchEvaluation evaluate_point_matches(const std::string& manifest, const IntakeOptions& intake,
                                       const DescriptorOptions& descriptor, bool every_vertex,
                                       const MatchEvaluationOptions& run, const ProgressCallbacks& callbacks = {});

}  // namespace isc
