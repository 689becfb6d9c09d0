#include "isc/classify/distance.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "isc/classify/classify.h"
#include "isc/classify/retrieval.h"
#include "isc/core/exceptions.h"
#include "isc/correspondence/correspondence.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace distance_test {

constexpr int kRows = 20, kCols = 8;

cv::Mat random_matrix(std::uint64_t seed, int rows = kRows, int cols = kCols) {
  cv::Mat m(rows, cols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0.0f, 1.0f);
  return m;
}

/// Four classes of five noisy copies of a class pattern, with point rows.
std::vector<LabelledDescriptor> noisy_classes(double noise) {
  std::vector<LabelledDescriptor> items;
  for (int c = 0; c < 4; ++c) {
    const cv::Mat base = random_matrix(100 + static_cast<std::uint64_t>(c));
    for (int k = 0; k < 5; ++k) {
      cv::Mat m = base.clone(), n(base.size(), CV_32FC1);
      cv::RNG rng(1000 + static_cast<std::uint64_t>(10 * c + k));
      rng.fill(n, cv::RNG::NORMAL, 0.0, noise);
      m += n;
      cv::Mat points = cv::abs(m.rowRange(0, 6)) + 0.01;
      items.push_back({m, c, "item" + std::to_string(items.size()), points});
    }
  }
  return items;
}

TEST(Distance, ScoresBecomeDistancesInTheMetricsOrder) {
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::SqDiff, 3.5), 3.5);
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::SqDiffNormed, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::CCoeffNormed, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::CCorrNormed, 0.75), 0.25);
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::CCorr, 7.0), -7.0);
  EXPECT_DOUBLE_EQ(score_distance(MatchMetric::CCoeff, -2.0), 2.0);
  // match_score's "no value" scores never come near anything.
  for (MatchMetric m : all_metrics())
    EXPECT_EQ(score_distance(m, worst_score(m)), std::numeric_limits<double>::infinity()) << to_string(m);
  // Lower distance exactly when better score.
  for (MatchMetric m : all_metrics())
    EXPECT_EQ(score_distance(m, 0.3) < score_distance(m, 0.6), better_score(m, 0.3, 0.6)) << to_string(m);
}

TEST(Distance, MatrixHoldsEachPairsScoreSymmetrically) {
  const auto items = noisy_classes(0.2);
  for (MatchMetric metric : all_metrics()) {
    const ScoringOptions scoring{ScoringMethod::Template, metric, ColumnNormalization::ZScore};
    const Eigen::MatrixXd d = pairwise_distances(items, scoring);
    ASSERT_EQ(d.rows(), 20);
    ASSERT_EQ(d.cols(), 20);
    EXPECT_EQ(d, d.transpose()) << to_string(metric);
    for (int i : {0, 3, 17})
      for (int j : {i, 5, 19}) {
        const int a = std::min(i, j), b = std::max(i, j);
        const cv::Mat na = normalize_columns(items[static_cast<std::size_t>(a)].matrix, ColumnNormalization::ZScore);
        const cv::Mat nb = normalize_columns(items[static_cast<std::size_t>(b)].matrix, ColumnNormalization::ZScore);
        EXPECT_EQ(d(i, j), score_distance(metric, match_score(na, nb, metric))) << to_string(metric);
      }
  }
  // Normed metrics: an item is at distance 0 from itself.
  const Eigen::MatrixXd d = pairwise_distances(items, {});
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(d(i, i), 0.0, 1e-6);
}

TEST(Distance, MatchingUsesTheAssignmentCostOfThePoints) {
  const auto items = noisy_classes(0.2);
  ScoringOptions scoring;
  scoring.by = ScoringMethod::Matching;
  const Eigen::MatrixXd d = pairwise_distances(items, scoring);
  EXPECT_DOUBLE_EQ(d(2, 9), matching_cost(items[2].points, items[9].points));
  EXPECT_DOUBLE_EQ(d(9, 2), d(2, 9));
  EXPECT_NEAR(d(4, 4), 0.0, 1e-9);
  std::vector<LabelledDescriptor> without = items;
  without[3].points = cv::Mat();
  try {
    pairwise_distances(without, scoring);
    FAIL() << "an item without points was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("item3"), std::string::npos) << e.what();
  }
}

TEST(Distance, ResultDoesNotDependOnTheThreadCount) {
  const auto items = noisy_classes(0.3);
  std::size_t calls = 0, last = 0;
  const Eigen::MatrixXd one = pairwise_distances(items, {}, 1);
  const Eigen::MatrixXd four = pairwise_distances(items, {}, 4, [&](std::size_t done, std::size_t total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 20u);
  });
  EXPECT_EQ(one, four);
  EXPECT_EQ(calls, 20u);
  EXPECT_EQ(last, 20u);
}

TEST(Distance, NearestNeighbourRateIsTheLeaveOneOutAccuracyOfNearestMember) {
  // Noisy enough that some items are misclassified.
  const auto items = noisy_classes(1.2);
  std::vector<int> labels;
  for (const auto& item : items) labels.push_back(item.label);
  const std::vector<std::string> classes = {"a", "b", "c", "d"};
  BankSettings with_points;
  with_points.points = 6;
  const Evaluation loo = evaluate_leave_one_out(classes, items, DescriptorOptions{}, 0, with_points);
  for (MatchMetric metric : all_metrics()) {
    const ScoringOptions scoring{ScoringMethod::Template, metric, ColumnNormalization::ZScore};
    const RetrievalEvaluation r = evaluate_retrieval(pairwise_distances(items, scoring), labels, classes.size());
    const auto m = static_cast<std::size_t>(metric);
    EXPECT_DOUBLE_EQ(r.overall.nn, 1.0 - loo.metrics[m].error_rate) << to_string(metric);
    for (std::size_t i = 0; i < items.size(); ++i)
      EXPECT_EQ(labels[static_cast<std::size_t>(r.nearest[i])], loo.predictions[i][m].label) << i;
  }
  ScoringOptions matching;
  matching.by = ScoringMethod::Matching;
  const RetrievalEvaluation r = evaluate_retrieval(pairwise_distances(items, matching), labels, classes.size());
  ASSERT_EQ(loo.metrics.back().name, kMatchingName);
  EXPECT_DOUBLE_EQ(r.overall.nn, 1.0 - loo.metrics.back().error_rate);
  EXPECT_LT(r.overall.nn, 1.0);
}

TEST(Distance, RefusesNoItemsAndDifferentShapes) {
  EXPECT_THROW(pairwise_distances({}, {}), InvalidInput);
  auto items = noisy_classes(0.1);
  items[7].matrix = random_matrix(5, kRows + 1);
  try {
    pairwise_distances(items, {});
    FAIL() << "shapes differ";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("item7"), std::string::npos) << e.what();
  }
}

}  // namespace distance_test
}  // namespace isc
