#pragma once
// How two labelled descriptors are compared, as `isc classify` compares a
// query with a bank member: by cv::matchTemplate under one metric on the
// column-normalized descriptors, or by the minimum-cost assignment of their
// point sets. As a distance (lower is more similar), and for every pair of
// a set at once: the matrix that retrieval measures rank by.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

#include "isc/classify/matching.h"
#include "isc/classify/template_bank.h"
#include "isc/classify/template_products.h"
#include "isc/core/enum_table.h"

namespace isc {

enum class ScoringMethod {
  /// cv::matchTemplate of the column-normalized descriptors (classify()).
  Template,
  /// The χ² minimum-cost assignment of the per-point rows
  /// (classify_by_matching()).
  Matching,
  /// The fused distance of the point sets' matching cost and the global
  /// descriptors (fused_distance.h; classify_fused()).
  Fused,
};
template <>
struct EnumTable<ScoringMethod> {
  static constexpr const char* what = "scoring";
  static constexpr EnumEntry<ScoringMethod> entries[] = {
      {ScoringMethod::Template, "template", "cv::matchTemplate of the descriptors"},
      {ScoringMethod::Matching, "matching", "minimum-cost chi-squared assignment of the points"},
      {ScoringMethod::Fused, "fused",
       "matching cost, Shape-DNA and shell-harmonics distances, each over its local scale"},
  };
};

struct ScoringOptions {
  ScoringMethod by = ScoringMethod::Template;
  /// Template: the metric. The default is `isc classify`'s.
  MatchMetric metric = MatchMetric::CCoeffNormed;
  /// Template: applied to each descriptor before matching (a bank's own
  /// is BankSettings::normalization).
  ColumnNormalization normalization = ColumnNormalization::ZScore;
};

/// How `isc classify` and `isc evaluate-retrieval` compare with a bank by
/// default: Fused when it has global descriptors, else Template.
ScoringMethod default_scoring(const TemplateBank& bank);

/// A cv::matchTemplate score as a distance, lower meaning more similar, in
/// the order the metric ranks (so the nearest member by distance is the
/// best-scoring one): sqdiff and sqdiff_normed as they are, ccorr_normed
/// and ccoeff_normed as 1 − score (0 for identical images), ccorr and
/// ccoeff as −score. A placement without a value (match_score's worst
/// score) becomes +inf.
double score_distance(MatchMetric metric, double score);

/// The symmetric n × n matrix of distances between every pair of `items`
/// (n = items.size()), entry (i, j) that of items i and j under `scoring`;
/// the diagonal holds each item's distance to itself (0 up to rounding for
/// every normed metric and for matching). Template: every item's `matrix`,
/// all of one size; Matching: every item's `points`, all of one width and
/// at least one row; Fused: every item's `points` (as for Matching) and
/// `global`, the local scales measured among the items themselves (each
/// leaving itself out), the diagonal 0. Each unordered pair is scored once; rows are spread
/// over `threads` threads (0: one per core) and the result does not depend
/// on the count. `progress`, when given, is called after each row of the
/// triangle with (rows done, n), from any thread, one call at a time.
/// From `batched_from` pairs on, Template takes its scores from one
/// TemplateProducts (template_products.h, equal to
/// match_score's to 1e-5). Throws InvalidInput for no items, descriptors
/// of differing shapes or, for Fused, an item without a global descriptor.
Eigen::MatrixXd pairwise_distances(const std::vector<LabelledDescriptor>& items, const ScoringOptions& scoring,
                                   int threads = 1,
                                   const std::function<void(std::size_t, std::size_t)>& progress = nullptr,
                                   std::size_t batched_from = kBatchedPairs);

}  // namespace isc
