#pragma once
// Checking a mesh for the problems real files have, and repairing it into the
// form the pipeline needs: one edge-manifold, consistently oriented component
// without degenerate faces, duplicate or unused vertices.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "isc/core/mesh.h"

namespace isc {

/// What check_mesh() finds. Counts are of the mesh as given.
///
/// Rules, so that check_mesh() and repair_mesh() agree on what a problem is:
/// - A face is *proper* if its three indices differ. Edge and fan topology
///   (boundary, non-manifold, orientation) is computed over proper faces only.
/// - Degenerate: a repeated index, or three exactly collinear corners (an
///   exact predicate on the double coordinates, i.e. area exactly 0 — no
///   tolerance, so a thin but valid sliver is not degenerate). The area test
///   is skipped for faces with a non-finite corner.
/// - Duplicate faces: proper faces with the same vertex set as an earlier
///   face, in either orientation.
/// - Duplicate vertices: used vertices at exactly (==) the position of a
///   lower-numbered one they can be merged with: both have a boundary edge
///   to neighbours at a common position, so merging closes a crack, or they
///   share an edge of zero length (transitively over such pairs). Copies
///   that merely touch (a pinch) are not duplicates: merging them would make
///   a non-manifold vertex or edge. An unused copy is an isolated vertex.
/// - A vertex on a non-manifold edge is not by that alone a non-manifold
///   vertex: non_manifold_vertices counts only vertices with several fans.
/// - Boundary loops: at each vertex the boundary edges of one fan are
///   chained together; the chains, joined over all vertices, are the loops,
///   i.e. the loops of the surface with each non-manifold vertex split fan by
///   fan (a bowtie of two triangles has two).
struct MeshReport {
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t components = 0;             ///< connected components of faces (sharing an edge or vertex)
  std::size_t boundary_edges = 0;         ///< edges with exactly one face
  std::size_t boundary_loops = 0;         ///< closed chains of boundary edges
  std::size_t non_manifold_edges = 0;     ///< edges with more than two faces
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces form more than one fan
  std::size_t inconsistent_edges = 0;     ///< interior edges whose two faces traverse it the same way
  std::size_t degenerate_faces = 0;       ///< a repeated corner, or zero area
  std::size_t duplicate_faces = 0;        ///< same three vertices as an earlier face
  std::size_t duplicate_vertices = 0;     ///< same position as an earlier vertex, mergeable (see above)
  std::size_t isolated_vertices = 0;      ///< used by no face
  std::size_t nonfinite_vertices = 0;     ///< a NaN or infinite coordinate
  double area = 0.0;                      ///< total area of the faces (finite ones)
  /// Signed volume enclosed by the (finite, proper) faces. Meaningful for a
  /// closed, consistently oriented mesh: negative when its faces point inward.
  double signed_volume = 0.0;
  Eigen::Vector3d bbox_min = Eigen::Vector3d::Zero();  ///< of the finite vertices
  Eigen::Vector3d bbox_max = Eigen::Vector3d::Zero();

  bool closed() const { return boundary_edges == 0; }
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  /// Diagonal of the bounding box (of the finite vertices).
  double size() const { return (bbox_max - bbox_min).norm(); }
  /// Whether size() is within [kMinSize, kMaxSize]: resampling's quadrics
  /// grow as size^4 and the mass matrix as size^2, so beyond these bounds
  /// double arithmetic overflows or underflows (a mesh of size 1e100 or
  /// 1e-100 gives infinite or zero areas). Meshes without faces or with
  /// non-finite coordinates are not judged by size.
  bool size_in_range() const {
    return faces == 0 || nonfinite_vertices > 0 || (size() >= kMinSize && size() <= kMaxSize);
  }
  static constexpr double kMinSize = 1e-50, kMaxSize = 1e50;
  /// One line per kind of problem found, e.g. "3 non-manifold edges"; empty
  /// for a clean, single-component mesh. Problems are what repair_mesh()
  /// would change or the pipeline cannot use: no faces, non-finite
  /// coordinates, a size out of range (see size_in_range()), several components, non-manifold edges or vertices,
  /// inconsistent orientation, a closed mesh whose faces point inward,
  /// degenerate or duplicate faces, duplicate or isolated vertices. A
  /// boundary is not a problem (open meshes are allowed).
  std::vector<std::string> problems() const;
  /// The problems() line for a size out of range.
  std::string size_problem() const;
};

/// Checks a mesh; fast (linear apart from sorting the vertex positions) and
/// deterministic. Throws InvalidInput if a face index is out of range (the
/// report cannot describe such a mesh).
MeshReport check_mesh(const TriMesh& mesh);

struct RepairOptions {
  /// Refuse (throw InvalidInput) on any problem check_mesh() reports instead
  /// of repairing it. Default false: repair and say what was done.
  bool strict = false;
};

struct RepairResult {
  TriMesh mesh;
  /// One line per repair made, e.g. "kept the largest of 3 components
  /// (9408 of 9500 faces)", for the caller to print on stderr.
  std::vector<std::string> notes;
};

/// Repairs a mesh for the pipeline. Always throws InvalidInput for a mesh
/// with no faces, with non-finite coordinates or with a size out of range
/// (MeshReport::size_in_range); with options.strict, throws
/// InvalidInput "mesh has problems (strict): <problems joined by '; '>" for
/// any problem. Otherwise, in this order, each step adding a note when it
/// changes something:
/// 1. merges duplicate vertices onto the lowest index (see MeshReport for
///    which copies count as duplicates);
/// 2. removes faces with a repeated corner, and duplicate faces (keeping the
///    first), then the vertices no face uses;
/// 3. makes orientation consistent and splits non-manifold vertices and edges
///    (CGAL's orient_polygon_soup, which duplicates vertices there); where
///    faces disagreed, the orientation most of them had wins;
/// 4. keeps the largest connected component (most faces; ties go to the one
///    with the lowest vertex index);
/// 5. removes zero-area faces by collapsing or flipping edges (CGAL), so a
///    closed mesh stays closed; any CGAL cannot remove are cut out;
/// 6. if the result is closed with a negative signed volume, reverses every
///    face so that the normals point outward (open meshes keep theirs).
/// Vertex order follows the input's where vertices survive (copies made in
/// step 3 come last). A mesh without problems comes back unchanged with no
/// notes, and check_mesh() of a result reports no problems, so repairing
/// twice changes nothing. Where the surface touches itself within one
/// component (a pinch), the split copies keep their common position.
/// Deterministic.
RepairResult repair_mesh(const TriMesh& mesh, const RepairOptions& options = {});

}  // namespace isc
