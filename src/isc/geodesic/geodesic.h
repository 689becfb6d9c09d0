#pragma once
// Geodesic distances on a triangle mesh, from one source vertex at a time,
// with CGAL: the heat method (Crane et al. 2013) or exact polyhedral
// shortest paths (Surface_mesh_shortest_path).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "isc/core/enum_table.h"
#include "isc/core/mesh.h"

namespace isc {

enum class GeodesicMethod {
  /// CGAL Heat_method_3 in Intrinsic_Delaunay mode: one factorization at
  /// construction, two sparse solves per source. Approximate (a few percent).
  Heat,
  /// CGAL Surface_mesh_shortest_path: exact distances along the surface;
  /// much slower per source.
  Exact,
};
template <>
struct EnumTable<GeodesicMethod> {
  static constexpr const char* what = "geodesic method";
  static constexpr EnumEntry<GeodesicMethod> entries[] = {
      {GeodesicMethod::Heat, "heat", "CGAL heat method"},
      {GeodesicMethod::Exact, "exact", "CGAL exact geodesics"},
  };
};

/// Smallest triangle angle (radians) GeodesicSolver accepts. Both CGAL
/// solvers work from double-precision edge lengths: the heat method's
/// intrinsic Delaunay flips recompute lengths by the law of cosines, whose
/// relative error grows as 1e-16 / angle², and its flip loop has no
/// iteration cap. On thinner triangles the solvers loop forever, fail or
/// crash; real meshes are far above the limit (thresholds and dataset
/// figures beside check_angles in geodesic.cpp).
constexpr double kMinGeodesicAngle = 5e-7;

/// The most exact-geodesic work (GeodesicSolver::work) one farthest-point
/// sampling may take, under a minute on one core (about a million a
/// second). 500 samples with the default charts (fields kept within 0.3
/// √area) take 5.8 million on the CGAL man resampled to 2000 vertices, 3.1
/// to 29.6 million (median 11.8) on 40 SHREC 2007 meshes, and, refused, some
/// 140 million on a cone resampled to 2000 vertices, whose flat sides keep
/// every window of CGAL's algorithm alive.
constexpr std::uint64_t kMaxExactWork = 50'000'000;

/// Distance fields over one fixed mesh. Build once, query many sources: the
/// heat method's factorization is made at construction and reused for every
/// source (two sparse solves per query); an exact query costs far more
/// (timings: BENCHMARKS.md, "Geodesics").
///
/// Vertex i of the mesh is vertex i of every distance field.
///
/// Thread safety: distances() is const and may be called from several
/// threads on one solver, but CGAL's solvers keep per-query state, so calls
/// on one solver are serialized by an internal mutex. For parallel queries
/// build one solver per thread. A moved-from solver may only be assigned to
/// or destroyed.
class GeodesicSolver {
 public:
  /// Requires a repaired mesh (see repair_mesh): what require_pipeline_mesh()
  /// checks (at least one face, face indices in range, finite coordinates,
  /// no unused vertices; its messages, with "geodesic: "), then no degenerate
  /// faces (a repeated corner or three exactly collinear corners),
  /// edge-manifold and consistently oriented, manifold vertices, one
  /// connected component, every triangle angle at least kMinGeodesicAngle.
  /// Boundaries are allowed. Throws InvalidInput naming the first offending
  /// face or vertex otherwise (for thin triangles: how many, and the worst),
  /// SolverError if CGAL fails to set up (e.g. the factorization fails).
  explicit GeodesicSolver(const TriMesh& mesh, GeodesicMethod method = GeodesicMethod::Heat);
  ~GeodesicSolver();
  GeodesicSolver(GeodesicSolver&&) noexcept;
  GeodesicSolver& operator=(GeodesicSolver&&) noexcept;

  /// #V distances (mesh units) from vertex `source`: exactly 0 at the
  /// source, finite and non-negative everywhere. Heat values are clamped to
  /// >= 0 and the source set to 0 (a guard: CGAL 5.5 already returns
  /// |phi(v) - phi(source)|). Deterministic: the same source gives the same
  /// bits every time. Throws InvalidInput for a source out of range,
  /// SolverError if CGAL fails or returns a non-finite value.
  Eigen::VectorXd distances(int source) const;

  /// The same field where it is at most `horizon` (mesh units, >= 0;
  /// +infinity: distances(source)); farther vertices may get +infinity.
  /// The heat method ignores the horizon and returns the whole field. The
  /// exact method computes it on a part of the mesh shown to hold every
  /// shortest path of length <= horizon (the faces near the source by the
  /// heat method, checked along the part's border; else those whose corners
  /// are all within Euclidean distance horizon + the longest edge) and gives
  /// +infinity beyond the horizon: the same distances, at a fraction of the
  /// cost when the horizon is small against the shape. Throws as
  /// distances(), and InvalidInput for a negative or NaN horizon.
  Eigen::VectorXd distances(int source, double horizon) const;

  std::size_t num_vertices() const;
  GeodesicMethod method() const;
  /// Work of the exact queries so far: the triangles CGAL unfolded, one per
  /// node of its cone trees (0 for the heat method). It depends on the mesh
  /// and the sources alone; about a million take a second on one core
  /// (BENCHMARKS.md, "Geodesics").
  std::uint64_t work() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isc
