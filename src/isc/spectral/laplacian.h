#pragma once
// The Laplace–Beltrami operators of the ISC-HKS report, as a stiffness
// matrix W and a diagonal mass M: the spectrum solves W φ = λ M φ.
//
// Sign convention: W is symmetric positive semi-definite (W = −Δ), so
// eigenvalues are ≥ 0 and the constant vector is in its null space for the
// graph and cotangent operators. M is diagonal and positive.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

#include "isc/core/enum_table.h"
#include "isc/core/mesh.h"

namespace isc {

enum class LaplacianKind {
  /// Kirchhoff graph Laplacian L = D − A (A: vertex adjacency, 0/1), M = I.
  Graph,
  /// Normalized graph Laplacian I − D^−1/2 A D^−1/2, M = I. Its null space is
  /// D^1/2·1, not the constant vector.
  Normalized,
  /// Cotangent weights W_ij = −(cot α_ij + cot β_ij)/2, W_ii = −Σ_j W_ij, with
  /// Meyer et al.'s mixed Voronoi area as M (their rule for obtuse
  /// triangles). The report's operator, exactly; on meshes with very skinny
  /// or obtuse triangles W may be indefinite (a negative eigenvalue).
  Cotan,
  /// The same cotangent formula on the intrinsic Delaunay triangulation of
  /// the mesh (edge flips until every edge is locally Delaunay), which makes
  /// every weight non-negative and W positive semi-definite on any mesh. M is
  /// the mixed Voronoi area of the intrinsic triangulation (the same surface
  /// area). The robust default.
  IntrinsicCotan,
};
template <>
struct EnumTable<LaplacianKind> {
  static constexpr const char* what = "Laplacian";
  static constexpr EnumEntry<LaplacianKind> entries[] = {
      {LaplacianKind::Graph, "graph", "D - A"},
      {LaplacianKind::Normalized, "normalized", "I - D^-1/2 A D^-1/2"},
      {LaplacianKind::Cotan, "cotan", "cotangent weights, Meyer's mixed Voronoi mass"},
      {LaplacianKind::IntrinsicCotan, "idt",
       "cotan on the intrinsic Delaunay triangulation: robust on skinny triangles"},
  };
};

struct Laplacian {
  LaplacianKind kind = LaplacianKind::Cotan;
  Eigen::SparseMatrix<double> W;  ///< #V by #V stiffness, symmetric
  Eigen::VectorXd M;              ///< #V diagonal mass (ones for the graph operators)
};

/// Builds the operator. Requires a triangle mesh whose faces are not
/// degenerate (see repair_mesh); throws InvalidInput ("laplacian: ...") for
/// a mesh require_pipeline_mesh() refuses (no faces, an index out of range,
/// non-finite coordinates, a vertex used by no face: its row would be
/// empty), for a zero-area face (cotangent operators), and for a mesh that
/// is not edge-manifold and consistently oriented (IntrinsicCotan, "laplacian
/// idt: ...").
Laplacian laplacian(const TriMesh& mesh, LaplacianKind kind);

/// Meyer et al.'s mixed Voronoi area per vertex (sums to the surface area).
/// Throws InvalidInput as laplacian() does for the Cotan kind.
Eigen::VectorXd mixed_voronoi_area(const TriMesh& mesh);

}  // namespace isc
