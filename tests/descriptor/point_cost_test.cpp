#include "isc/descriptor/point_cost.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

cv::Mat random_descriptor(int rows, int cols, unsigned seed) {
  cv::Mat d(rows, cols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 1.0);
  return d;
}

double chi2(const cv::Mat& h, int i, const cv::Mat& g, int j) {
  return chi2_cost(h.ptr<double>(i), g.ptr<double>(j), h.cols);
}

TEST(Chi2, ZeroOnIdenticalSymmetricAndBoundedByOne) {
  const cv::Mat h = point_histograms(random_descriptor(30, 12, 1));
  for (int i = 0; i < h.rows; ++i) {
    EXPECT_EQ(chi2(h, i, h, i), 0.0);
    for (int j = 0; j < h.rows; ++j) {
      const double c = chi2(h, i, h, j);
      EXPECT_DOUBLE_EQ(c, chi2(h, j, h, i));
      EXPECT_GE(c, 0.0);
      EXPECT_LE(c, 1.0);
      if (i != j) {
        EXPECT_GT(c, 0.0);
      }
    }
  }
}

TEST(Chi2, DisjointSupportCostsOneAndEmptyBinsAreSkipped) {
  const double g[4] = {0.5, 0.5, 0.0, 0.0}, h[4] = {0.0, 0.0, 0.25, 0.75};
  EXPECT_DOUBLE_EQ(chi2_cost(g, h, 4), 1.0);
  // Bins empty in both are 0/0 and contribute nothing (no NaN).
  const double a[4] = {0.0, 1.0, 0.0, 0.0}, b[4] = {0.0, 0.5, 0.5, 0.0};
  const double c = chi2_cost(a, b, 4);
  EXPECT_TRUE(std::isfinite(c));
  EXPECT_DOUBLE_EQ(c, 0.5 * (0.25 / 1.5 + 0.25 / 0.5));
  const double zero[4] = {0, 0, 0, 0};
  EXPECT_EQ(chi2_cost(zero, zero, 4), 0.0);
  EXPECT_DOUBLE_EQ(chi2_cost(zero, h, 4), 0.5);  // an empty histogram against a full one
}

TEST(Chi2, HistogramsAreNonNegativeRowsSummingToOne) {
  cv::Mat d = random_descriptor(5, 6, 2);
  d.at<float>(1, 2) = -3.0f;
  d.row(3).setTo(0.0f);
  const cv::Mat h = point_histograms(d);
  ASSERT_EQ(h.type(), CV_64FC1);
  ASSERT_EQ(h.size(), d.size());
  for (int r = 0; r < h.rows; ++r) {
    double sum = 0.0;
    for (int c = 0; c < h.cols; ++c) {
      EXPECT_GE(h.at<double>(r, c), 0.0);
      sum += h.at<double>(r, c);
    }
    EXPECT_NEAR(sum, r == 3 ? 0.0 : 1.0, 1e-12) << "row " << r;
  }
  EXPECT_EQ(h.at<double>(1, 2), 0.0);
  // Scale does not matter.
  const cv::Mat h2 = point_histograms(d * 7.0);
  EXPECT_LT(cv::norm(h, h2, cv::NORM_INF), 1e-6);
  EXPECT_THROW(point_histograms(cv::Mat()), InvalidInput);
  EXPECT_THROW(point_histograms(cv::Mat::zeros(2, 2, CV_64FC1)), InvalidInput);
  cv::Mat bad = random_descriptor(2, 2, 3);
  bad.at<float>(0, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(point_histograms(bad), InvalidInput);
}

TEST(Chi2, CostMatrixDoesNotDependOnThreads) {
  const cv::Mat a = point_histograms(random_descriptor(40, 12, 4)), b = point_histograms(random_descriptor(33, 12, 5));
  const CostMatrix one = chi2_costs(a, b, 1);
  ASSERT_EQ(one.rows(), 40);
  ASSERT_EQ(one.cols(), 33);
  for (int t : {2, 3, 0}) EXPECT_EQ(one, chi2_costs(a, b, t)) << t;
  EXPECT_DOUBLE_EQ(one(7, 9), chi2(a, 7, b, 9));
  EXPECT_THROW(chi2_costs(a, point_histograms(random_descriptor(3, 5, 6))), InvalidInput);
}

TEST(Chi2, CostMatrixIsChi2CostBitForBit) {
  // Empty bins in both (0/0, skipped by chi2_cost), in one only, and an
  // all-zero row: the matrix, which divides in vector lanes, gives
  // chi2_cost's every bit.
  cv::Mat da = random_descriptor(9, 12, 7), db = random_descriptor(13, 12, 8);
  da.col(3).setTo(0.0f);
  db.col(3).setTo(0.0f);
  da.col(5).setTo(0.0f);
  db.row(4).setTo(0.0f);
  const cv::Mat a = point_histograms(da), b = point_histograms(db);
  const CostMatrix costs = chi2_costs(a, b, 2);
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < b.rows; ++j) EXPECT_EQ(costs(i, j), chi2(a, i, b, j)) << i << " " << j;
  EXPECT_DOUBLE_EQ(costs(2, 4), 0.5);  // B's empty row against a histogram: half its mass
}

/// Equation 1 of the report from its text, in long double: ½ Σ (g − h)² / (g + h)
/// over the bins where g + h > 0.
double equation_one(const cv::Mat& g, int i, const cv::Mat& h, int j) {
  long double sum = 0.0L;
  for (int k = 0; k < g.cols; ++k) {
    const long double x = g.at<double>(i, k), y = h.at<double>(j, k);
    if (x + y > 0.0L) sum += (x - y) * (x - y) / (x + y);
  }
  return static_cast<double>(sum / 2.0L);
}

TEST(Chi2, IsHalfTheSumOfSquaredDifferencesOverSums) {
  // By hand: squared differences 0.09, 0.01, 0.01, 0.09 over sums of 0.5 each.
  const double g[4] = {0.1, 0.2, 0.3, 0.4}, h[4] = {0.4, 0.3, 0.2, 0.1};
  EXPECT_NEAR(chi2_cost(g, h, 4), 0.5 * (0.2 / 0.5), 1e-15);
  // Every entry of the cost matrix, and the matching cost against a
  // brute-force search of every one-to-one assignment of four rows to five.
  cv::Mat da = random_descriptor(4, 9, 31), db = random_descriptor(5, 9, 32);
  da.col(2).setTo(0.0f);
  db.col(2).setTo(0.0f);
  const cv::Mat a = point_histograms(da), b = point_histograms(db);
  const CostMatrix costs = chi2_costs(a, b, 2);
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < b.rows; ++j) {
      EXPECT_NEAR(costs(i, j), equation_one(a, i, b, j), 1e-15) << i << " " << j;
      EXPECT_NEAR(chi2(a, i, b, j), equation_one(a, i, b, j), 1e-15) << i << " " << j;
    }
  std::vector<int> columns = {0, 1, 2, 3, 4};
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int i = 0; i < a.rows; ++i) total += equation_one(a, i, b, columns[static_cast<std::size_t>(i)]);
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  EXPECT_NEAR(matching_cost(da, db), best, 1e-12);
  EXPECT_NEAR(matching_cost(db, da), best, 1e-12);
  EXPECT_NEAR(match_points(da, db).total_cost, best, 1e-12);
}

TEST(MatchPoints, CostFromHistogramsIsTheCostBitForBit) {
  // Fewer rows on either side: the smaller side is assigned either way.
  const cv::Mat a = random_descriptor(12, 10, 21), b = random_descriptor(17, 10, 22);
  for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}, std::pair{a, a}})
    EXPECT_EQ(histogram_matching_cost(point_histograms(x), point_histograms(y)), match_points(x, y).total_cost);
  EXPECT_THROW(histogram_matching_cost(point_histograms(a), point_histograms(random_descriptor(3, 5, 6))),
               InvalidInput);
}

TEST(MatchPoints, RecoversAShuffleOfTheRows) {
  const cv::Mat a = random_descriptor(60, 12, 7);
  std::vector<int> perm(60);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(8));
  cv::Mat b(60, 12, CV_32FC1);
  for (int r = 0; r < 60; ++r) a.row(r).copyTo(b.row(perm[static_cast<std::size_t>(r)]));
  const PointMatching m = match_points(a, b);
  ASSERT_EQ(m.matches.size(), 60u);
  for (const auto& p : m.matches) {
    EXPECT_EQ(p.b, perm[static_cast<std::size_t>(p.a)]);
    EXPECT_EQ(p.cost, 0.0);
  }
  EXPECT_EQ(m.total_cost, 0.0);
  EXPECT_EQ(matching_cost(a, b), 0.0);
}

TEST(MatchPoints, CheapestFirstOneToOneAndEitherWayRound) {
  const cv::Mat a = random_descriptor(25, 12, 9), b = random_descriptor(40, 12, 10);
  const PointMatching ab = match_points(a, b), ba = match_points(b, a);
  ASSERT_EQ(ab.matches.size(), 25u);
  ASSERT_EQ(ba.matches.size(), 25u);
  std::set<int> as, bs;
  double total = 0.0;
  for (std::size_t k = 0; k < ab.matches.size(); ++k) {
    const auto& p = ab.matches[k];
    EXPECT_TRUE(as.insert(p.a).second);
    EXPECT_TRUE(bs.insert(p.b).second);
    EXPECT_GE(p.a, 0);
    EXPECT_LT(p.a, 25);
    EXPECT_GE(p.b, 0);
    EXPECT_LT(p.b, 40);
    if (k > 0) {
      EXPECT_LE(ab.matches[k - 1].cost, p.cost);
    }
    total += p.cost;
  }
  EXPECT_NEAR(total, ab.total_cost, 1e-12);
  // B with more rows than A, asked the other way round: B's rows index b.
  EXPECT_NEAR(ab.total_cost, ba.total_cost, 1e-12);
  for (const auto& p : ba.matches) {
    EXPECT_LT(p.a, 40);
    EXPECT_LT(p.b, 25);
  }
  EXPECT_THROW(match_points(a, random_descriptor(5, 11, 1)), InvalidInput);
  EXPECT_THROW(match_points(cv::Mat(), b), InvalidInput);
}

}  // namespace
}  // namespace isc
