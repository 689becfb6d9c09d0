// require_pipeline_mesh: what every mesh-consuming stage refuses, in which
// order, with which message.

#include "isc/core/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace isc {
namespace {

/// The message require_pipeline_mesh throws for `mesh`, or "" if it accepts it.
std::string refusal(const TriMesh& mesh, const std::string& stage = "stage",
                    UnusedVertices unused = UnusedVertices::Refuse) {
  try {
    require_pipeline_mesh(mesh, stage, unused);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(WorkingOrigin, IsZeroNearTheOriginAndAGridPointFarFromIt) {
  Vertices unit(2, 3);
  unit << 0, 0, 0, 1, 1, 1;  // extent 1 < 2^1: grid 2^5 = 32
  EXPECT_TRUE(working_origin(unit).isZero());
  Vertices within = unit;
  within.col(2).array() += 15.0;  // centre 15.5: still within half a grid of 0
  EXPECT_TRUE(working_origin(within).isZero());
  Vertices far = unit;
  far.col(0).array() += 1e9;
  far.col(1).array() -= 3e7;
  far.col(2).array() += 17.0;
  const Eigen::RowVector3d origin = working_origin(far);
  EXPECT_EQ(origin, Eigen::RowVector3d(1e9, -3e7 + 0.0, 32.0));  // 1e9 and 3e7 are multiples of 32
  // The shift is exact and leaves the mesh within 8 extents of the origin.
  Vertices back = far;
  back.rowwise() -= origin;
  EXPECT_LE(back.cwiseAbs().maxCoeff(), 16.0);
  EXPECT_EQ(back(1, 0), 1.0);
  // Nothing to place: zero.
  EXPECT_TRUE(working_origin(Vertices(0, 3)).isZero());
  EXPECT_TRUE(working_origin(far.topRows(1)).isZero());
}

TEST(RequirePipelineMesh, AcceptsACleanMesh) {
  EXPECT_EQ(refusal(test::tetrahedron()), "");
  EXPECT_EQ(refusal(test::tetrahedron(), "stage", UnusedVertices::Allow), "");
}

TEST(RequirePipelineMesh, RefusesAMeshWithoutFaces) {
  EXPECT_EQ(refusal(TriMesh{}, "laplacian"), "laplacian: the mesh has no faces");
  TriMesh points = test::tetrahedron();
  points.F.resize(0, 3);
  EXPECT_EQ(refusal(points, "geodesic"), "geodesic: the mesh has no faces");
  EXPECT_EQ(refusal(points, "resample", UnusedVertices::Allow), "resample: the mesh has no faces");
}

TEST(RequirePipelineMesh, RefusesTheFirstIndexOutOfRange) {
  TriMesh m = test::tetrahedron();
  m.F(2, 1) = 4;
  m.F(3, 0) = -1;
  EXPECT_EQ(refusal(m, "laplacian"), "laplacian: face 2 has index 4 out of range (4 vertices)");
  m.F(2, 1) = 3;
  EXPECT_EQ(refusal(m, "polar chart"), "polar chart: face 3 has index -1 out of range (4 vertices)");
  TriMesh no_vertices = test::tetrahedron();
  no_vertices.V.resize(0, 3);
  EXPECT_EQ(refusal(no_vertices, "stage", UnusedVertices::Allow),
            "stage: face 0 has index 0 out of range (0 vertices)");
}

TEST(RequirePipelineMesh, RefusesNonFiniteCoordinates) {
  TriMesh m = test::tetrahedron();
  m.V(2, 1) = std::nan("");
  EXPECT_EQ(refusal(m, "geodesic"), "geodesic: the mesh has 1 vertex with NaN or infinite coordinates");
  m.V(0, 0) = std::numeric_limits<double>::infinity();
  m.V(0, 2) = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(m, "resample", UnusedVertices::Allow),
            "resample: the mesh has 2 vertices with NaN or infinite coordinates");
}

TEST(RequirePipelineMesh, RefusesUnusedVerticesUnlessAllowed) {
  TriMesh m = test::tetrahedron();
  m.V.conservativeResize(7, 3);
  m.V.bottomRows(3).setConstant(3.0);
  TriMesh one = m;
  one.V.conservativeResize(5, 3);
  EXPECT_EQ(refusal(one, "laplacian"), "laplacian: vertex 4 is used by no face (see repair_mesh)");
  TriMesh two = m;
  two.V.conservativeResize(6, 3);
  EXPECT_EQ(refusal(two, "geodesic"), "geodesic: vertex 4 and 1 other vertex are used by no face (see repair_mesh)");
  EXPECT_EQ(refusal(m, "geodesic"), "geodesic: vertex 4 and 2 other vertices are used by no face (see repair_mesh)");
  // The lowest unused vertex is named, wherever it is.
  TriMesh first = m;
  first.F = first.F.array() + 3;  // vertices 0..2 unused, 3..6 used
  EXPECT_EQ(refusal(first, "stage"), "stage: vertex 0 and 2 other vertices are used by no face (see repair_mesh)");
  EXPECT_EQ(refusal(m, "resample", UnusedVertices::Allow), "");
}

TEST(RequirePipelineMesh, ChecksInOrderFacesIndicesFinitenessUse) {
  TriMesh m = test::tetrahedron();
  m.V.conservativeResize(5, 3);
  m.V.row(4).setConstant(std::nan(""));  // unused and not finite: finiteness first
  EXPECT_EQ(refusal(m), "stage: the mesh has 1 vertex with NaN or infinite coordinates");
  m.F(0, 0) = 9;  // and an index out of range: that first
  EXPECT_EQ(refusal(m), "stage: face 0 has index 9 out of range (5 vertices)");
  m.F.resize(0, 3);  // and no faces: that first
  EXPECT_EQ(refusal(m), "stage: the mesh has no faces");
}

}  // namespace
}  // namespace isc
