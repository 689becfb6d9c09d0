#pragma once
// The plain triangle-mesh value that flows through the pipeline.

#include <Eigen/Core>
#include <cstddef>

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

}  // namespace isc
