#include "isc/correspondence/correspondence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "support/shapes.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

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

TEST(ErrorCurve, CountsWithinEachThreshold) {
  const ErrorCurve c = error_curve({0.0, 0.01, 0.05, 0.3}, {0.0, 0.01, 0.1, 0.25});
  EXPECT_EQ(c.fraction, (std::vector<double>{0.25, 0.5, 0.75, 0.75}));
  EXPECT_DOUBLE_EQ(c.mean_fraction, (0.25 + 0.5 + 0.75 + 0.75) / 4);
  EXPECT_DOUBLE_EQ(c.mean_error, 0.09);
  EXPECT_EQ(c.count, 4u);
  const auto t = default_error_thresholds();
  ASSERT_EQ(t.size(), 26u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t[10], 0.1);
  EXPECT_EQ(t.back(), 0.25);
  EXPECT_THROW(error_curve({}), InvalidInput);
  EXPECT_THROW(error_curve({-0.1}), InvalidInput);
  EXPECT_THROW(error_curve({0.1}, {0.2, 0.1}), InvalidInput);
}

TEST(SeededPermutation, IsAFixedPermutation) {
  const auto p = seeded_permutation(100, 42);
  std::vector<int> sorted = p;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(p, seeded_permutation(100, 42));
  EXPECT_NE(p, seeded_permutation(100, 43));
}

TEST(NearestVertices, FindsExactCopiesAndTheLowestOfTies) {
  Vertices to(3, 3);
  to << 0, 0, 0, 1, 0, 0, 1, 0, 0;
  Vertices from(2, 3);
  from << 0.9, 0.1, 0, -1, 0, 0;
  EXPECT_EQ(nearest_vertices(from, to), (std::vector<int>{1, 0}));
  EXPECT_THROW(nearest_vertices(from, Vertices(0, 3)), InvalidInput);
}

TEST(GeodesicErrors, ZeroOnTruthAndAQuarterCircleOnTheSphere) {
  const TriMesh sphere = test::icosphere(4);
  const GeodesicSolver solver(sphere);
  // Vertex nearest the north pole and the one nearest a point on the equator.
  Vertices q(2, 3);
  q << 0, 0, 1, 1, 0, 0;
  const auto ids = nearest_vertices(q, sphere.V);
  const auto e = geodesic_errors(sphere, solver, {ids[0], ids[0]}, {ids[0], ids[1]});
  EXPECT_EQ(e[0], 0.0);
  // (π/2) / √(4π) ≈ 0.443, up to the heat method's few percent.
  EXPECT_NEAR(e[1], (M_PI / 2) / std::sqrt(4 * M_PI), 0.03);
  EXPECT_THROW(geodesic_errors(sphere, solver, {0}, {0, 1}), InvalidInput);
  EXPECT_THROW(geodesic_errors(sphere, solver, {-1}, {0}), InvalidInput);
}

DescriptorOptions point_options() {
  DescriptorOptions o;
  o.order = RowOrder::Sampling;
  return o;
}

TEST(PointDescriptor, RefusesTheSortedOrderAndDenseHasARowPerVertex) {
  const TriMesh mesh = test::icosphere(2);
  DescriptorOptions sorted;
  EXPECT_THROW(point_descriptor(mesh, sorted), InvalidInput);
  DescriptorOptions o = point_options();
  o.eigenpairs = 20;
  const Descriptor d = point_descriptor(mesh, o, /*every_vertex=*/true);
  EXPECT_EQ(d.matrix.rows, mesh.V.rows());
  std::vector<int> s = d.samples;
  std::sort(s.begin(), s.end());
  for (int i = 0; i < mesh.V.rows(); ++i) EXPECT_EQ(s[static_cast<std::size_t>(i)], i);
}

TEST(MatchMeshes, ARenumberedCopyIsMatchedToItself) {
  // One row per vertex, so that every true partner is among B's rows (with
  // farthest-point samples the two copies' samples drift apart once a
  // near-tie in the distances falls the other way).
  const TriMesh mesh = test::bumpy_torus(30, 20);
  std::vector<int> perm;
  const TriMesh copy = test::renumber(mesh, 11, &perm);  // perm[old] = new
  DescriptorOptions o = point_options();
  o.eigenpairs = 100;
  const Descriptor a = point_descriptor(mesh, o, true, 2);
  const Descriptor b = point_descriptor(copy, o, true, 2);
  const PointMatching m = match_points(a.matrix, b.matrix, 2);
  ASSERT_EQ(m.matches.size(), 600u);
  // Row j of B for each vertex of B.
  std::vector<int> row_of_b(copy.V.rows(), -1);
  for (std::size_t r = 0; r < b.samples.size(); ++r)
    row_of_b[static_cast<std::size_t>(b.samples[r])] = static_cast<int>(r);
  const CostMatrix costs = chi2_costs(point_histograms(a.matrix), point_histograms(b.matrix), 2);
  // The torus is symmetric under the half turn (x, y, z) → (−x, y, −z):
  // grid vertex (u, w) to (15 − u, −w).
  auto twin = [](int v) { return ((45 - v / 20) % 30) * 20 + (20 - v % 20) % 20; };
  int exact = 0, either = 0;
  double truth_cost = 0.0;
  for (const auto& p : m.matches) {
    const auto v = static_cast<std::size_t>(a.samples[static_cast<std::size_t>(p.a)]);
    const int truth = perm[v], image = b.samples[static_cast<std::size_t>(p.b)];
    exact += image == truth;
    either += image == truth || image == perm[static_cast<std::size_t>(twin(static_cast<int>(v)))];
    truth_cost += costs(p.a, row_of_b[static_cast<std::size_t>(truth)]);
    EXPECT_EQ(p.cost, costs(p.a, p.b));
  }
  // Whatever it picks, the assignment is optimal: no dearer than the true
  // pairing (measured: 0.047 against 0.175 for the truth).
  EXPECT_LE(m.total_cost, truth_cost + 1e-12);
  // The renumbering leaves nearly every descriptor row as it was, to the
  // bit (measured: 590 of 600; the other 10 move, the true pair costing up
  // to 0.06).
  int unmoved = 0;
  for (std::size_t r = 0; r < a.samples.size(); ++r)
    unmoved += costs(static_cast<Eigen::Index>(r),
                     row_of_b[static_cast<std::size_t>(perm[static_cast<std::size_t>(a.samples[r])])]) == 0.0;
  EXPECT_GE(unmoved, 585) << "of 600 rows the same on the renumbered copy";
  // 258 vertices also have their twin's descriptor to the bit, and between
  // partner and twin the assignment breaks a tie (by its fixed rule, free
  // column first, then the lowest index): measured, 445 of 600 matches
  // land on the partner, 586 on the partner or its twin.
  EXPECT_GE(exact, 440) << "of 600 matches on the true partner";
  EXPECT_GE(either, 580) << "of 600 matches on the true partner or its twin (" << exact << " on the partner)";
}

}  // namespace
}  // namespace isc
