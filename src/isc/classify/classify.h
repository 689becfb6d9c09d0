#pragma once
// Classification by template matching (cv::matchTemplate) against a bank,
// and the metric comparison of the report's Table I: error rate and
// confusion matrix per metric, on a labelled test set or leave-one-out.

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "isc/classify/distance.h"
#include "isc/classify/matching.h"
#include "isc/classify/template_bank.h"
#include "isc/classify/template_products.h"

namespace isc {

struct Prediction {
  int label = -1;      ///< predicted class (index into the bank's classes)
  double score = 0.0;  ///< its score (the best template's, under the metric)
  /// Per class: the best score of its templates (the metric's worst value for
  /// a class without templates).
  std::vector<double> class_scores;
  /// classify_fused only: the nearest member is farther than nearly all the
  /// bank's members are from their nearest other member
  /// (TemplateBank::unknown_above): the query is like none of the classes,
  /// `label` is only the nearest.
  bool unknown = false;
};

/// Classifies one descriptor (as describe() returns it; the bank's column
/// normalization is applied here) under one metric: each class scores as its
/// best template, and the best class wins (lower wins for sqdiff and
/// sqdiff_normed, higher otherwise; ties: the first class). Throws
/// InvalidInput for a descriptor of another shape than the templates, or an
/// empty bank.
Prediction classify(const TemplateBank& bank, const cv::Mat& descriptor, MatchMetric metric);

/// Under every metric (all_metrics() order); normalizes the query once.
std::vector<Prediction> classify_all(const TemplateBank& bank, const cv::Mat& descriptor);

/// Classification by matching cost (the report's point-to-point way): the
/// class of the bank's point set (TemplateBank::point_sets) with the lowest
/// minimum-cost assignment of the query's points to its points
/// (correspondence.h, matching_cost; lower wins, ties: the first class).
/// `points`: the query's per-point rows, as the bank's (the first
/// BankSettings::points rows of its sampling-order descriptor). Point sets
/// are matched on `threads` threads; the result does not depend on the
/// count. Throws InvalidInput for a bank without point sets or points of
/// another width.
Prediction classify_by_matching(const TemplateBank& bank, const cv::Mat& points, int threads = 1);

/// Classification by the fused distance (fused_distance.h): the class of
/// the bank's point set (TemplateBank::point_sets) nearest to the query,
/// each point set's local scales those the bank measured among its point
/// sets, the query's its distances to the point sets (lower wins, ties:
/// the first class). `points`: the query's per-point rows, as for
/// classify_by_matching; `global` its Descriptor::global. Point sets are
/// matched on `threads` threads; the result does not depend on the count.
/// Sets Prediction::unknown when the score exceeds bank.unknown_above.
/// Throws InvalidInput for a bank without global descriptors
/// (TemplateBank::has_global), points of another width, or a global
/// descriptor that does not fit the bank's.
Prediction classify_fused(const TemplateBank& bank, const cv::Mat& points, const GlobalDescriptor& global,
                          int threads = 1);

/// Why `bank` cannot be scored `by`, as one line naming the parameters as
/// exceptions.h says: "the bank holds no per-point descriptors for
/// by='matching' (build it with points=N)", the same for by='fused', or "the
/// bank holds no global descriptors for by='fused' (rebuild it)"; empty when
/// it can.
std::string scoring_unavailable(const TemplateBank& bank, ScoringMethod by);

/// One described query classified `by` a method, as `isc classify` does
/// it: (name, prediction) pairs, for Template one per entry of `metrics`
/// (named to_string(metric), in that order), for Matching one named
/// kMatchingName from `points` (the query's first BankSettings::points
/// sampling-order rows) on `threads` threads, for Fused one named
/// kFusedName from `points` and `global`, also on `threads` threads.
/// Throws InvalidInput with
/// scoring_unavailable's reason, or for Template without metrics.
std::vector<std::pair<std::string, Prediction>> classify_query(const TemplateBank& bank, ScoringMethod by,
                                                               const std::vector<MatchMetric>& metrics,
                                                               const cv::Mat& descriptor, const cv::Mat& points,
                                                               const GlobalDescriptor& global, int threads = 1);

/// The name of the matching-cost row of an Evaluation.
inline const std::string kMatchingName = "matching";
/// The name of the fused-distance row of an Evaluation.
inline const std::string kFusedName = "fused";

struct MetricResult {
  /// to_string(metric), kMatchingName for classification by matching cost
  /// or kFusedName for the fused distance (then `metric` is meaningless).
  std::string name;
  MatchMetric metric = MatchMetric::SqDiff;
  /// confusion[i][j]: test items of true class i predicted as class j.
  std::vector<std::vector<int>> confusion;
  int errors = 0;
  double error_rate = 0.0;  ///< errors / n
};

struct Evaluation {
  std::vector<std::string> classes;
  int n = 0;  ///< test items
  /// all_metrics() order, then (when matching was evaluated) kMatchingName,
  /// then (when matching was evaluated and every item and the bank have
  /// global descriptors) kFusedName.
  std::vector<MetricResult> metrics;
  /// predictions[i][m]: item i under metric m.
  std::vector<std::vector<Prediction>> predictions;
};

/// Classifies every test item with the bank under every metric, when the
/// bank holds point sets by matching cost (then every item needs its point
/// rows, LabelledDescriptor::points), and when its point sets and every item
/// also have global descriptors by the fused distance (from the same
/// matching costs). Labels of the items index the
/// bank's classes. Items are spread over `threads` threads (0: one per
/// core); the result does not depend on the count. From `batched_from`
/// pairs of an item and a template on (default kBatchedPairs), the template
/// scores come from one TemplateProducts (template_products.h: equal to
/// match_score's to 1e-5) instead of a match_score call per pair and
/// metric, which turns hours into minutes for banks of thousands.
Evaluation evaluate(const TemplateBank& bank, const std::vector<LabelledDescriptor>& test, int threads = 1,
                    std::size_t batched_from = kBatchedPairs);

/// Leave-one-out: item i is classified by the bank built (with `settings`)
/// from all items but i, and with settings.points > 0 also by matching cost
/// against every other item (each needs that many point rows) and, when
/// every item also has a global descriptor, by the fused distance (every
/// other item a candidate, whatever the bank mode), each item's local
/// scales measured among all the others (the set's, as evaluate-retrieval
/// measures them: leaving item i out would move the k-th neighbour of a few
/// others by one place). In mode `all`, for matching and for the fused
/// distance each pair is scored once (the earlier item first) and serves
/// both directions; from `batched_from` pairs on, the template scores of
/// mode `all` come from one TemplateProducts (template_products.h).
/// Deterministic at any thread count;
/// the order of the items does not change any single prediction beyond
/// exemplar tie-breaking and rounding.
Evaluation evaluate_leave_one_out(const std::vector<std::string>& classes, const std::vector<LabelledDescriptor>& items,
                                  const DescriptorOptions& options, std::size_t vertices, const BankSettings& settings,
                                  int threads = 1, std::size_t batched_from = kBatchedPairs);

}  // namespace isc
