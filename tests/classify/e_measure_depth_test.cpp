// The E-measure is taken over the 32 closest items (README: "E-measure
// (first 32)", retrieval.h), checked on sets large enough that the items
// ranked 31st to 33rd change it: a depth of 31 or 33 would give another
// number.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "isc/classify/retrieval.h"

namespace isc {
namespace {

/// The mean over the queries (those with another item of their class) of
/// 2PR/(P+R) over their `depth` closest others, ties by index; written out
/// here from the definition, apart from retrieval.cpp.
double e_measure_at(const Eigen::MatrixXd& d, const std::vector<int>& labels, std::size_t depth) {
  const std::size_t n = labels.size();
  double sum = 0.0;
  int queries = 0;
  for (std::size_t q = 0; q < n; ++q) {
    std::vector<std::size_t> others;
    for (std::size_t j = 0; j < n; ++j)
      if (j != q) others.push_back(j);
    std::stable_sort(others.begin(), others.end(), [&](std::size_t a, std::size_t b) {
      return d(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(a)) <
             d(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(b));
    });
    const auto relevant = static_cast<double>(std::count(labels.begin(), labels.end(), labels[q]) - 1);
    if (relevant == 0) continue;
    ++queries;
    const std::size_t retrieved = std::min(depth, others.size());
    double hits = 0;
    for (std::size_t r = 0; r < retrieved; ++r) hits += labels[others[r]] == labels[q];
    const double p = hits / static_cast<double>(retrieved), recall = hits / relevant;
    sum += hits > 0 ? 2.0 * p * recall / (p + recall) : 0.0;
  }
  return sum / queries;
}

TEST(EMeasureDepth, ItemsThirtyTwoDeepDecideIt) {
  // Item i of class 0 for i < 25, else of class 1; distance |i − j|: a
  // query of class 0 at the end retrieves its 24 relatives first, then the
  // other class, so its 32 closest hold exactly 24 relevant items.
  const int n = 50;
  std::vector<int> labels(n);
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i) {
    labels[static_cast<std::size_t>(i)] = i < 25 ? 0 : 1;
    for (int j = 0; j < n; ++j) d(i, j) = std::abs(i - j);
  }
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 2);
  // Query 0: P = 24/32, R = 1, E = 2PR/(P+R) = 48/56. At depth 31 it would
  // be 48/55, at 33 48/57.
  const double query0 = 2.0 * (24.0 / 32) / (24.0 / 32 + 1.0);
  EXPECT_DOUBLE_EQ(query0, 48.0 / 56.0);
  EXPECT_NEAR(e.overall.e_measure, e_measure_at(d, labels, 32), 1e-12);
  EXPECT_GT(std::abs(e_measure_at(d, labels, 31) - e_measure_at(d, labels, 32)), 1e-3);
  EXPECT_GT(std::abs(e_measure_at(d, labels, 33) - e_measure_at(d, labels, 32)), 1e-3);
  EXPECT_EQ(e.classes[0].n, 25);
}

TEST(EMeasureDepth, RandomDistancesWithAClassLargerThanTheDepth) {
  // 40 items of class 0 (more than 32 relevant to each: recall below 1),
  // 12 of class 1 and 8 of class 2; random distances, a few ties.
  std::vector<int> labels;
  for (int i = 0; i < 40; ++i) labels.push_back(0);
  for (int i = 0; i < 12; ++i) labels.push_back(1);
  for (int i = 0; i < 8; ++i) labels.push_back(2);
  std::mt19937 rng(7);
  std::shuffle(labels.begin(), labels.end(), rng);
  const auto n = static_cast<Eigen::Index>(labels.size());
  std::uniform_int_distribution<int> level(0, 200);
  Eigen::MatrixXd d(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const bool same = labels[static_cast<std::size_t>(i)] == labels[static_cast<std::size_t>(j)];
      d(i, j) = level(rng) / 100.0 + (same ? 0.0 : 0.6);  // related items nearer, not always
    }
  const RetrievalEvaluation e = evaluate_retrieval(d, labels, 3);
  EXPECT_NEAR(e.overall.e_measure, e_measure_at(d, labels, 32), 1e-12);
  for (const std::size_t other : {30u, 31u, 33u, 34u, 59u})
    EXPECT_GT(std::abs(e_measure_at(d, labels, other) - e.overall.e_measure), 1e-4) << "depth " << other;
}

}  // namespace
}  // namespace isc
