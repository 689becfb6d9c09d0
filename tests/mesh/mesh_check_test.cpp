#include "isc/mesh/mesh_check.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
namespace {

// ---------------------------------------------------------------------------
// Helpers

TriMesh make(const std::vector<Eigen::RowVector3d>& vertices, const std::vector<std::array<int, 3>>& faces) {
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = vertices[i];
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) m.F(static_cast<Eigen::Index>(f), c) = faces[f][static_cast<std::size_t>(c)];
  return m;
}

TriMesh scaled(TriMesh m, double factor) {
  m.V *= factor;
  return m;
}

TriMesh translated(TriMesh m, const Eigen::RowVector3d& by) {
  m.V.rowwise() += by;
  return m;
}

TriMesh with_face(TriMesh m, const std::array<int, 3>& face) {
  m.F.conservativeResize(m.F.rows() + 1, 3);
  m.F.row(m.F.rows() - 1) << face[0], face[1], face[2];
  return m;
}

TriMesh with_vertex(TriMesh m, const Eigen::RowVector3d& p) {
  m.V.conservativeResize(m.V.rows() + 1, 3);
  m.V.row(m.V.rows() - 1) = p;
  return m;
}

TriMesh without_faces(const TriMesh& m, const std::set<int>& drop) {
  TriMesh out;
  out.V = m.V;
  out.F.resize(m.F.rows() - static_cast<Eigen::Index>(drop.size()), 3);
  Eigen::Index k = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (!drop.count(static_cast<int>(f))) out.F.row(k++) = m.F.row(f);
  return out;
}

TriMesh reversed(TriMesh m) {
  m.F.col(1).swap(m.F.col(2));
  return m;
}

double triangle_area(const TriMesh& m, Eigen::Index f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

/// Unit cube [0,1]³, 12 outward triangles.
TriMesh cube() {
  return make({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}, {{0, 2, 1},
                                                                                                         {0, 3, 2},
                                                                                                         {4, 5, 6},
                                                                                                         {4, 6, 7},
                                                                                                         {0, 1, 5},
                                                                                                         {0, 5, 4},
                                                                                                         {1, 2, 6},
                                                                                                         {1, 6, 5},
                                                                                                         {2, 3, 7},
                                                                                                         {2, 7, 6},
                                                                                                         {3, 0, 4},
                                                                                                         {3, 4, 7}});
}

/// A regular tetrahedron-like closed cone: apex `apex`, base triangle around
/// it below (outward faces). Two of them sharing the apex vertex make a
/// closed "bowtie".
TriMesh tetrahedron(const Eigen::RowVector3d& apex, double dz) {
  const Eigen::RowVector3d b0 = apex + Eigen::RowVector3d(1, 0, dz), b1 = apex + Eigen::RowVector3d(-0.5, 0.8, dz),
                           b2 = apex + Eigen::RowVector3d(-0.5, -0.8, dz);
  TriMesh m = make({apex, b0, b1, b2}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
  if (check_mesh(m).signed_volume < 0) m = reversed(m);
  return m;
}

/// The cube with a zero-area "cap": the edge 0-1 of face {0, 1, 5} is split
/// at its exact midpoint m, and the sliver {0, 1, m} (collinear corners)
/// keeps the mesh closed.
TriMesh cube_with_cap() {
  TriMesh m = with_vertex(cube(), {0.5, 0, 0});  // vertex 8
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (m.F(f, 0) == 0 && m.F(f, 1) == 1 && m.F(f, 2) == 5) m.F.row(f) << 0, 8, 5;
  m = with_face(m, {8, 1, 5});
  // Face {0, 2, 1} (bottom) ran 1 -> 0; the cap runs 0 -> 1 through 8.
  return with_face(m, {0, 1, 8});
}

using test::data;
using test::load_off;

#define LOAD_OR_SKIP(mesh, relative) \
  TriMesh mesh;                      \
  if (!load_off(data(relative), mesh)) GTEST_SKIP() << "test data " << data(relative) << " not found"

std::vector<std::string> shrec_files() {
  std::vector<std::string> files;
  std::ifstream manifest(data("shrec07-dev/manifest.csv"));
  std::string line;
  std::getline(manifest, line);  // header
  while (std::getline(manifest, line)) files.push_back("shrec07-dev/" + line.substr(0, line.find(',')));
  return files;
}

// ---------------------------------------------------------------------------
// check_mesh

TEST(CheckMesh, CleanIcosphere) {
  const TriMesh m = test::icosphere(3);
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.vertices, 642u);
  EXPECT_EQ(r.faces, 1280u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.boundary_loops, 0u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.degenerate_faces, 0u);
  EXPECT_EQ(r.duplicate_faces, 0u);
  EXPECT_EQ(r.duplicate_vertices, 0u);
  EXPECT_EQ(r.isolated_vertices, 0u);
  EXPECT_EQ(r.nonfinite_vertices, 0u);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.problems().empty());
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) area += triangle_area(m, f);
  EXPECT_NEAR(r.area, area, 1e-12 * area);
  EXPECT_LT(r.area, 4 * M_PI);  // inscribed in the unit sphere
  EXPECT_GT(r.area, 0.98 * 4 * M_PI);
  EXPECT_LT(r.signed_volume, 4 * M_PI / 3);
  EXPECT_GT(r.signed_volume, 0.97 * 4 * M_PI / 3);
  EXPECT_LE(r.bbox_max.maxCoeff(), 1.0 + 1e-12);
  EXPECT_GE(r.bbox_min.minCoeff(), -1.0 - 1e-12);
  EXPECT_GT(r.bbox_max.minCoeff(), 0.95);
}

TEST(CheckMesh, TorusIsCleanAndClosed) {
  const MeshReport r = check_mesh(test::torus(24, 12));
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.problems().empty());
  EXPECT_GT(r.signed_volume, 0.0);
}

TEST(CheckMesh, TwoDisjointSpheres) {
  const TriMesh m = test::join(test::icosphere(2), translated(test::icosphere(2), {3, 0, 0}));
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.components, 2u);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.problems(), std::vector<std::string>{"2 connected components"});
}

TEST(CheckMesh, GridHasOneBoundaryLoop) {
  for (int n : {1, 2, 5, 16}) {
    const MeshReport r = check_mesh(test::grid(n));
    EXPECT_EQ(r.boundary_edges, static_cast<std::size_t>(4 * n)) << n;
    EXPECT_EQ(r.boundary_loops, 1u) << n;
    EXPECT_FALSE(r.closed());
    EXPECT_TRUE(r.manifold());
    EXPECT_EQ(r.components, 1u);
    EXPECT_TRUE(r.problems().empty()) << "an open mesh is not a problem";
  }
}

TEST(CheckMesh, AnnulusHasTwoBoundaryLoops) {
  // grid(3): quad (i, j) is faces 2(3i + j) and 2(3i + j) + 1; drop the middle one.
  const MeshReport r = check_mesh(without_faces(test::grid(3), {8, 9}));
  EXPECT_EQ(r.boundary_edges, 16u);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_TRUE(r.manifold());
}

TEST(CheckMesh, HolesMeetingDiagonallyAtAVertex) {
  // grid(4) without quads (1, 1) and (2, 2): they share corner vertex 12,
  // whose remaining faces form two fans, each touching both holes. Split at
  // that vertex, the rims of the two holes run into each other: one loop.
  const MeshReport r = check_mesh(without_faces(test::grid(4), {10, 11, 20, 21}));
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.boundary_edges, 16u + 8u);
  EXPECT_EQ(r.boundary_loops, 2u);  // the outer rim, and the figure-eight of the holes
}

/// The icosphere(3) with a slit at vertex 0: a copy of it (index 642) takes
/// over one of its faces.
TriMesh cracked_sphere() {
  TriMesh m = with_vertex(test::icosphere(3), test::icosphere(3).V.row(0));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (m.F(f, 0) == 0) {
      m.F(f, 0) = 642;
      break;
    }
  return m;
}

TEST(CheckMesh, CrackIsDuplicateVertices) {
  const MeshReport r = check_mesh(cracked_sphere());
  EXPECT_EQ(r.duplicate_vertices, 1u);
  EXPECT_EQ(r.isolated_vertices, 0u);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_EQ(r.boundary_loops, 1u);
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 duplicate vertex"});
}

TEST(CheckMesh, TouchingCopiesAreNotDuplicates) {
  // Two closed tetrahedra whose apexes are distinct vertices at one point:
  // merging them would make a non-manifold vertex.
  const TriMesh m = test::join(tetrahedron({0, 0, 0}, -1), tetrahedron({0, 0, 0}, 1));
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.duplicate_vertices, 0u);
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
}

TEST(CheckMesh, IsolatedVertex) {
  MeshReport r = check_mesh(with_vertex(test::icosphere(2), {5, 5, 5}));
  EXPECT_EQ(r.isolated_vertices, 1u);
  EXPECT_EQ(r.duplicate_vertices, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_DOUBLE_EQ(r.bbox_max.x(), 5.0);
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 isolated vertex"});
  // An unused copy of a used vertex is isolated, not a duplicate.
  r = check_mesh(with_vertex(test::icosphere(2), test::icosphere(2).V.row(7)));
  EXPECT_EQ(r.isolated_vertices, 1u);
  EXPECT_EQ(r.duplicate_vertices, 0u);
}

TEST(CheckMesh, AFarUnusedVertexChangesNeitherAreaNorVolume) {
  // The unit cube: area 6 and volume 1 exactly, whatever lies unused beside it.
  for (const double far : {1e3, 1e9, 1e15}) {
    const MeshReport r = check_mesh(with_vertex(cube(), {far, -far, far}));
    EXPECT_EQ(r.isolated_vertices, 1u) << far;
    EXPECT_NEAR(r.area, 6.0, 1e-12) << far;
    EXPECT_NEAR(r.signed_volume, 1.0, 1e-12) << far;
    EXPECT_DOUBLE_EQ(r.bbox_max.x(), far);
  }
}

TEST(CheckMesh, FaceWithRepeatedCornerIsDegenerate) {
  const MeshReport r = check_mesh(with_face(test::icosphere(2), {0, 0, 1}));
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_TRUE(r.closed()) << "faces with a repeated corner take no part in the topology";
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 degenerate face"});
}

TEST(CheckMesh, CollinearCornersAreDegenerate) {
  const MeshReport r = check_mesh(cube_with_cap());
  EXPECT_EQ(r.degenerate_faces, 1u);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 degenerate face"});
  // Collinear in exact arithmetic although no coordinate is a round number.
  const double s = 0.1;
  EXPECT_EQ(check_mesh(make({{s, 3 * s, 7 * s}, {2 * s, 6 * s, 14 * s}, {4 * s, 12 * s, 28 * s}}, {{0, 1, 2}}))
                .degenerate_faces,
            1u);
}

TEST(CheckMesh, ThinButValidSliverIsNotDegenerate) {
  const MeshReport r = check_mesh(make({{0, 0, 0}, {1, 0, 0}, {0.5, 1e-12, 0}}, {{0, 1, 2}}));
  EXPECT_EQ(r.degenerate_faces, 0u);
  EXPECT_NEAR(r.area, 0.5e-12, 1e-24);
}

TEST(CheckMesh, ThreeFacesOnAnEdge) {
  const TriMesh m =
      make({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 0u) << "documented: a non-manifold edge alone does not count at its ends";
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.manifold());
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 non-manifold edge"});
}

TEST(CheckMesh, FinOnAClosedSphere) {
  const TriMesh sphere = test::icosphere(2);
  TriMesh m = with_vertex(sphere, {0, 0, 3});
  m = with_face(m, {sphere.F(0, 0), sphere.F(0, 1), static_cast<int>(sphere.V.rows())});
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 2u);
}

TEST(CheckMesh, BowtieOfTwoTriangles) {
  const TriMesh m = make({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}}, {{0, 2, 1}, {0, 3, 4}});
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.problems(), std::vector<std::string>{"1 non-manifold vertex"});
}

TEST(CheckMesh, TwoConesSharingTheirApex) {
  TriMesh lower = tetrahedron({0, 0, 0}, -1), upper = tetrahedron({0, 0, 0}, 1);
  TriMesh m = test::join(lower, upper);
  for (Eigen::Index f = lower.F.rows(); f < m.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (m.F(f, c) == 4) m.F(f, c) = 0;  // the upper apex is the lower one
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.isolated_vertices, 1u);  // the upper apex, now unused
}

TEST(CheckMesh, FlippedFace) {
  TriMesh m = test::icosphere(2);
  std::swap(m.F(7, 1), m.F(7, 2));
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.inconsistent_edges, 3u);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.problems(), std::vector<std::string>{"3 edges with inconsistent orientation"});
}

TEST(CheckMesh, InwardFacingSphere) {
  const MeshReport r = check_mesh(reversed(test::icosphere(2)));
  EXPECT_LT(r.signed_volume, 0.0);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.problems(), std::vector<std::string>{"faces point inward (negative volume)"});
}

TEST(CheckMesh, NonFiniteCoordinates) {
  TriMesh m = test::icosphere(2);
  m.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
  m.V(5, 0) = std::numeric_limits<double>::infinity();
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.nonfinite_vertices, 2u);
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if ((m.F.row(f).array() != 3).all() && (m.F.row(f).array() != 5).all()) area += triangle_area(m, f);
  EXPECT_NEAR(r.area, area, 1e-12);
  EXPECT_TRUE(r.bbox_min.allFinite() && r.bbox_max.allFinite());
  ASSERT_FALSE(r.problems().empty());
  EXPECT_EQ(r.problems()[0], "2 vertices with NaN or infinite coordinates");
}

TEST(CheckMesh, DuplicateFacesInEitherOrientation) {
  const TriMesh sphere = test::icosphere(2);
  TriMesh m = with_face(sphere, {sphere.F(0, 1), sphere.F(0, 2), sphere.F(0, 0)});  // same, rotated
  m = with_face(m, {sphere.F(1, 0), sphere.F(1, 2), sphere.F(1, 1)});               // reversed
  const MeshReport r = check_mesh(m);
  EXPECT_EQ(r.duplicate_faces, 2u);
  EXPECT_EQ(r.non_manifold_edges, 6u);  // faces 0 and 1 share no edge
  const auto problems = r.problems();
  EXPECT_NE(std::find(problems.begin(), problems.end(), "2 duplicate faces"), problems.end());
}

TEST(CheckMesh, EmptyAndOutOfRange) {
  EXPECT_EQ(check_mesh(TriMesh{}).problems(), std::vector<std::string>{"no faces"});
  TriMesh m = test::icosphere(1);
  m.F(3, 1) = 42;
  EXPECT_THROW(check_mesh(m), InvalidInput);
  m.F(3, 1) = -1;
  EXPECT_THROW(check_mesh(m), InvalidInput);
}

TEST(CheckMesh, SameCountsAfterRenumberingAndMotion) {
  const TriMesh m = test::join(test::torus(30, 12), with_face(test::grid(4), {0, 0, 3}));
  const MeshReport a = check_mesh(m);
  const MeshReport b = check_mesh(test::rigid_motion(test::renumber(m, 7), 3, 2.0));
  for (auto field : {&MeshReport::vertices, &MeshReport::faces, &MeshReport::components, &MeshReport::boundary_edges,
                     &MeshReport::boundary_loops, &MeshReport::non_manifold_edges, &MeshReport::non_manifold_vertices,
                     &MeshReport::inconsistent_edges, &MeshReport::degenerate_faces, &MeshReport::duplicate_faces,
                     &MeshReport::duplicate_vertices, &MeshReport::isolated_vertices})
    EXPECT_EQ(a.*field, b.*field);
  EXPECT_EQ(a.components, 2u);
  EXPECT_EQ(a.boundary_loops, 1u);
  EXPECT_EQ(a.degenerate_faces, 1u);
  EXPECT_NEAR(b.area, 4.0 * a.area, 1e-9 * a.area);
}

TEST(CheckMesh, ShrecMeshesAreWatertight) {
  const auto files = shrec_files();
  if (files.empty()) GTEST_SKIP() << "test data " << data("shrec07-dev/manifest.csv") << " not found";
  for (const auto& file : files) {
    TriMesh m;
    ASSERT_TRUE(load_off(data(file), m)) << file;
    const MeshReport r = check_mesh(m);
    EXPECT_TRUE(r.closed()) << file;
    EXPECT_EQ(r.components, 1u) << file;
    EXPECT_TRUE(r.problems().empty()) << file << ": " << r.problems()[0];
  }
}

TEST(CheckMesh, CgalDemoMeshes) {
  LOAD_OR_SKIP(man, "cgal/man.off");
  EXPECT_TRUE(check_mesh(man).problems().empty());
  EXPECT_TRUE(check_mesh(man).closed());
  LOAD_OR_SKIP(holes, "cgal/elephant-with-holes.off");
  EXPECT_GT(check_mesh(holes).boundary_loops, 10u);
  LOAD_OR_SKIP(bones, "cgal/bones.off");
  EXPECT_EQ(check_mesh(bones).components, 26u);
  LOAD_OR_SKIP(tet, "cgal/tet-shuffled.off");
  EXPECT_EQ(check_mesh(tet).inconsistent_edges, 4u);
}

// ---------------------------------------------------------------------------
// repair_mesh

void expect_clean(const TriMesh& m, const std::string& what) {
  const MeshReport r = check_mesh(m);
  EXPECT_TRUE(r.problems().empty()) << what << ": " << r.problems()[0];
  EXPECT_EQ(r.components, 1u) << what;
  EXPECT_TRUE(r.manifold()) << what;
}

bool has_note(const RepairResult& result, const std::string& part) {
  return std::any_of(result.notes.begin(), result.notes.end(),
                     [&](const std::string& note) { return note.find(part) != std::string::npos; });
}

/// Same faces, each up to a rotation of its corners (so same orientation).
bool same_oriented_faces(const Faces& a, const Faces& b) {
  auto canonical = [](const Faces& F) {
    std::vector<std::array<int, 3>> out;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  return canonical(a) == canonical(b);
}

TEST(RepairMesh, CleanInputComesBackUnchanged) {
  for (const TriMesh& m : {test::icosphere(3), test::torus(20, 9), test::grid(6)}) {
    for (bool strict : {false, true}) {
      const RepairResult result = repair_mesh(m, {strict});
      EXPECT_TRUE(result.notes.empty());
      EXPECT_EQ(result.mesh.V, m.V);
      EXPECT_EQ(result.mesh.F, m.F);
    }
  }
}

TEST(RepairMesh, MergesACrack) {
  const TriMesh sphere = test::icosphere(3);
  const RepairResult result = repair_mesh(cracked_sphere());
  EXPECT_EQ(result.notes, std::vector<std::string>{"merged 1 duplicate vertex"});
  EXPECT_EQ(result.mesh.V, sphere.V);
  EXPECT_EQ(result.mesh.F, sphere.F);
}

TEST(RepairMesh, RemovesIsolatedVertices) {
  const TriMesh sphere = test::icosphere(2);
  const RepairResult result = repair_mesh(with_vertex(with_vertex(sphere, {4, 4, 4}), sphere.V.row(3)));
  EXPECT_EQ(result.notes, std::vector<std::string>{"removed 2 unused vertices"});
  EXPECT_EQ(result.mesh.V, sphere.V);
  EXPECT_EQ(result.mesh.F, sphere.F);
}

TEST(RepairMesh, RemovesFacesWithARepeatedCorner) {
  const TriMesh sphere = test::icosphere(2);
  const RepairResult result = repair_mesh(with_face(with_face(sphere, {0, 0, 1}), {2, 3, 3}));
  EXPECT_EQ(result.notes, std::vector<std::string>{"removed 2 faces with a repeated corner"});
  EXPECT_EQ(result.mesh.V, sphere.V);
  EXPECT_EQ(result.mesh.F, sphere.F);
}

TEST(RepairMesh, RemovesDuplicateFaces) {
  const TriMesh sphere = test::icosphere(2);
  TriMesh m = with_face(sphere, {sphere.F(4, 1), sphere.F(4, 2), sphere.F(4, 0)});
  m = with_face(m, {sphere.F(9, 0), sphere.F(9, 2), sphere.F(9, 1)});
  const RepairResult result = repair_mesh(m);
  EXPECT_EQ(result.notes, std::vector<std::string>{"removed 2 duplicate faces"});
  EXPECT_EQ(result.mesh.V, sphere.V);
  EXPECT_EQ(result.mesh.F, sphere.F);
}

TEST(RepairMesh, MakesOrientationConsistent) {
  const TriMesh sphere = test::icosphere(2);
  for (Eigen::Index flipped : {Eigen::Index(0), Eigen::Index(37)}) {  // face 0 is where CGAL starts
    TriMesh m = sphere;
    std::swap(m.F(flipped, 1), m.F(flipped, 2));
    const RepairResult result = repair_mesh(m);
    EXPECT_EQ(result.notes, std::vector<std::string>{"reversed 1 face to make the orientation consistent"}) << flipped;
    EXPECT_EQ(result.mesh.V, sphere.V);
    EXPECT_TRUE(same_oriented_faces(result.mesh.F, sphere.F)) << flipped;
  }
}

TEST(RepairMesh, TurnsInwardFacesOutward) {
  const RepairResult result = repair_mesh(reversed(test::icosphere(2)));
  EXPECT_EQ(result.notes,
            std::vector<std::string>{"reversed all faces to point outward (the signed volume was negative)"});
  EXPECT_TRUE(same_oriented_faces(result.mesh.F, test::icosphere(2).F));
  EXPECT_GT(check_mesh(result.mesh).signed_volume, 0.0);
}

/// The upper half of icosphere(2) (the faces whose corners all have
/// z > −0.1), its vertices renumbered in order: an open cap, one boundary
/// loop, outward faces and a positive signed volume.
TriMesh open_cap() {
  const TriMesh sphere = test::icosphere(2);
  std::vector<int> index(static_cast<std::size_t>(sphere.V.rows()), -1);
  std::vector<std::array<int, 3>> faces;
  for (Eigen::Index f = 0; f < sphere.F.rows(); ++f) {
    bool upper = true;
    for (int c = 0; c < 3; ++c) upper = upper && sphere.V(sphere.F(f, c), 2) > -0.1;
    if (!upper) continue;
    faces.push_back({sphere.F(f, 0), sphere.F(f, 1), sphere.F(f, 2)});
    for (int v : faces.back()) index[static_cast<std::size_t>(v)] = 0;
  }
  std::vector<Eigen::RowVector3d> vertices;
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] == 0) {
      index[v] = static_cast<int>(vertices.size());
      vertices.push_back(sphere.V.row(static_cast<Eigen::Index>(v)));
    }
  for (auto& t : faces)
    for (int& v : t) v = index[static_cast<std::size_t>(v)];
  return make(vertices, faces);
}

TEST(RepairMesh, KeepsTheOrientationOfAnOpenMeshEitherWay) {
  // An open mesh has no inside: whichever way its faces point, repair keeps
  // it, even with a negative signed volume, and says nothing about it.
  const TriMesh cap = open_cap();
  const MeshReport r = check_mesh(cap);
  ASSERT_EQ(r.boundary_loops, 1u);
  ASSERT_EQ(r.inconsistent_edges, 0u);
  ASSERT_GT(r.signed_volume, 0.0);
  for (bool inward : {false, true}) {
    const TriMesh m = inward ? reversed(cap) : cap;
    EXPECT_TRUE(check_mesh(m).problems().empty()) << check_mesh(m).problems()[0];
    // An isolated vertex, so that repair has something to do.
    const RepairResult result = repair_mesh(with_vertex(m, {5, 5, 5}));
    EXPECT_EQ(result.notes, std::vector<std::string>{"removed 1 unused vertex"}) << "inward: " << inward;
    EXPECT_EQ(result.mesh.V, m.V);
    EXPECT_EQ(result.mesh.F, m.F) << "inward: " << inward;
  }
  EXPECT_LT(check_mesh(reversed(cap)).signed_volume, 0.0);
}

TEST(RepairMesh, TurnsExactlyTheOneFlippedFaceOfAnOpenMesh) {
  const TriMesh cap = open_cap();
  for (bool inward : {false, true}) {
    const TriMesh m = inward ? reversed(cap) : cap;
    // Face 0 is where CGAL starts; the other is in the middle of the cap.
    for (Eigen::Index flipped : {Eigen::Index(0), Eigen::Index(cap.F.rows() / 2)}) {
      TriMesh one = m;
      std::swap(one.F(flipped, 1), one.F(flipped, 2));
      ASSERT_GT(check_mesh(one).inconsistent_edges, 0u);
      const RepairResult result = repair_mesh(one);
      EXPECT_EQ(result.notes, std::vector<std::string>{"reversed 1 face to make the orientation consistent"})
          << flipped;
      EXPECT_EQ(result.mesh.V, m.V);
      EXPECT_TRUE(same_oriented_faces(result.mesh.F, m.F)) << "face " << flipped << " inward: " << inward;
    }
  }
}

TEST(RepairMesh, KeepsTheLargestComponent) {
  const TriMesh small = test::icosphere(1), big = translated(test::icosphere(3), {4, 0, 0});
  const RepairResult result = repair_mesh(test::join(small, big));
  EXPECT_EQ(result.notes, std::vector<std::string>{"kept the largest of 2 components (1280 of 1360 faces)"});
  EXPECT_EQ(result.mesh.V, big.V);
  EXPECT_EQ(result.mesh.F, big.F);
}

TEST(RepairMesh, TiesGoToTheLowestVertexIndex) {
  const TriMesh first = test::icosphere(2), second = translated(test::icosphere(2), {3, 0, 0});
  const RepairResult result = repair_mesh(test::join(first, second));
  EXPECT_EQ(result.mesh.V, first.V);
  EXPECT_EQ(result.mesh.F, first.F);
  const RepairResult swapped = repair_mesh(test::join(second, first));
  EXPECT_EQ(swapped.mesh.V, second.V);
}

TEST(RepairMesh, CutsAFinOff) {
  const TriMesh sphere = test::icosphere(2);
  TriMesh m = with_vertex(sphere, {0, 0, 3});
  m = with_face(m, {sphere.F(0, 0), sphere.F(0, 1), static_cast<int>(sphere.V.rows())});
  const RepairResult result = repair_mesh(m);
  expect_clean(result.mesh, "fin");
  EXPECT_TRUE(check_mesh(result.mesh).closed());
  EXPECT_EQ(result.mesh.F.rows(), sphere.F.rows());
  EXPECT_NEAR(check_mesh(result.mesh).area, check_mesh(sphere).area, 1e-12);
  EXPECT_TRUE(has_note(result, "split non-manifold"));
  EXPECT_TRUE(has_note(result, "kept the largest of 2 components"));
}

TEST(RepairMesh, SplitsTwoConesSharingTheirApex) {
  TriMesh lower = tetrahedron({0, 0, 0}, -1), upper = tetrahedron({0, 0, 0}, 1);
  TriMesh m = test::join(lower, upper);
  for (Eigen::Index f = lower.F.rows(); f < m.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (m.F(f, c) == 4) m.F(f, c) = 0;
  const RepairResult result = repair_mesh(m);
  expect_clean(result.mesh, "cones");
  EXPECT_TRUE(check_mesh(result.mesh).closed());
  EXPECT_EQ(result.mesh.F.rows(), 4);
  EXPECT_TRUE(has_note(result, "kept the largest of 2 components (4 of 8 faces)"));
}

TEST(RepairMesh, BowtieOfTwoTriangles) {
  const TriMesh m = make({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}}, {{0, 2, 1}, {0, 3, 4}});
  const RepairResult result = repair_mesh(m);
  expect_clean(result.mesh, "bowtie");
  EXPECT_EQ(result.mesh.F.rows(), 1);
}

TEST(RepairMesh, ThreeFacesOnAnEdge) {
  const TriMesh m =
      make({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const RepairResult result = repair_mesh(m);
  expect_clean(result.mesh, "three faces on an edge");
  // Nothing else holds the three together, so each is cut loose: three
  // one-face components, of which the first (lowest vertex) stays.
  EXPECT_EQ(result.mesh.F.rows(), 1);
  EXPECT_TRUE(has_note(result, "kept the largest of 3 components (1 of 3 faces)"));
}

TEST(RepairMesh, RemovesAZeroAreaCapKeepingTheMeshClosed) {
  const RepairResult result = repair_mesh(cube_with_cap());
  expect_clean(result.mesh, "cube with cap");
  const MeshReport r = check_mesh(result.mesh);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.degenerate_faces, 0u);
  EXPECT_NEAR(r.signed_volume, 1.0, 1e-12);
  EXPECT_NEAR(r.area, 6.0, 1e-12);
  EXPECT_TRUE(has_note(result, "zero-area face"));
}

TEST(RepairMesh, ManyProblemsAtOnce) {
  TriMesh m = test::join(test::icosphere(3), translated(test::icosphere(1), {5, 0, 0}));
  m = with_face(m, {1, 1, 2});                          // repeated corner
  m = with_face(m, {m.F(3, 0), m.F(3, 1), m.F(3, 2)});  // duplicate
  std::swap(m.F(10, 1), m.F(10, 2));                    // flipped
  m = with_vertex(m, {9, 9, 9});                        // isolated
  const RepairResult result = repair_mesh(m);
  expect_clean(result.mesh, "many problems");
  EXPECT_EQ(result.mesh.F.rows(), 1280);
  EXPECT_GE(result.notes.size(), 4u);
  // Deterministic, and a repaired mesh needs no more repair.
  const RepairResult again = repair_mesh(m);
  EXPECT_EQ(again.mesh.V, result.mesh.V);
  EXPECT_EQ(again.mesh.F, result.mesh.F);
  EXPECT_EQ(again.notes, result.notes);
  const RepairResult twice = repair_mesh(result.mesh);
  EXPECT_TRUE(twice.notes.empty());
  EXPECT_EQ(twice.mesh.F, result.mesh.F);
}

TEST(RepairMesh, Refusals) {
  EXPECT_THROW(repair_mesh(TriMesh{}), InvalidInput);
  TriMesh nan = test::icosphere(1);
  nan.V(2, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    repair_mesh(nan);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "mesh has 1 vertex with NaN or infinite coordinates");
  }
  const TriMesh messy = with_face(test::join(test::icosphere(1), translated(test::icosphere(1), {3, 0, 0})), {0, 0, 1});
  try {
    repair_mesh(messy, {true});
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "mesh has problems (strict): 2 connected components; 1 degenerate face");
  }
  EXPECT_NO_THROW(repair_mesh(messy, {false}));
}

// Found by the hostile-input suite: a tetrahedron of size 1e300 (infinite
// area) or 1e-300 (zero area) failed deep in resampling with a message about
// edge collapses; it is now refused up front, and `info` names the problem.
TEST(RepairMesh, RefusesMeshesTooLargeOrTooSmallForDoubleArithmetic) {
  for (const double scale : {1e300, 1e100, 1e-100, 1e-300}) {
    const TriMesh m = scaled(test::icosphere(1), scale);
    const MeshReport r = check_mesh(m);
    EXPECT_FALSE(r.size_in_range()) << scale;
    ASSERT_FALSE(r.problems().empty()) << scale;
    EXPECT_NE(r.problems().front().find("outside 1e-50 .. 1e+50"), std::string::npos) << r.problems().front();
    try {
      repair_mesh(m);
      ADD_FAILURE() << "no exception for scale " << scale;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind("mesh has size ", 0), 0u) << e.what();
    }
  }
  for (const double scale : {1e40, 1e-40}) {
    const TriMesh m = scaled(test::icosphere(1), scale);
    EXPECT_TRUE(check_mesh(m).problems().empty()) << scale;
    EXPECT_TRUE(repair_mesh(m).notes.empty()) << scale;
  }
}

// Found by the hostile-input suite: CGAL collapsed every face of a flat
// tetrahedron (four collinear corners) and repair returned an empty mesh.
TEST(RepairMesh, RefusesAMeshWhoseEveryFaceIsFlat) {
  TriMesh flat;
  flat.V.resize(4, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  flat.F.resize(4, 3);
  flat.F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  try {
    repair_mesh(flat);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "mesh has only zero-area faces");
  }
}

TEST(RepairMesh, CgalDemoMeshesComeOutClean) {
  LOAD_OR_SKIP(probe, "cgal/man.off");
  int repaired = 0;
  for (const char* name : {"boeing.off", "bones.off", "degtri_sliding.off", "tet-shuffled.off", "polygon_mesh.off",
                           "elephant-with-holes.off", "mask_cone.off", "quads_to_stitch.off", "tetrahedron.off",
                           "blobby_3cc.off", "mpi.off", "cow.off", "diplodocus.off"}) {
    TriMesh m;
    if (!load_off(data(std::string("cgal/") + name), m)) continue;
    const RepairResult result = repair_mesh(m);
    expect_clean(result.mesh, name);
    repaired += !result.notes.empty();
    EXPECT_TRUE(repair_mesh(result.mesh).notes.empty()) << name << " needs a second repair";
    if (check_mesh(m).closed()) {
      EXPECT_GT(check_mesh(result.mesh).signed_volume, 0.0) << name;
    }
  }
  // All but elephant-with-holes (open, but otherwise clean), mpi, cow and
  // diplodocus need a repair, as read by read_mesh.
  EXPECT_EQ(repaired, 9);
}

}  // namespace
}  // namespace isc
