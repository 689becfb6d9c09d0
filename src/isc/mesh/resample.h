#pragma once
// Resampling a mesh to a fixed vertex count (the report uses 2000 for every
// mesh, whatever its size).

#include <cstddef>

#include "isc/core/mesh.h"

namespace isc {

/// The most triangles one vertex of a mesh to resample may have. After each
/// collapse next to a vertex, CGAL's edge collapse re-evaluates every edge
/// of that vertex, each at a cost proportional to its valence, so one vertex
/// of valence d costs about d³; real meshes stay far below the limit
/// (timings and dataset figures beside the check in resample.cpp).
constexpr std::size_t kMaxResampleValence = 256;

/// Largest resampling target (why: beside the check in resample.cpp).
constexpr std::size_t kMaxResampleVertices = 1'000'000;

/// The most vertices subdivision may overshoot a target by, that is edges
/// the collapse must take back: about a minute's work. Subdividing the
/// 27,894 vertices of TOSCA cat0 towards 1,000,000 makes 1,783,088, and
/// the 783,088 collapses take 73 s (BENCHMARKS.md, "Scale"); 2562 towards
/// 1,000,000 would make 2,621,442, and collapse 1.6 million for minutes.
constexpr std::size_t kMaxUpsampleCollapses = 1'000'000;

struct ResampleOptions {
  /// Target vertex count: 0 keeps the mesh as it is, else 4..kMaxResampleVertices.
  std::size_t vertices = 2000;
};

/// Resamples `mesh` (a repaired, edge-manifold, oriented, single-component
/// mesh: see repair_mesh) to `options.vertices` vertices.
///
/// A mesh with more vertices is simplified with Garland–Heckbert edge
/// collapse under plane quadrics (plus a small edge-length term, so that
/// flat regions are thinned evenly): large meshes first by a quick pass of
/// the same algorithm down to 1.5 times the target, then by CGAL's edge
/// collapse (Surface_mesh_simplification) to the exact count. Placements
/// that would turn a face over, create a vertex of valence above 16 or a
/// triangle worse than both quality 0.05 and the worst one around are
/// refused. A mesh with fewer vertices is first subdivided at edge midpoints
/// (the surface and triangle shapes stay exactly the same) until it has more
/// than the target, then simplified. The result has the requested count
/// (exactly, in practice; within 1% is accepted), stays one component of
/// the same genus, is closed when the input is closed and keeps its
/// orientation. Both steps work in the mesh's own frame (its bounding box
/// centred on the origin, its size divided by a power of two), the result
/// put back in the input's: a copy moved exactly (its coordinates need no
/// rounding) gives the same faces and its vertices moved, within the
/// rounding of the move back; one scaled by a power of two the same bits
/// scaled. Unused input vertices are dropped. Surviving vertices keep
/// their input order, vertices made by subdivision come after them; the
/// whole is deterministic.
///
/// Throws InvalidInput for a target below 4 or above kMaxResampleVertices,
/// a target that subdivision would overshoot by more than
/// kMaxUpsampleCollapses,
/// a mesh require_pipeline_mesh() refuses with unused vertices allowed (no
/// faces, an index out of range, non-finite coordinates; its messages, with
/// "resample: "), one that is not an oriented manifold, or one with a vertex
/// in more than kMaxResampleValence triangles; SolverError if the count
/// cannot be reached within 1%.
TriMesh resample(const TriMesh& mesh, const ResampleOptions& options = {});

}  // namespace isc
