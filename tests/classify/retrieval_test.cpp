#include "isc/classify/retrieval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

/// Distances that put every item nearer to its own class than to any other.
Eigen::MatrixXd separated(const std::vector<int>& labels) {
  const auto n = static_cast<Eigen::Index>(labels.size());
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      d(i, j) = labels[static_cast<std::size_t>(i)] == labels[static_cast<std::size_t>(j)] ? 0.1 * std::abs(i - j)
                                                                                           : 10.0 + (i + j) % 3;
  return d;
}

TEST(Retrieval, PerfectSeparationScoresOneEverywhereButTheEMeasure) {
  const std::vector<int> labels = {0, 1, 0, 1, 0, 1};
  const RetrievalEvaluation e = evaluate_retrieval(separated(labels), labels, 2);
  EXPECT_EQ(e.overall.n, 6);
  EXPECT_EQ(e.unscored, 0);
  EXPECT_DOUBLE_EQ(e.overall.nn, 1.0);
  EXPECT_DOUBLE_EQ(e.overall.first_tier, 1.0);
  EXPECT_DOUBLE_EQ(e.overall.second_tier, 1.0);
  EXPECT_DOUBLE_EQ(e.overall.dcg, 1.0);
  // 5 items retrieved (fewer than 32), 2 of them relevant: P = 2/5, R = 1.
  EXPECT_DOUBLE_EQ(e.overall.e_measure, 2.0 * 0.4 * 1.0 / 1.4);
  ASSERT_EQ(e.recall.size(), static_cast<std::size_t>(kRecallLevels));
  EXPECT_DOUBLE_EQ(e.recall.front(), 0.05);
  EXPECT_DOUBLE_EQ(e.recall.back(), 1.0);
  for (double p : e.precision) EXPECT_DOUBLE_EQ(p, 1.0);
  for (const auto& c : e.classes) {
    EXPECT_EQ(c.n, 3);
    EXPECT_DOUBLE_EQ(c.nn, 1.0);
  }
  for (std::size_t i = 0; i < labels.size(); ++i)
    EXPECT_EQ(labels[static_cast<std::size_t>(e.nearest[i])], labels[i]) << i;
}

TEST(Retrieval, HandComputedRanking) {
  // Classes {0, 1} and {2, 3}. Query 0 ranks 2, 1, 3: its one relevant item
  // second. Query 1 ranks 0 first. Queries 2 and 3 rank 0, 1, then each
  // other: relevant third.
  const std::vector<int> labels = {0, 0, 1, 1};
  Eigen::MatrixXd d(4, 4);
  d << 0, 2, 1, 3,  //
      2, 0, 4, 5,   //
      1, 4, 0, 6,   //
      3, 5, 6, 0;
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 2);
  // NN: query 1 only. First tier (1 relevant, 1 retrieved): query 1.
  // Second tier (2 retrieved): queries 0 and 1.
  EXPECT_DOUBLE_EQ(e.overall.nn, 0.25);
  EXPECT_DOUBLE_EQ(e.overall.first_tier, 0.25);
  EXPECT_DOUBLE_EQ(e.overall.second_tier, 0.5);
  // E over the 3 retrieved: P = 1/3, R = 1, E = 0.5 for every query.
  EXPECT_DOUBLE_EQ(e.overall.e_measure, 0.5);
  // DCG (ideal 1): rank 1 or 2 gains 1, rank 3 gains 1/log2(3).
  EXPECT_DOUBLE_EQ(e.overall.dcg, (1.0 + 1.0 + 2.0 / std::log2(3.0)) / 4.0);
  // Precision at full recall: 1/2, 1, 1/3, 1/3; the curve is flat.
  for (double p : e.precision) EXPECT_DOUBLE_EQ(p, (0.5 + 1.0 + 1.0 / 3 + 1.0 / 3) / 4.0);
  EXPECT_DOUBLE_EQ(e.classes[0].nn, 0.5);
  EXPECT_DOUBLE_EQ(e.classes[1].nn, 0.0);
  EXPECT_EQ(e.nearest, (std::vector<int>{2, 0, 0, 0}));
}

TEST(Retrieval, InterpolatedPrecisionIsTheBestAtThatRecallOrAbove) {
  // Query 0 has 4 relevant items (2, 3, 8, 9), ranked 2nd, 3rd, 8th and 9th
  // of 9; every other query ranks perfectly (precision 1 throughout).
  const std::vector<int> labels = {0, 1, 0, 0, 1, 1, 1, 1, 0, 0};
  Eigen::MatrixXd d = separated(labels);
  for (int j = 1; j < 10; ++j) d(0, j) = j;
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 2);
  // Query 0's precision at recall 1/4, 2/4, 3/4, 1: 1/2, 2/3, 3/8, 4/9;
  // interpolated: 2/3 up to recall 0.5, then 4/9.
  for (int l = 0; l < kRecallLevels; ++l) {
    const double q0 = l <= 9 ? 2.0 / 3.0 : 4.0 / 9.0;
    EXPECT_NEAR(e.precision[static_cast<std::size_t>(l)], (q0 + 9.0) / 10.0, 1e-12) << e.recall[l];
  }
  EXPECT_DOUBLE_EQ(e.overall.nn, 0.9);
  EXPECT_DOUBLE_EQ(e.overall.first_tier, (0.5 + 9.0) / 10.0);
  EXPECT_DOUBLE_EQ(e.overall.second_tier, (0.75 + 9.0) / 10.0);
  EXPECT_DOUBLE_EQ(e.classes[0].nn, 0.8);
  EXPECT_DOUBLE_EQ(e.classes[1].nn, 1.0);
  EXPECT_EQ(e.nearest[0], 1);
}

TEST(Retrieval, TiesAreRankedByIndexAndLoneItemsAreNotScored) {
  // Items 0..3: all at distance 1 from each other. Item 4 is alone in class 2.
  const std::vector<int> labels = {0, 1, 0, 1, 2};
  const Eigen::MatrixXd d = Eigen::MatrixXd::Ones(5, 5);
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 3);
  EXPECT_EQ(e.unscored, 1);
  EXPECT_EQ(e.overall.n, 4);
  EXPECT_EQ(e.classes[2].n, 0);
  EXPECT_EQ(e.nearest, (std::vector<int>{1, 0, 0, 0, 0}));
  // Index order: query 0 ranks 1, 2, 3, 4 (relevant at 2); query 1 ranks 0, 2, 3
  // (relevant at 3); query 2 ranks 0 first (relevant); query 3 ranks 0, 1 (at 2).
  EXPECT_DOUBLE_EQ(e.overall.nn, 0.25);
}

/// Every measure of two evaluations, exactly.
void expect_same(const RetrievalEvaluation& x, const RetrievalEvaluation& y) {
  auto same = [](const RetrievalScores& p, const RetrievalScores& q, const std::string& what) {
    EXPECT_EQ(p.n, q.n) << what;
    EXPECT_EQ(p.nn, q.nn) << what;
    EXPECT_EQ(p.first_tier, q.first_tier) << what;
    EXPECT_EQ(p.second_tier, q.second_tier) << what;
    EXPECT_EQ(p.e_measure, q.e_measure) << what;
    EXPECT_EQ(p.dcg, q.dcg) << what;
  };
  same(x.overall, y.overall, "overall");
  ASSERT_EQ(x.classes.size(), y.classes.size());
  for (std::size_t c = 0; c < x.classes.size(); ++c) same(x.classes[c], y.classes[c], "class " + std::to_string(c));
  EXPECT_EQ(x.precision, y.precision);
  EXPECT_EQ(x.nearest, y.nearest);
  EXPECT_EQ(x.unscored, y.unscored);
}

TEST(Retrieval, ManyTiesRankAsIfTheLowerIndexWereNearer) {
  // 60 items of 4 classes, mixed: each query's distances take only 3
  // values, so nearly every item ties with 19 or more others, more than an
  // unstable sort keeps in order. Ranking ties by index is ranking by the
  // distances with a tiny increasing amount added per index.
  const int n = 60;
  std::vector<int> labels;
  for (int i = 0; i < n; ++i) labels.push_back((i * 7 + i / 5) % 4);
  Eigen::MatrixXd tied(n, n), ordered(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      tied(i, j) = static_cast<double>((i + 2 * j) % 3);
      ordered(i, j) = tied(i, j) + 1e-3 * j;
    }
  expect_same(evaluate_retrieval(tied, labels, 4), evaluate_retrieval(ordered, labels, 4));
  // All at one distance: the nearest is the lowest other index.
  const RetrievalEvaluation flat = evaluate_retrieval(Eigen::MatrixXd::Ones(n, n), labels, 4);
  for (int i = 0; i < n; ++i) EXPECT_EQ(flat.nearest[static_cast<std::size_t>(i)], i == 0 ? 1 : 0) << i;
  Eigen::MatrixXd by_index(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) by_index(i, j) = j;
  expect_same(flat, evaluate_retrieval(by_index, labels, 4));
}

TEST(Retrieval, InfiniteDistancesRankLast) {
  const std::vector<int> labels = {0, 0, 1};
  Eigen::MatrixXd d(3, 3);
  const double inf = std::numeric_limits<double>::infinity();
  d << 0, inf, 5,  //
      inf, 0, 5,   //
      5, 5, 0;
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 2);
  EXPECT_EQ(e.overall.n, 2);
  EXPECT_DOUBLE_EQ(e.overall.nn, 0.0);
  EXPECT_DOUBLE_EQ(e.overall.second_tier, 1.0);
}

TEST(Retrieval, BadInputIsRefused) {
  const std::vector<int> labels = {0, 1};
  EXPECT_THROW(evaluate_retrieval(Eigen::MatrixXd::Zero(2, 3), labels, 2), InvalidInput);
  EXPECT_THROW(evaluate_retrieval(Eigen::MatrixXd::Zero(2, 2), {0, 2}, 2), InvalidInput);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Zero(2, 2);
  nan(0, 1) = std::nan("");
  try {
    evaluate_retrieval(nan, labels, 2);
    FAIL() << "NaN accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace isc
