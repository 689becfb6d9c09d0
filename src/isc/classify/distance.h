#pragma once
// How two labelled descriptors are compared, as `isc classify` compares a
// query with a bank member: by cv::matchTemplate under one metric on the
// column-normalized descriptors, or by the minimum-cost assignment of their
// point sets. As a distance (lower is more similar), and for every pair of
// a set at once: the matrix that retrieval measures rank by.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "isc/classify/matching.h"
#include "isc/classify/template_bank.h"
#include "isc/classify/template_products.h"
#include "isc/core/enum_table.h"
#include "isc/core/parameter.h"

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
  /// Matching and Fused over a labelled set (evaluate-retrieval): the
  /// farthest-point samples per mesh whose rows are matched (0: the bank's;
  /// pair_scoring resolves it). pairwise_distances matches the rows the
  /// items hold.
  int points = 0;
  /// Template, for a query (classify): under every metric (all_metrics()
  /// order) instead of `metric`; the word "all" where a front end takes it.
  bool every_metric = false;

  /// Each parameter in its table's range (scoring_parameters); throws
  /// InvalidInput "<name> <value> is not in [lo, hi]" otherwise.
  void validate() const;
  /// Template: the metrics a query is scored under (every_metric or
  /// `metric`).
  std::vector<MatchMetric> metrics() const;
};

template <typename T>
using ScoringParameter = Parameter<ScoringOptions, T>;

/// Calls visit(parameter) for each parameter of ScoringOptions, in the
/// command line's order. None is saved or keyed (key null). A front end
/// binds those it has: the defaults of by (default_scoring) and
/// normalization and points (the bank's) come from the bank, not the
/// struct; metric takes "all" (every_metric) where a query is classified.
template <typename Visit>
void for_each_scoring_parameter(Visit&& visit) {
  using O = ScoringOptions;
  ScoringParameter<ScoringMethod> by{
      "by", nullptr, "How two meshes are compared (default: the bank's, as classify; --metric alone means template)",
      &O::by};
  by.default_text = "";  // default_scoring(bank)
  visit(by);
  ScoringParameter<MatchMetric> metric{"metric", nullptr, "With --by template: cv::matchTemplate metric", &O::metric};
  metric.automatic = &O::every_metric;
  metric.automatic_help = "every metric";
  metric.automatic_word = "all";
  visit(metric);
  ScoringParameter<ColumnNormalization> normalization{
      "normalization", nullptr, "With --by template: column normalization (default: the bank's)", &O::normalization};
  normalization.default_text = "";  // the bank's
  visit(normalization);
  ScoringParameter<int> points{"points", nullptr,
                               "With --by matching or fused: farthest-point samples per mesh (default: the bank's, "
                               "else 30 or every sample when --samples is fewer)",
                               &O::points};
  // The range of a bank's points (BankSettings' table), which they default to.
  for_each_bank_parameter([&points](const auto& p) {
    if (std::string(p.name) == points.name) points.min = p.min, points.max = p.max;
  });
  points.default_text = "";  // the bank's, else default_bank_points
  visit(points);
}

template <>
struct ParameterTable<ScoringOptions> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_scoring_parameter(visit);
  }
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
