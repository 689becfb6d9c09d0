#pragma once
// Classification by template matching (cv::matchTemplate) against a bank,
// and the metric comparison of the report's Table I: error rate and
// confusion matrix per metric, on a labelled test set or leave-one-out.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "isc/matching.h"
#include "isc/template_bank.h"

namespace isc {

struct Prediction {
  int label = -1;     ///< predicted class (index into the bank's classes)
  double score = 0.0;  ///< its score (the best template's, under the metric)
  /// Per class: the best score of its templates (the metric's worst value for
  /// a class without templates).
  std::vector<double> class_scores;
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

struct MetricResult {
  MatchMetric metric = MatchMetric::SqDiff;
  /// confusion[i][j]: test items of true class i predicted as class j.
  std::vector<std::vector<int>> confusion;
  int errors = 0;
  double error_rate = 0.0;  ///< errors / n
};

struct Evaluation {
  std::vector<std::string> classes;
  int n = 0;                          ///< test items
  std::vector<MetricResult> metrics;  ///< all_metrics() order
  /// predictions[i][m]: item i under metric m.
  std::vector<std::vector<Prediction>> predictions;
};

/// Classifies every test item with the bank under every metric. Labels of
/// the items index the bank's classes. Items are spread over `threads`
/// threads (0: one per core); the result does not depend on the count.
Evaluation evaluate(const TemplateBank& bank, const std::vector<LabelledDescriptor>& test, int threads = 1);

/// Leave-one-out: item i is classified by the bank built (with `settings`)
/// from all items but i. Deterministic; the order of the items does not
/// change any single prediction beyond exemplar tie-breaking.
Evaluation evaluate_leave_one_out(const std::vector<std::string>& classes,
                                  const std::vector<LabelledDescriptor>& items, const DescriptorOptions& options,
                                  std::size_t vertices, const BankSettings& settings, int threads = 1);

}  // namespace isc
