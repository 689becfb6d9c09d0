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
