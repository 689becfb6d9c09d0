// Geodesic distances: against closed forms (sphere, plane), invariances,
// symmetry, input validation, and heat against exact on real meshes.

#include "isc/geodesic/geodesic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "support/shapes.h"

namespace isc {
namespace {

using test::grid;
using test::icosphere;
using test::renumber;
using test::rigid_motion;
using test::torus;

const GeodesicMethod kMethods[] = {GeodesicMethod::Heat, GeodesicMethod::Exact};

double great_circle(const TriMesh& sphere, double radius, int a, int b) {
  const double c = sphere.V.row(a).dot(sphere.V.row(b)) / (radius * radius);
  return radius * std::acos(std::clamp(c, -1.0, 1.0));
}

void expect_valid_field(const Eigen::VectorXd& d, std::size_t n, int source) {
  ASSERT_EQ(static_cast<std::size_t>(d.size()), n);
  EXPECT_TRUE(d.allFinite());
  EXPECT_GE(d.minCoeff(), 0.0);
  EXPECT_EQ(d[source], 0.0);
}

// Largest |a - b| relative to the largest |a|.
double max_relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
}

std::optional<TriMesh> repaired_data_mesh(const std::string& relative) {
  const std::string path = std::string(ISC_DATA_DIR) + "/" + relative;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return repair_mesh(read_mesh(path)).mesh;
}

// A torus with every vertex moved by up to ±2% of the tube radius: generic
// positions, so no intrinsic-Delaunay flip is a tie (the plain torus's quads
// are isosceles trapezoids, i.e. cocircular, and rounding after a rigid
// motion decides their diagonals differently, changing heat distances ~1%).
TriMesh jittered_torus(int nu, int nv, unsigned seed = 1) {
  TriMesh mesh = torus(nu, nv);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.007, 0.007);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    for (int c = 0; c < 3; ++c) mesh.V(i, c) += jitter(rng);
  return mesh;
}

struct FieldError {
  double mean_relative = 0.0;  // mean over vertices (not the source) of |h - e| / e
  double l1_relative = 0.0;    // sum |h - e| / sum e
};

FieldError field_error(const Eigen::VectorXd& approx, const Eigen::VectorXd& exact, int source) {
  FieldError err;
  double sum_abs = 0.0;
  for (Eigen::Index v = 0; v < exact.size(); ++v) {
    if (v == source) continue;
    err.mean_relative += std::abs(approx[v] - exact[v]) / exact[v];
    sum_abs += std::abs(approx[v] - exact[v]);
  }
  err.mean_relative /= static_cast<double>(exact.size() - 1);
  err.l1_relative = sum_abs / exact.sum();
  return err;
}

TEST(GeodesicMethodTest, NamesRoundTrip) {
  for (GeodesicMethod m : kMethods) EXPECT_EQ(from_string<GeodesicMethod>(to_string(m)), m);
  EXPECT_EQ(to_string(GeodesicMethod::Heat), "heat");
  EXPECT_EQ(to_string(GeodesicMethod::Exact), "exact");
  EXPECT_THROW(from_string<GeodesicMethod>("dijkstra"), InvalidInput);
  EXPECT_THROW(from_string<GeodesicMethod>("Heat"), InvalidInput);
}

// Level 4 icosphere (2562 vertices, edge ≈ 0.06 R). Measured: exact max
// error 0.26% of the arc length (the inscribed polyhedron is slightly
// shorter), heat max error 1.2% of πR and 1.6% mean relative error.
TEST(GeodesicSphereTest, ExactAndHeatApproachGreatCircle) {
  const double R = 2.0;
  const TriMesh sphere = icosphere(4, R);
  const std::size_t n = sphere.num_vertices();
  for (GeodesicMethod m : kMethods) {
    SCOPED_TRACE(to_string(m));
    const GeodesicSolver solver(sphere, m);
    EXPECT_EQ(solver.num_vertices(), n);
    EXPECT_EQ(solver.method(), m);
    for (int source : {0, 17, 1234}) {
      SCOPED_TRACE(source);
      const Eigen::VectorXd d = solver.distances(source);
      expect_valid_field(d, n, source);
      double max_abs = 0.0, max_rel = 0.0, mean_rel = 0.0;
      int far = 0;
      for (Eigen::Index v = 0; v < d.size(); ++v) {
        const double g = great_circle(sphere, R, source, static_cast<int>(v));
        max_abs = std::max(max_abs, std::abs(d[v] - g));
        if (g > 0.25 * R) {  // relative error is meaningless right at the source
          max_rel = std::max(max_rel, std::abs(d[v] - g) / g);
          mean_rel += std::abs(d[v] - g) / g;
          ++far;
        }
      }
      mean_rel /= far;
      std::cout << "[ measure  ] sphere " << to_string(m) << " source " << source
                << ": max |d - arc| = " << max_abs / (M_PI * R) << " πR, max rel (arc > R/4) = " << max_rel
                << ", mean rel = " << mean_rel << "\n";
      if (m == GeodesicMethod::Exact) {
        EXPECT_LT(max_rel, 0.01);
        EXPECT_LT(max_abs, 0.005 * M_PI * R);
      } else {
        EXPECT_LT(max_rel, 0.05);
        EXPECT_LT(mean_rel, 0.03);
        EXPECT_LT(max_abs, 0.03 * M_PI * R);
      }
    }
  }
}

TEST(GeodesicSphereTest, HeatConvergesUnderRefinement) {
  // The heat method's error shrinks with the mesh spacing: level 5 must beat level 3.
  double previous = 1e9;
  for (int level : {3, 5}) {
    const TriMesh sphere = icosphere(level);
    const Eigen::VectorXd d = GeodesicSolver(sphere, GeodesicMethod::Heat).distances(0);
    double max_abs = 0.0;
    for (Eigen::Index v = 0; v < d.size(); ++v)
      max_abs = std::max(max_abs, std::abs(d[v] - great_circle(sphere, 1.0, 0, static_cast<int>(v))));
    std::cout << "[ measure  ] sphere level " << level << " heat max |d - arc| = " << max_abs << "\n";
    EXPECT_LT(max_abs, previous);
    previous = max_abs;
  }
  EXPECT_LT(previous, 0.02 * M_PI);
}

TEST(GeodesicPlaneTest, ExactIsEuclideanOnConvexGrid) {
  const TriMesh plane = grid(12);
  const GeodesicSolver solver(plane, GeodesicMethod::Exact);
  for (int source : {0, 6 * 13 + 6, 13 * 13 - 1, 5}) {
    SCOPED_TRACE(source);
    const Eigen::VectorXd d = solver.distances(source);
    expect_valid_field(d, plane.num_vertices(), source);
    for (Eigen::Index v = 0; v < d.size(); ++v)
      EXPECT_NEAR(d[v], (plane.V.row(v) - plane.V.row(source)).norm(), 1e-9) << "vertex " << v;
  }
}

TEST(GeodesicPlaneTest, HeatIsCloseToEuclideanOnGrid) {
  // An open mesh: the heat method is least accurate along the boundary.
  // Measured on this grid: about 2% of the diameter at most.
  const TriMesh plane = grid(30);
  const int center = 15 * 31 + 15;
  const Eigen::VectorXd d = GeodesicSolver(plane, GeodesicMethod::Heat).distances(center);
  expect_valid_field(d, plane.num_vertices(), center);
  double max_abs = 0.0;
  for (Eigen::Index v = 0; v < d.size(); ++v)
    max_abs = std::max(max_abs, std::abs(d[v] - (plane.V.row(v) - plane.V.row(center)).norm()));
  std::cout << "[ measure  ] grid heat max |d - euclid| = " << max_abs << " (diameter √2)\n";
  EXPECT_LT(max_abs, 0.04 * std::sqrt(2.0));
}

class GeodesicInvarianceTest : public ::testing::TestWithParam<GeodesicMethod> {};

TEST_P(GeodesicInvarianceTest, RigidMotionLeavesDistancesUnchanged) {
  const TriMesh mesh = jittered_torus(24, 12);
  const GeodesicSolver a(mesh, GetParam()), b(rigid_motion(mesh, 7), GetParam());
  for (int source : {0, 100, 287}) {
    const double diff = max_relative_difference(a.distances(source), b.distances(source));
    std::cout << "[ measure  ] " << to_string(GetParam()) << " rigid motion rel diff " << diff << "\n";
    EXPECT_LT(diff, 1e-9) << "source " << source;
  }
}

TEST_P(GeodesicInvarianceTest, ScalingScalesDistances) {
  const TriMesh mesh = jittered_torus(24, 12);
  const double s = 3.7;
  const GeodesicSolver a(mesh, GetParam()), b(rigid_motion(mesh, 11, s), GetParam());
  for (int source : {3, 150}) {
    const Eigen::VectorXd da = a.distances(source);
    const double diff = max_relative_difference(s * da, b.distances(source));
    EXPECT_LT(diff, 1e-9) << "source " << source;
    EXPECT_GT(da.maxCoeff(), 1.0);  // a real field, not all zeros
  }
}

TEST_P(GeodesicInvarianceTest, RenumberingPermutesDistances) {
  const TriMesh mesh = icosphere(3);
  std::vector<int> perm;
  const TriMesh renumbered = renumber(mesh, 5, &perm);
  const GeodesicSolver a(mesh, GetParam()), b(renumbered, GetParam());
  for (int source : {0, 321}) {
    const Eigen::VectorXd da = a.distances(source), db = b.distances(perm[source]);
    Eigen::VectorXd db_back(da.size());
    for (Eigen::Index v = 0; v < da.size(); ++v) db_back[v] = db[perm[v]];
    EXPECT_GT((da - db).cwiseAbs().maxCoeff(), 0.1);  // the renumbering really moved values
    const double diff = max_relative_difference(da, db_back);
    std::cout << "[ measure  ] " << to_string(GetParam()) << " renumbering rel diff " << diff << "\n";
    EXPECT_LT(diff, 1e-9) << "source " << source;
  }
}

TEST_P(GeodesicInvarianceTest, DistanceIsSymmetric) {
  const TriMesh mesh = jittered_torus(60, 30);
  const GeodesicSolver solver(mesh, GetParam());
  const std::vector<int> vertices = {0, 437, 900, 1333, 1649};
  std::vector<Eigen::VectorXd> fields;
  for (int v : vertices) fields.push_back(solver.distances(v));
  double worst = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (std::size_t j = i + 1; j < vertices.size(); ++j) {
      const double ab = fields[i][vertices[j]], ba = fields[j][vertices[i]];
      worst = std::max(worst, std::abs(ab - ba) / std::max(ab, ba));
    }
  std::cout << "[ measure  ] " << to_string(GetParam()) << " worst asymmetry " << worst << "\n";
  EXPECT_LT(worst, GetParam() == GeodesicMethod::Exact ? 1e-9 : 0.05);
}

INSTANTIATE_TEST_SUITE_P(Methods, GeodesicInvarianceTest, ::testing::ValuesIn(kMethods),
                         [](const auto& param_info) { return to_string(param_info.param); });

TEST(GeodesicSolverTest, QueriesAreRepeatableAndSafeAcrossThreads) {
  const TriMesh mesh = icosphere(3);
  for (GeodesicMethod m : kMethods) {
    const GeodesicSolver solver(mesh, m);
    const Eigen::VectorXd first = solver.distances(9);
    solver.distances(100);  // state left behind by another source must not leak
    EXPECT_EQ(solver.distances(9), first);
    Eigen::VectorXd from_thread[2];
    std::thread t0([&] { from_thread[0] = solver.distances(9); });
    std::thread t1([&] { from_thread[1] = solver.distances(100); });
    t0.join();
    t1.join();
    EXPECT_EQ(from_thread[0], first);
    EXPECT_EQ(from_thread[1], solver.distances(100));
  }
}

TEST(GeodesicSolverTest, MovedSolverKeepsWorking) {
  const TriMesh mesh = icosphere(2);
  GeodesicSolver a(mesh);
  const Eigen::VectorXd expected = a.distances(4);
  GeodesicSolver b(std::move(a));
  EXPECT_EQ(b.distances(4), expected);
  GeodesicSolver c(icosphere(1), GeodesicMethod::Exact);
  c = std::move(b);
  EXPECT_EQ(c.method(), GeodesicMethod::Heat);
  EXPECT_EQ(c.num_vertices(), mesh.num_vertices());
  EXPECT_EQ(c.distances(4), expected);
}

// --- invalid input ---------------------------------------------------------

void expect_invalid(const TriMesh& mesh, const std::string& words) {
  for (GeodesicMethod m : kMethods) {
    try {
      GeodesicSolver solver(mesh, m);
      ADD_FAILURE() << to_string(m) << ": no exception, expected one mentioning '" << words << "'";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
}

TEST(GeodesicInputTest, SourceOutOfRange) {
  const TriMesh mesh = test::tetrahedron();
  for (GeodesicMethod m : kMethods) {
    const GeodesicSolver solver(mesh, m);
    EXPECT_THROW(solver.distances(-1), InvalidInput);
    EXPECT_THROW(solver.distances(4), InvalidInput);
    expect_valid_field(solver.distances(3), 4, 3);
  }
}

TEST(GeodesicInputTest, EmptyMesh) {
  expect_invalid(TriMesh{}, "no faces");
  TriMesh no_faces = test::tetrahedron();
  no_faces.F.resize(0, 3);
  expect_invalid(no_faces, "no faces");
}

TEST(GeodesicInputTest, IndexOutOfRange) {
  TriMesh mesh = test::tetrahedron();
  mesh.F(2, 1) = 4;
  expect_invalid(mesh, "out of range");
  mesh.F(2, 1) = -1;
  expect_invalid(mesh, "out of range");
}

TEST(GeodesicInputTest, NonManifoldEdge) {
  // Three triangles on edge (0, 1).
  TriMesh mesh;
  mesh.V.resize(5, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  mesh.F.resize(3, 3);
  mesh.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  expect_invalid(mesh, "non-manifold");
}

TEST(GeodesicInputTest, InconsistentOrientation) {
  TriMesh mesh = test::tetrahedron();
  mesh.F.row(3) << 1, 3, 2;
  expect_invalid(mesh, "inconsistently oriented");
}

TEST(GeodesicInputTest, NonManifoldVertex) {
  // Two open fans (squares) touching only at vertex 0: add_face accepts it,
  // the vertex check must not.
  TriMesh mesh;
  mesh.V.resize(7, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0;
  mesh.F.resize(4, 3);
  mesh.F << 0, 1, 2, 0, 2, 3, 0, 4, 5, 0, 5, 6;
  expect_invalid(mesh, "vertex 0 is non-manifold");
}

TEST(GeodesicInputTest, DegenerateFace) {
  TriMesh mesh = test::tetrahedron();
  mesh.F(1, 2) = 1;  // repeated corner
  expect_invalid(mesh, "degenerate");
  TriMesh flat;  // three collinear corners
  flat.V.resize(4, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 1, 1, 0;
  flat.F.resize(2, 3);
  flat.F << 0, 1, 2, 0, 3, 1;
  expect_invalid(flat, "degenerate");
}

TEST(GeodesicInputTest, DisconnectedOrIsolated) {
  TriMesh two = test::tetrahedron();
  two.V.conservativeResize(8, 3);
  two.V.bottomRows(4) = two.V.topRows(4).array() + 5.0;
  two.F.conservativeResize(8, 3);
  two.F.bottomRows(4) = two.F.topRows(4).array() + 4;
  expect_invalid(two, "2 connected components");
  TriMesh isolated = test::tetrahedron();
  isolated.V.conservativeResize(5, 3);
  isolated.V.row(4) << 3, 3, 3;
  expect_invalid(isolated, "used by no face");
}

TEST(GeodesicInputTest, NonFiniteCoordinates) {
  TriMesh mesh = test::tetrahedron();
  mesh.V(2, 1) = std::nan("");
  expect_invalid(mesh, "NaN or infinite coordinates");
}

/// The unit tetrahedron stretched along x by `stretch` and thinned in y and z
/// by `1 / stretch`: its smallest angle is about 1 / stretch².
TriMesh needle(double stretch) {
  TriMesh m = test::tetrahedron();
  m.V.col(0) *= stretch;
  m.V.rightCols(2) /= stretch;
  return m;
}

TEST(GeodesicInputTest, NearlyDegenerateTrianglesAreRefusedWithTheWorstAngle) {
  // Angles of 1e-12 rad: CGAL's intrinsic Delaunay flips loop forever on
  // this mesh (and exact shortest paths crash on thinner ones); refused
  // before either starts.
  const TriMesh thin = needle(1e6);
  for (GeodesicMethod m : kMethods) {
    try {
      const GeodesicSolver solver(thin, m);
      ADD_FAILURE() << to_string(m) << ": accepted a mesh with angles of 1e-12 rad";
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("nearly degenerate triangles"), std::string::npos) << what;
      EXPECT_NE(what.find("smallest angle 1e-12 rad"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  // A spike to 1e40 on a sphere: one vertex, its five triangles.
  TriMesh spike = test::icosphere(1);
  spike.V.row(0) *= 1e40;
  expect_invalid(spike, "5 nearly degenerate triangles");
}

TEST(GeodesicInputTest, ThinButResolvableTrianglesAreAccepted) {
  // Angles of 1e-6 rad (twice the limit) still work with both methods.
  const TriMesh thin = needle(1e3);
  for (GeodesicMethod m : kMethods) {
    const GeodesicSolver solver(thin, m);
    for (int s = 0; s < 4; ++s) expect_valid_field(solver.distances(s), 4, s);
  }
}

// --- fields within a horizon ------------------------------------------------

/// The exact field within `horizon` against the whole one: the same
/// distances (to rounding) wherever the whole field is at most the horizon,
/// +infinity wherever it is beyond. Returns the work of the local query.
std::uint64_t expect_whole_within(const GeodesicSolver& exact, int source, const Eigen::VectorXd& whole, double horizon,
                                  const std::string& what) {
  const std::uint64_t before = exact.work();
  const Eigen::VectorXd local = exact.distances(source, horizon);
  const std::uint64_t work = exact.work() - before;
  EXPECT_EQ(local.size(), whole.size());
  EXPECT_EQ(local[source], 0.0);
  int inside = 0, wrong = 0;
  for (Eigen::Index v = 0; v < whole.size(); ++v) {
    const double tolerance = 1e-12 * horizon;
    if (std::abs(whole[v] - horizon) <= tolerance) continue;  // either side of the horizon is right
    if (whole[v] < horizon) {
      ++inside;
      wrong += !(std::abs(local[v] - whole[v]) <= tolerance);
    } else {
      wrong += !std::isinf(local[v]);
    }
  }
  EXPECT_EQ(wrong, 0) << what << ", source " << source << ", horizon " << horizon << " (" << inside
                      << " vertices inside)";
  return work;
}

// On a torus, from the smallest horizon to beyond the farthest vertex: the
// local field is the whole one where it counts, and a chart-sized horizon
// costs CGAL a fraction of the whole field's work.
TEST(GeodesicHorizonTest, ExactWithinAHorizonIsTheWholeFieldThereAndInfinityBeyond) {
  const TriMesh mesh = test::bumpy_torus(32, 20);
  const GeodesicSolver exact(mesh, GeodesicMethod::Exact);
  const int n = static_cast<int>(mesh.num_vertices());
  for (int source : {0, n / 3, 2 * n / 3 + 5}) {
    const std::uint64_t before = exact.work();
    const Eigen::VectorXd whole = exact.distances(source);
    const std::uint64_t whole_work = exact.work() - before;
    EXPECT_GT(whole_work, 0u);
    for (double fraction : {0.0, 0.02, 0.1, 0.3, 0.6, 1.0, 2.0}) {
      const std::uint64_t work = expect_whole_within(exact, source, whole, fraction * whole.maxCoeff(), "bumpy torus");
      if (fraction == 0.1) {
        EXPECT_LT(2 * work, whole_work) << "source " << source;
      }
    }
  }
}

// From every third source of coarse meshes (a jittered torus, a cone of
// few rings), where the heat method errs most: where the part it finds does
// not pass its check (here 4 times), the field is taken on the part found by
// Euclidean distance, which must give the same.
TEST(GeodesicHorizonTest, ExactWithinAHorizonFromEverySourceOfCoarseMeshes) {
  for (const TriMesh& mesh : {jittered_torus(14, 7, 3), test::closed_cone(6, 10)}) {
    const GeodesicSolver exact(mesh, GeodesicMethod::Exact);
    const double scale = std::sqrt(surface_area(mesh));
    for (int source = 0; source < static_cast<int>(mesh.num_vertices()); source += 3) {
      const Eigen::VectorXd whole = exact.distances(source);
      for (double fraction : {0.0, 0.05, 0.15, 0.3})
        expect_whole_within(exact, source, whole, fraction * scale, "coarse");
    }
  }
}

// The heat method has no cheaper part to work on: any horizon gives the
// whole field, bit for bit, and no exact work. A horizon must be a
// distance.
TEST(GeodesicHorizonTest, HeatIgnoresTheHorizonAndBadHorizonsAreRefused) {
  const TriMesh mesh = torus(30, 20);
  const GeodesicSolver heat(mesh, GeodesicMethod::Heat), exact(mesh, GeodesicMethod::Exact);
  const Eigen::VectorXd whole = heat.distances(7);
  EXPECT_EQ(heat.distances(7, 0.05), whole);
  EXPECT_EQ(heat.distances(7, 0.0), whole);
  EXPECT_EQ(heat.work(), 0u);
  for (const GeodesicSolver* solver : {&heat, &exact}) {
    EXPECT_THROW(solver->distances(7, -1e-9), InvalidInput);
    EXPECT_THROW(solver->distances(7, std::nan("")), InvalidInput);
  }
}

// On a real mesh whose legs, trunk and ears come near each other, so that
// the parts the local fields use have gaps, cut edges and vertices split
// into several fans.
TEST(GeodesicHorizonTest, ExactWithinAHorizonOnRealMeshes) {
  const auto mesh = repaired_data_mesh("cgal/elephant.off");
  if (!mesh) GTEST_SKIP() << "cgal/elephant.off (libcgal-demo) not found in " ISC_DATA_DIR;
  const GeodesicSolver exact(*mesh, GeodesicMethod::Exact);
  const int n = static_cast<int>(mesh->num_vertices());
  const double scale = std::sqrt(surface_area(*mesh));
  for (int source : {n / 7, n / 2, n - 3}) {
    const Eigen::VectorXd whole = exact.distances(source);
    for (double fraction : {0.05, 0.15, 0.3}) expect_whole_within(exact, source, whole, fraction * scale, "elephant");
  }
}

// --- real meshes and cost ----------------------------------------------------

TEST(GeodesicRealMeshTest, HeatAgreesWithExactOnElephant) {
  const auto mesh = repaired_data_mesh("cgal/elephant.off");
  if (!mesh) GTEST_SKIP() << "cgal/elephant.off (libcgal-demo) not found in " ISC_DATA_DIR;
  const GeodesicSolver heat(*mesh, GeodesicMethod::Heat), exact(*mesh, GeodesicMethod::Exact);
  const int n = static_cast<int>(mesh->num_vertices());
  double mean = 0.0;
  const int sources = 6;
  for (int k = 0; k < sources; ++k) {
    const int source = k * n / sources;
    const Eigen::VectorXd h = heat.distances(source), e = exact.distances(source);
    expect_valid_field(h, mesh->num_vertices(), source);
    expect_valid_field(e, mesh->num_vertices(), source);
    const FieldError err = field_error(h, e, source);
    EXPECT_LT(err.l1_relative, 0.05) << "source " << source;
    mean += err.mean_relative / sources;
  }
  std::cout << "[ measure  ] elephant (" << n << " vertices): heat vs exact mean relative error " << mean << "\n";
  EXPECT_LT(mean, 0.08);
}

// The heat method against exact polyhedral distances on a 2000-vertex torus
// (speed is measured in bench/geodesic_bench, BENCHMARKS.md).
TEST(GeodesicAccuracyTest, HeatAgreesWithExactOnATorus) {
  const TriMesh mesh = torus(50, 40);  // 2000 vertices
  const int n = static_cast<int>(mesh.num_vertices());
  const GeodesicSolver heat(mesh, GeodesicMethod::Heat);
  const GeodesicSolver exact(mesh, GeodesicMethod::Exact);
  const int sources = 20;
  double mean_rel = 0.0, l1 = 0.0;
  for (int k = 0; k < sources; ++k) {
    const int source = k * n / sources;
    const FieldError err = field_error(heat.distances(source), exact.distances(source), source);
    mean_rel += err.mean_relative / sources;
    l1 += err.l1_relative / sources;
  }
  EXPECT_LT(mean_rel, 0.06);
  EXPECT_LT(l1, 0.06);
}

}  // namespace
}  // namespace isc
