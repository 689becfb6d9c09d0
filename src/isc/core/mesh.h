#pragma once
// The plain triangle-mesh value that flows through the pipeline.

#include <Eigen/Core>
#include <cstddef>
#include <string>

namespace isc {

/// #V by 3 vertex positions, one vertex per row (x, y, z).
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3>;
/// #F by 3 vertex indices into Vertices, one triangle per row,
/// counter-clockwise seen from outside (outward normals).
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3>;

/// An indexed triangle mesh. Nothing here guarantees it is manifold or clean:
/// see mesh_check.h for what is checked and repaired.
struct TriMesh {
  Vertices V;
  Faces F;

  std::size_t num_vertices() const { return static_cast<std::size_t>(V.rows()); }
  std::size_t num_faces() const { return static_cast<std::size_t>(F.rows()); }
};

/// Sum of the triangle areas (mesh units squared). Faces must index valid
/// vertices.
double surface_area(const TriMesh& mesh);

/// Where the descriptor, which works in absolute coordinates, puts the
/// mesh's origin (resampling uses a frame of its own, centred and scaled:
/// resample.cpp): the middle of the bounding box of
/// `points` (finite), rounded to a multiple of g = 16 · 2^e, 2^e the power
/// of two just above the box's largest extent. So a mesh within 8 extents
/// of the origin, as scanned and normalized meshes are, is not moved at
/// all (the vector is exactly 0, and results do not change by a bit),
/// while one moved far away (by 1e9, say) is brought back within 8
/// extents of it, by a subtraction that is exact, instead of drowning its
/// edge vectors in round-off. Zero for no points or a
/// single point.
Eigen::RowVector3d working_origin(const Vertices& points);

/// Whether require_pipeline_mesh() refuses vertices that no face uses.
enum class UnusedVertices {
  Refuse,  ///< every vertex must be a corner of some face
  Allow,   ///< for stages that drop unused vertices themselves (resample)
};

/// The precondition every mesh-consuming stage shares (laplacian, geodesic,
/// resample, polar chart). Throws InvalidInput, the message starting with
/// "<stage>: ", for the first of these that fails, checked in this order:
///   1. at least one face: "the mesh has no faces";
///   2. every face index in [0, #V), faces and corners in order:
///      "face <f> has index <i> out of range (<#V> vertices)";
///   3. every coordinate finite:
///      "the mesh has <n> vertex|vertices with NaN or infinite coordinates";
///   4. unless `unused` is Allow, every vertex a corner of some face:
///      "vertex <i> is used by no face (see repair_mesh)", or with several,
///      "vertex <i> and <n> other vertex|vertices are used by no face (see
///      repair_mesh)", <i> the lowest unused one.
/// A mesh that repair_mesh() returns always passes. What only one stage
/// needs (manifoldness, orientation, connectivity, non-degenerate or not too
/// thin triangles) is checked by that stage. Linear in #V + #F.
void require_pipeline_mesh(const TriMesh& mesh, const std::string& stage,
                           UnusedVertices unused = UnusedVertices::Refuse);

}  // namespace isc
