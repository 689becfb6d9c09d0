#include "isc/classify/distance.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>

#include "isc/classify/fused_distance.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/point_cost.h"

namespace isc {

void ScoringOptions::validate() const {
  for_each_scoring_parameter([this](const auto& p) {
    const auto& value = value_of(*this, p);
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>)
      if (p.has_range() && (value < p.min || value > p.max))
        throw InvalidInput(std::string(p.name) + " " + std::to_string(value) + " is not in [" + std::to_string(p.min) +
                           ", " + std::to_string(p.max) + "]");
  });
}

std::vector<MatchMetric> ScoringOptions::metrics() const {
  return every_metric ? all_metrics() : std::vector<MatchMetric>{metric};
}

namespace {

/// What is compared of each item: its normalized descriptor or its points.
std::vector<cv::Mat> compared(const std::vector<LabelledDescriptor>& items, const ScoringOptions& scoring) {
  std::vector<cv::Mat> out;
  out.reserve(items.size());
  for (const auto& item : items) {
    const cv::Mat& m = scoring.by == ScoringMethod::Template ? item.matrix : item.points;
    const cv::Mat& first = scoring.by == ScoringMethod::Template ? items.front().matrix : items.front().points;
    const bool same = scoring.by == ScoringMethod::Template ? m.size() == first.size() : m.cols == first.cols;
    if (m.empty() || m.type() != CV_32FC1 || !same)
      throw InvalidInput("distances: " + item.source + ": its " +
                         (scoring.by == ScoringMethod::Template ? "descriptor" : "per-point descriptor") + " is " +
                         std::to_string(m.rows) + "x" + std::to_string(m.cols) + ", the first item's " +
                         std::to_string(first.rows) + "x" + std::to_string(first.cols));
    out.push_back(scoring.by == ScoringMethod::Template ? normalize_columns(m, scoring.normalization) : m);
  }
  return out;
}

Eigen::MatrixXd fused_distances(const std::vector<LabelledDescriptor>& items, int threads,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  ScoringOptions matching;
  matching.by = ScoringMethod::Matching;
  const std::vector<cv::Mat> points = compared(items, matching);
  std::vector<GlobalDescriptor> globals;
  for (const auto& item : items) {
    if (!item.global.complete()) throw InvalidInput("distances: " + item.source + " has no global descriptor");
    globals.push_back(item.global);
  }
  const FusedSet set = fused_set(points, globals, threads, progress);
  const std::size_t n = items.size();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j) d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = set.fused(i, j);
  return d;
}

}  // namespace

ScoringMethod default_scoring(const TemplateBank& bank) {
  return bank.has_global() ? ScoringMethod::Fused : ScoringMethod::Template;
}

double score_distance(MatchMetric metric, double score) {
  if (!std::isfinite(score)) return std::numeric_limits<double>::infinity();
  switch (metric) {
    case MatchMetric::SqDiff:
    case MatchMetric::SqDiffNormed:
      return score;
    case MatchMetric::CCorrNormed:
    case MatchMetric::CCoeffNormed:
      return 1.0 - score;
    case MatchMetric::CCorr:
    case MatchMetric::CCoeff:
      return -score;
  }
  throw InvalidInput("distances: unknown metric");
}

Eigen::MatrixXd pairwise_distances(const std::vector<LabelledDescriptor>& items, const ScoringOptions& scoring,
                                   int threads, const std::function<void(std::size_t, std::size_t)>& progress,
                                   std::size_t batched_from) {
  if (items.empty()) throw InvalidInput("distances: no items");
  if (scoring.by == ScoringMethod::Fused) return fused_distances(items, threads, progress);
  std::vector<cv::Mat> m = compared(items, scoring);
  if (scoring.by == ScoringMethod::Matching)
    for (auto& points : m) points = point_histograms(points);  // once per item, not per pair
  const std::size_t n = m.size();
  std::optional<TemplateProducts> products;
  if (scoring.by == ScoringMethod::Template && n * (n + 1) / 2 >= batched_from) products.emplace(m, m, threads);
  const auto distance = [&](std::size_t i, std::size_t j) {
    if (scoring.by == ScoringMethod::Matching) return histogram_matching_cost(m[i], m[j]);
    if (products) return score_distance(scoring.metric, products->score(i, j, scoring.metric));
    return score_distance(scoring.metric, match_score(m[i], m[j], scoring.metric));
  };
  Eigen::MatrixXd d(n, n);
  std::mutex lock;  // serializes progress calls
  std::size_t done = 0;
  // Row i of the upper triangle (j >= i): each entry is written once, by
  // the thread that owns the row; the earlier item is always the image.
  parallel_for(n, threads, [&](std::size_t i) {
    for (std::size_t j = i; j < n; ++j) d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = distance(i, j);
    if (!progress) return;
    std::lock_guard<std::mutex> guard(lock);
    progress(++done, n);
  });
  for (Eigen::Index i = 0; i < d.rows(); ++i)
    for (Eigen::Index j = 0; j < i; ++j) d(i, j) = d(j, i);
  return d;
}

}  // namespace isc
