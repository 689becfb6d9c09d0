#include "isc/mesh/resample.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
namespace {

using test::data;
using test::load_off;

/// Lowest triangle shape quality, 4·sqrt(3)·area / Σ edge², 1 = equilateral.
double min_quality(const TriMesh& m) {
  double q = 1.0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const double l = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    q = std::min(q, 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / l);
  }
  return q;
}

/// V - E + F, with E counted from the faces of a closed mesh.
long euler_characteristic(const TriMesh& m) {
  return static_cast<long>(m.V.rows()) - static_cast<long>(3 * m.F.rows() / 2) + static_cast<long>(m.F.rows());
}

/// The properties every resampled mesh must have, given its input.
void expect_resampled(const TriMesh& input, const TriMesh& out, std::size_t target, double area_tolerance,
                      const std::string& what) {
  const MeshReport in = check_mesh(input), r = check_mesh(out);
  EXPECT_EQ(r.vertices, target) << what;
  EXPECT_EQ(r.components, 1u) << what;
  EXPECT_EQ(r.closed(), in.closed()) << what;
  EXPECT_TRUE(r.manifold()) << what;
  EXPECT_EQ(r.inconsistent_edges, 0u) << what;
  EXPECT_EQ(r.degenerate_faces, 0u) << what;
  EXPECT_EQ(r.duplicate_faces, 0u) << what;
  EXPECT_EQ(r.isolated_vertices, 0u) << what;
  EXPECT_TRUE(r.problems().empty()) << what << ": " << r.problems()[0];
  EXPECT_NEAR(r.area, in.area, area_tolerance * in.area) << what;
  if (in.closed()) {
    EXPECT_GT(r.signed_volume, 0.0) << what << ": orientation lost";
    EXPECT_NEAR(r.signed_volume, in.signed_volume, 2 * area_tolerance * in.signed_volume) << what;
    EXPECT_EQ(euler_characteristic(out), euler_characteristic(input)) << what << ": genus changed";
  }
}

TEST(Resample, ZeroKeepsTheMesh) {
  const TriMesh m = test::torus(10, 7);
  const TriMesh out = resample(m, {0});
  EXPECT_EQ(out.V, m.V);
  EXPECT_EQ(out.F, m.F);
}

TEST(Resample, TargetAlreadyMet) {
  const TriMesh m = test::icosphere(2);
  const TriMesh out = resample(m, {162});
  EXPECT_EQ(out.V, m.V);
  EXPECT_EQ(out.F, m.F);
}

TEST(Resample, Refusals) {
  for (std::size_t target : {1u, 2u, 3u}) EXPECT_THROW(resample(test::icosphere(2), {target}), InvalidInput);
  try {
    resample(TriMesh{}, {100});
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "resample: the mesh has no faces");
  }
  TriMesh bowtie;
  bowtie.V.resize(5, 3);
  bowtie.V << 0, 0, 0, 1, 1, 0, 1, -1, 0, -1, 1, 0, -1, -1, 0;
  bowtie.F.resize(2, 3);
  bowtie.F << 0, 2, 1, 0, 3, 4;
  EXPECT_THROW(resample(bowtie, {100}), InvalidInput);  // not a manifold: repair first
  TriMesh flipped = test::icosphere(2);
  std::swap(flipped.F(0, 1), flipped.F(0, 2));
  EXPECT_THROW(resample(flipped, {100}), InvalidInput);
}

TEST(Resample, UnusedVerticesAreDropped) {
  const TriMesh m = test::icosphere(2);
  TriMesh extra = m;
  extra.V.conservativeResize(m.V.rows() + 2, 3);
  extra.V.bottomRows(2).setConstant(7.0);
  const TriMesh a = resample(m, {100}), b = resample(extra, {100});
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
}

// Subdividing a torus of 1950 vertices (3 edges and 2 faces per vertex)
// quadruples it each round, to 1,996,800 after five: for a target one below
// 1,996,800 − kMaxUpsampleCollapses the collapse back would be one past the
// limit, refused before any subdivision, naming the largest target one
// round less reaches.
TEST(Resample, RefusesATargetThatSubdivisionWouldOvershootTooFar) {
  const TriMesh torus = test::torus(50, 39);
  const std::size_t target = 1'996'800 - kMaxUpsampleCollapses - 1;
  try {
    resample(torus, {target});
    ADD_FAILURE() << "not refused";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("subdividing 1950 vertices towards 996799 makes 1996800, and collapsing 1000001 edges back"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("ask for at most 499200 vertices"), std::string::npos) << what;
  }
}

/// An open cone: apex 0 above a ring of n vertices, n triangles at the apex.
TriMesh cone(int n) {
  TriMesh m;
  m.V.resize(n + 1, 3);
  m.F.resize(n, 3);
  m.V.row(0) << 0, 0, 1;
  for (int i = 0; i < n; ++i) {
    m.V.row(i + 1) << std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0;
    m.F.row(i) << 0, i + 1, 1 + (i + 1) % n;
  }
  return m;
}

TEST(Resample, RefusesAVertexOfAbsurdValence) {
  // Edge collapse costs about the cube of the largest valence: a cone of
  // 2000 triangles ran for minutes. Refused up front, naming the vertex.
  try {
    resample(cone(static_cast<int>(kMaxResampleValence) + 1), {50});
    ADD_FAILURE() << "accepted a vertex of valence " << kMaxResampleValence + 1;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0 is a corner of 257 triangles"), std::string::npos) << e.what();
  }
  // At the limit it is still resampled.
  const TriMesh m = cone(static_cast<int>(kMaxResampleValence));
  const TriMesh out = resample(m, {100});
  expect_resampled(m, out, 100, 0.05, "cone");
}

TEST(Resample, SimplifiesAnIcosphere) {
  const TriMesh in = test::icosphere(5);
  ASSERT_EQ(in.V.rows(), 10242);
  const TriMesh out = resample(in);
  expect_resampled(in, out, 2000, 0.02, "icosphere(5)");
  for (Eigen::Index v = 0; v < out.V.rows(); ++v) EXPECT_NEAR(out.V.row(v).norm(), 1.0, 0.01);
  EXPECT_GT(min_quality(out), 0.2);
}

TEST(Resample, RefinesAnIcosphere) {
  const TriMesh in = test::icosphere(2);
  const TriMesh out = resample(in);
  expect_resampled(in, out, 2000, 0.01, "icosphere(2)");
  // Subdivision and collapse only ever put vertices on (or very near) the
  // input's faces, all inside the unit sphere.
  for (Eigen::Index v = 0; v < out.V.rows(); ++v) EXPECT_LE(out.V.row(v).norm(), 1.0 + 1e-3);
  EXPECT_GT(min_quality(out), 0.1);
}

TEST(Resample, KeepsTheGenusOfATorus) {
  for (const auto& [nu, nv] : {std::pair{120, 60}, std::pair{40, 20}}) {
    const TriMesh in = test::torus(nu, nv);
    const TriMesh out = resample(in);
    expect_resampled(in, out, 2000, 0.02, "torus " + std::to_string(nu * nv));
    EXPECT_EQ(euler_characteristic(out), 0);
  }
}

TEST(Resample, OpenMeshKeepsItsRim) {
  const TriMesh in = test::rigid_motion(test::grid(40), 11);
  const TriMesh out = resample(in, {400});
  expect_resampled(in, out, 400, 0.01, "grid");
  EXPECT_EQ(check_mesh(out).boundary_loops, 1u);
}

TEST(Resample, SmallTargets) {
  const TriMesh sphere = test::icosphere(3);
  for (std::size_t target : {4u, 5u, 12u, 100u}) {
    const TriMesh out = resample(sphere, {target});
    EXPECT_EQ(out.V.rows(), static_cast<Eigen::Index>(target));
    EXPECT_TRUE(check_mesh(out).closed());
    EXPECT_TRUE(check_mesh(out).manifold());
    EXPECT_GT(check_mesh(out).signed_volume, 0.0);
  }
  // Upwards from a tetrahedron, to a few more vertices than it has.
  TriMesh tetra;
  tetra.V.resize(4, 3);
  tetra.V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  tetra.F.resize(4, 3);
  tetra.F << 0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2;
  if (check_mesh(tetra).signed_volume < 0) tetra.F.col(1).swap(tetra.F.col(2));
  for (std::size_t target : {5u, 6u, 40u}) {
    const TriMesh out = resample(tetra, {target});
    EXPECT_EQ(out.V.rows(), static_cast<Eigen::Index>(target));
    EXPECT_NEAR(check_mesh(out).area, check_mesh(tetra).area, 1e-9) << "splitting a flat face keeps its area";
  }
}

TEST(Resample, Deterministic) {
  const TriMesh in = test::rigid_motion(test::icosphere(4), 5);  // 2562 vertices
  const ResampleOptions options{1000};
  const TriMesh a = resample(in, options), b = resample(in, options);
  ASSERT_EQ(a.V.rows(), b.V.rows());
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(0, std::memcmp(a.V.data(), b.V.data(), sizeof(double) * static_cast<std::size_t>(a.V.size())));
  const TriMesh small = test::torus(30, 15);
  EXPECT_EQ(resample(small).F, resample(small).F);
}

// Issue 18, item 6: a mesh moved by 1e9 resampled to another surface (1.2%
// of its area lost), and man.off moved so far was classified as glasses.
TEST(Resample, AFarMovedCopyResamplesToTheSameSurfaceMoved) {
  const TriMesh in = test::bumpy_torus(60, 30);  // 1800 vertices, extent about 3
  ResampleOptions options;
  options.vertices = 1000;
  const TriMesh base = resample(in, options);
  const double area = surface_area(base);
  for (const double offset : {1e3, 1e7, 1e9}) {
    TriMesh moved = in;
    moved.V.array() += offset;
    TriMesh out = resample(moved, options);
    ASSERT_EQ(out.V.rows(), base.V.rows()) << offset;
    out.V.array() -= offset;
    // The input itself is rounded to 1e-16 of the offset, which may reorder
    // near-tied collapses: the same surface, resampled alike.
    EXPECT_NEAR(surface_area(out), area, 1e-3 * area) << offset;
    EXPECT_LT((out.V.colwise().maxCoeff() - base.V.colwise().maxCoeff()).cwiseAbs().maxCoeff(), 1e-2) << offset;
    EXPECT_LT((out.V.colwise().minCoeff() - base.V.colwise().minCoeff()).cwiseAbs().maxCoeff(), 1e-2) << offset;
  }
}

/// Whether two matrices hold the same bits.
template <typename M>
bool same_bits(const M& a, const M& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(typename M::Scalar) * static_cast<std::size_t>(a.size())) == 0;
}

// Issue 30: where a mesh sits and its size must not change how it is
// resampled. A move that is exact (a dyadic mesh, offsets that are
// multiples of its grid) gives the same collapses, so the same faces and
// the same vertices moved, each within the rounding of the addition that
// puts it back (and the original's own: within an ulp of the offset, 1.9e-9
// at 1e7); a power of two
// gives the very same bits scaled. Before the centred frame, the collapse
// ran at the mesh's own place (a mesh near the origin) or at whatever
// remainder working_origin's grid left (a moved one): the same arithmetic
// on other numbers, other roundings, and a different resampling.
TEST(Resample, ExactlyMovedOrScaledCopiesResampleIdentically) {
  const TriMesh in = test::dyadic_lumpy_torus(60, 30);  // 1800 vertices, extent about 3
  const ResampleOptions options{1000};
  const TriMesh base = resample(in, options);
  for (const Eigen::RowVector3d& offset :
       {Eigen::RowVector3d(1000.25, -7.5, 0.125), Eigen::RowVector3d(1e7 + 0.375, -2.5e6, 3e6 - 0.5),
        Eigen::RowVector3d(-1e7, 1e7, 1e7 + 1.0)}) {
    TriMesh moved = in;
    moved.V.rowwise() += offset;
    ASSERT_TRUE(same_bits(Vertices(moved.V.rowwise() - offset), in.V)) << "the move is not exact: " << offset;
    TriMesh out = resample(moved, options);
    ASSERT_EQ(out.F, base.F) << offset;
    out.V.rowwise() -= offset;
    const double ulp = std::ldexp(1.0, std::ilogb(offset.cwiseAbs().maxCoeff() + 4.0) - 52);
    EXPECT_LE((out.V - base.V).cwiseAbs().maxCoeff(), ulp) << offset;
  }
  for (const int k : {-10, 10, 40}) {
    TriMesh scaled = in;
    scaled.V *= std::ldexp(1.0, k);
    const TriMesh out = resample(scaled, options);
    EXPECT_EQ(out.F, base.F) << k;
    EXPECT_TRUE(same_bits(Vertices(std::ldexp(1.0, -k) * out.V), base.V)) << k;
  }
  // Scaling by 1e3 rounds the input by 1e-16 of itself; the placements
  // (4x4 solves of near-singular quadrics) magnify that to about 4e-12 of the
  // extent (measured): 1e-10 of it leaves room, and stays far below what a
  // different collapse would move (a good fraction of an edge, 0.1).
  for (const double s : {1e3, 1e-3}) {
    TriMesh scaled = in;
    scaled.V *= s;
    const TriMesh out = resample(scaled, options);
    EXPECT_EQ(out.F, base.F) << s;
    EXPECT_LE((out.V / s - base.V).cwiseAbs().maxCoeff(), 1e-10 * 3.0) << s;
  }
}

/// Loads, repairs (as the pipeline does) and resamples a data mesh to 2000,
/// checking the result; false when the file is absent. (Speed is measured
/// in bench/, BENCHMARKS.md.)
bool resample_data_mesh(const std::string& relative, double area_tolerance = 0.03) {
  TriMesh raw;
  if (!load_off(data(relative), raw)) return false;
  const TriMesh in = repair_mesh(raw).mesh;
  const TriMesh out = resample(in);
  expect_resampled(in, out, 2000, area_tolerance, relative);
  return true;
}

TEST(Resample, CgalMan) {
  if (!resample_data_mesh("cgal/man.off")) GTEST_SKIP() << "test data " << data("cgal/man.off") << " not found";
}

TEST(Resample, ShrecMeshes) {
  // 305: the largest (27824 vertices); 321, 338: mech; 353: a bearing made of
  // slivers, 262: a thin spring (771 vertices, refined); 125, 1: small, human.
  int done = 0;
  for (const char* file : {"305", "321", "338", "353", "262", "125", "1"}) {
    const std::string path = std::string("shrec07-dev/meshes/") + file + ".off";
    done += resample_data_mesh(path);
  }
  if (done == 0) GTEST_SKIP() << "SHREC test data not found under " << data("shrec07-dev");
  EXPECT_EQ(done, 7);
}

TEST(Resample, LargestToscaMesh) {
  if (!resample_data_mesh("tosca-dev/meshes/cat0.off")) GTEST_SKIP() << "TOSCA test data not found";
}

}  // namespace
}  // namespace isc
