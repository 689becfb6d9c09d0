// Geodesic farthest-point sampling: the greedy rule, its bookkeeping, and
// its geometry on a sphere.

#include "isc/geodesic/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "support/shapes.h"

namespace isc {
namespace {

using test::icosphere;
using test::torus;

// Checks everything the contract promises about one sampling run.
void expect_farthest_point_rule(const GeodesicSolver& solver, const FarthestPointOptions& options,
                                const FarthestPointSamples& s) {
  const auto n = static_cast<Eigen::Index>(solver.num_vertices());
  const auto count = static_cast<std::size_t>(options.count);
  ASSERT_EQ(s.vertices.size(), count);
  ASSERT_EQ(s.covering_radius.size(), count);
  ASSERT_EQ(s.distances.rows(), n);
  ASSERT_EQ(static_cast<std::size_t>(s.distances.cols()), count);
  EXPECT_EQ(s.vertices[0], options.start);
  EXPECT_EQ(std::set<int>(s.vertices.begin(), s.vertices.end()).size(), count) << "samples not distinct";

  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < count; ++j) {
    const int v = s.vertices[j];
    ASSERT_GE(v, 0);
    ASSERT_LT(v, n);
    EXPECT_EQ(s.distances(v, static_cast<Eigen::Index>(j)), 0.0);
    if (j > 0) {
      // The new sample is as far from the earlier ones as any vertex was: its
      // distance to them is the previous covering radius, and it is the
      // lowest-index vertex at that distance.
      EXPECT_EQ(nearest[v], s.covering_radius[j - 1]) << "sample " << j;
      EXPECT_EQ(nearest.maxCoeff(), s.covering_radius[j - 1]) << "sample " << j;
      Eigen::Index first_farthest = 0;
      nearest.maxCoeff(&first_farthest);  // Eigen returns the first maximum
      EXPECT_EQ(first_farthest, v) << "sample " << j << ": tie not broken by lowest index";
      EXPECT_LE(s.covering_radius[j], s.covering_radius[j - 1]) << "covering radius increased at " << j;
    }
    nearest = nearest.cwiseMin(s.distances.col(static_cast<Eigen::Index>(j)));
    EXPECT_EQ(s.covering_radius[j], nearest.maxCoeff()) << "sample " << j;
  }
}

TEST(FarthestPointTest, FollowsTheGreedyRuleOnSphere) {
  const TriMesh sphere = icosphere(3);
  const GeodesicSolver solver(sphere);
  const FarthestPointOptions options{40, 17};
  const FarthestPointSamples s = farthest_point_samples(solver, options);
  expect_farthest_point_rule(solver, options, s);
  EXPECT_GT(s.covering_radius.back(), 0.0);
  EXPECT_LT(s.covering_radius.back(), 0.5 * s.covering_radius.front());
}

TEST(FarthestPointTest, SecondSampleIsAntipodalOnSphere) {
  // The icosphere is centrally symmetric, so the start's antipode is a vertex.
  const TriMesh sphere = icosphere(4);
  for (GeodesicMethod m : {GeodesicMethod::Heat, GeodesicMethod::Exact}) {
    SCOPED_TRACE(to_string(m));
    const GeodesicSolver solver(sphere, m);
    for (int start : {0, 700}) {
      const FarthestPointSamples s = farthest_point_samples(solver, {2, start});
      const double angle = std::acos(std::clamp(sphere.V.row(start).dot(sphere.V.row(s.vertices[1])), -1.0, 1.0));
      std::cout << "[ measure  ] " << to_string(m) << " start " << start << ": second sample at "
                << angle * 180.0 / M_PI << "° from the first\n";
      // Heat noise may pick a near-antipodal vertex: within 3 edge lengths (~0.18 rad).
      EXPECT_GT(angle, M_PI - (m == GeodesicMethod::Exact ? 1e-9 : 0.18));
      EXPECT_NEAR(s.covering_radius[0], M_PI, m == GeodesicMethod::Exact ? 0.005 * M_PI : 0.03 * M_PI);
    }
  }
}

TEST(FarthestPointTest, WorksWithExactDistances) {
  const TriMesh mesh = torus(20, 10);
  const GeodesicSolver solver(mesh, GeodesicMethod::Exact);
  const FarthestPointOptions options{25, 3};
  expect_farthest_point_rule(solver, options, farthest_point_samples(solver, options));
}

// Fields kept only within a horizon (FarthestPointOptions::keep) give the
// same samples and covering radii as whole fields, and the same columns
// within the horizon: the sampling reads no farther.
TEST(FarthestPointTest, ExactFieldsKeptWithinAHorizonGiveTheSameSampling) {
  const TriMesh mesh = test::bumpy_torus(28, 16);
  const GeodesicSolver solver(mesh, GeodesicMethod::Exact);
  FarthestPointOptions options{40, 11};
  const FarthestPointSamples whole = farthest_point_samples(solver, options);
  const std::uint64_t whole_work = solver.work();
  options.keep = 0.3 * std::sqrt(surface_area(mesh));
  const FarthestPointSamples kept = farthest_point_samples(solver, options);
  expect_farthest_point_rule(solver, options, kept);
  EXPECT_EQ(kept.vertices, whole.vertices);
  ASSERT_EQ(kept.covering_radius.size(), whole.covering_radius.size());
  int beyond = 0;
  for (std::size_t j = 0; j < whole.vertices.size(); ++j) {
    EXPECT_NEAR(kept.covering_radius[j], whole.covering_radius[j], 1e-12) << "sample " << j;
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      const double w = whole.distances(v, static_cast<Eigen::Index>(j)),
                   k = kept.distances(v, static_cast<Eigen::Index>(j));
      if (w < options.keep - 1e-12) {
        EXPECT_NEAR(k, w, 1e-12) << "sample " << j << ", vertex " << v;
      }
      beyond += std::isinf(k);
    }
  }
  EXPECT_GT(beyond, 0) << "no field was cut at the horizon";
  EXPECT_LT(2 * (solver.work() - whole_work), whole_work) << "kept fields cost more than half the whole ones";
}

// Exact geodesics are held to a work limit: past it, or once the first
// samples show it would be passed, the sampling is refused with a message
// that says why and what to use instead. The heat method does no exact work.
TEST(FarthestPointTest, ExactSamplingPastTheWorkLimitIsRefused) {
  const TriMesh sphere = icosphere(2);
  const GeodesicSolver exact(sphere, GeodesicMethod::Exact), heat(sphere, GeodesicMethod::Heat);
  FarthestPointOptions options{40, 0};
  options.max_exact_work = 0;  // no limit
  const FarthestPointSamples free = farthest_point_samples(exact, options);
  const std::uint64_t needed = exact.work();
  ASSERT_GT(needed, 0u);
  options.max_exact_work = needed + needed / 10;
  EXPECT_EQ(farthest_point_samples(exact, options).vertices, free.vertices);
  options.max_exact_work = needed / 20;  // passed within the first samples
  try {
    farthest_point_samples(exact, options);
    ADD_FAILURE() << "not refused";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("past the limit"), std::string::npos) << what;
    EXPECT_NE(what.find("(geodesic='heat')"), std::string::npos) << what;
  }
  options.max_exact_work = 1;
  EXPECT_EQ(farthest_point_samples(heat, options).vertices.size(), 40u);
}

TEST(FarthestPointTest, ColumnsAreTheSolversFields) {
  const TriMesh sphere = icosphere(2);
  const GeodesicSolver solver(sphere);
  const FarthestPointSamples s = farthest_point_samples(solver, {10, 5});
  for (std::size_t j = 0; j < s.vertices.size(); ++j)
    EXPECT_EQ(Eigen::VectorXd(s.distances.col(static_cast<Eigen::Index>(j))), solver.distances(s.vertices[j]))
        << "column " << j;
}

TEST(FarthestPointTest, IsDeterministic) {
  const TriMesh mesh = torus(30, 12);
  const FarthestPointOptions options{50, 100};
  const FarthestPointSamples a = farthest_point_samples(GeodesicSolver(mesh), options);
  const FarthestPointSamples b = farthest_point_samples(GeodesicSolver(mesh), options);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.covering_radius, b.covering_radius);
  EXPECT_EQ(a.distances, b.distances);
}

TEST(FarthestPointTest, SamplingEveryVertex) {
  const TriMesh sphere = icosphere(1);  // 42 vertices
  const GeodesicSolver solver(sphere);
  const FarthestPointOptions options{42, 0};
  const FarthestPointSamples s = farthest_point_samples(solver, options);
  expect_farthest_point_rule(solver, options, s);
  EXPECT_EQ(s.covering_radius.back(), 0.0);
  const FarthestPointSamples one = farthest_point_samples(solver, {1, 7});
  EXPECT_EQ(one.vertices, std::vector<int>{7});
  EXPECT_EQ(one.covering_radius[0], one.distances.maxCoeff());
}

TEST(FarthestPointTest, RejectsBadOptions) {
  const TriMesh sphere = icosphere(1);
  const GeodesicSolver solver(sphere);
  EXPECT_THROW(farthest_point_samples(solver, {0, 0}), InvalidInput);
  EXPECT_THROW(farthest_point_samples(solver, {-3, 0}), InvalidInput);
  EXPECT_THROW(farthest_point_samples(solver, {43, 0}), InvalidInput);
  EXPECT_THROW(farthest_point_samples(solver, {5, -1}), InvalidInput);
  EXPECT_THROW(farthest_point_samples(solver, {5, 42}), InvalidInput);
  FarthestPointOptions options{5, 0};
  options.keep = -1.0;
  EXPECT_THROW(farthest_point_samples(solver, options), InvalidInput);
  options.keep = std::nan("");
  EXPECT_THROW(farthest_point_samples(solver, options), InvalidInput);
}

TEST(FarthestPointTest, FiveHundredSamplesOnRealMesh) {
  const std::string path = std::string(ISC_DATA_DIR) + "/cgal/elephant.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "cgal/elephant.off (libcgal-demo) not found in " ISC_DATA_DIR;
  const TriMesh mesh = repair_mesh(read_mesh(path)).mesh;
  const GeodesicSolver solver(mesh);
  const FarthestPointOptions options{500, 0};
  const FarthestPointSamples s = farthest_point_samples(solver, options);
  expect_farthest_point_rule(solver, options, s);
  // 500 evenly spread samples cover the surface much more tightly than one.
  EXPECT_LT(s.covering_radius.back(), 0.1 * s.covering_radius.front());
}

}  // namespace
}  // namespace isc
