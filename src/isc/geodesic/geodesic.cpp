#include "isc/geodesic/geodesic.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = SurfaceMesh::Vertex_index;
using HeatSolver =
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<SurfaceMesh, CGAL::Heat_method_3::Intrinsic_Delaunay>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, SurfaceMesh>>;

std::string face_text(const TriMesh& mesh, Eigen::Index f) {
  return "face " + std::to_string(f) + " (" + std::to_string(mesh.F(f, 0)) + ", " + std::to_string(mesh.F(f, 1)) +
         ", " + std::to_string(mesh.F(f, 2)) + ")";
}

// Vertices that share a face, merged; returns the number of components.
std::size_t count_components(const TriMesh& mesh) {
  std::vector<int> parent(mesh.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::size_t components = mesh.num_vertices();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 1; c < 3; ++c) {
      const int a = find(mesh.F(f, 0)), b = find(mesh.F(f, c));
      if (a != b) {
        parent[std::max(a, b)] = std::min(a, b);
        --components;
      }
    }
  return components;
}

/// CGAL's messages span several lines ("CGAL ERROR: ...", "File: ...",
/// "Line: ...", "Explanation: ..."); ours are one line.
std::string one_line(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '\n' || ch == '\r') {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      if (!out.empty() && out.back() != ';') out += ";";
      out += ' ';
    } else {
      out += ch;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

/// Smallest interior angle (radians) of the triangle a, b, c, each corner's
/// angle taken as atan2(|u x v|, u . v), accurate for any shape.
double smallest_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  return std::min({angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c)});
}

/// Refuses a mesh with triangles too thin for double precision, see
/// kMinGeodesicAngle in geodesic.h.
///
/// Where the limit comes from, measured on stretched spheres and needle
/// tetrahedra (smallest angle θ): the heat method flips forever for
/// θ <= 5e-9 (or fails a CGAL assertion near 1e-9), exact shortest paths
/// find "no path" for θ <= 2.1e-7 and crash (SIGSEGV) for θ <= 1e-16; both
/// work at θ >= 3.5e-7. Real meshes are far above the limit: the smallest
/// angle over the SHREC 2007 and TOSCA dev sets is 2.9e-4 rad, as given and
/// after resampling to 2000 vertices (next: 3.2e-3).
void check_angles(const TriMesh& mesh) {
  std::size_t thin = 0;
  double worst = kMinGeodesicAngle;
  Eigen::Index worst_face = -1;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const double angle = smallest_angle(mesh.V.row(mesh.F(f, 0)).transpose(), mesh.V.row(mesh.F(f, 1)).transpose(),
                                        mesh.V.row(mesh.F(f, 2)).transpose());
    if (!(angle >= kMinGeodesicAngle)) {
      ++thin;
      if (!(angle >= worst)) {
        worst = angle;
        worst_face = f;
      }
    }
  }
  if (thin == 0) return;
  char text[200];
  std::snprintf(text, sizeof text, "smallest angle %.3g rad, at %s); geodesics need every angle >= %g rad", worst,
                worst_face >= 0 ? face_text(mesh, worst_face).c_str() : "?", kMinGeodesicAngle);
  throw InvalidInput("geodesic: " + std::to_string(thin) + " nearly degenerate " +
                     (thin == 1 ? "triangle" : "triangles") + " (" + text +
                     ", below which double-precision edge lengths no longer fix a triangle's shape");
}

// Builds the CGAL mesh with vertex i of `mesh` as Vertex_index(i), checking
// everything both CGAL algorithms silently assume (in Release builds CGAL's
// own preconditions are compiled out, so a bad mesh would give garbage).
SurfaceMesh to_surface_mesh(const TriMesh& mesh) {
  require_pipeline_mesh(mesh, "geodesic");  // faces, indices in range, finite, no unused vertex
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();

  SurfaceMesh out;
  out.reserve(static_cast<SurfaceMesh::size_type>(nv), static_cast<SurfaceMesh::size_type>(3 * nf / 2 + 3),
              static_cast<SurfaceMesh::size_type>(nf));
  for (Eigen::Index i = 0; i < nv; ++i) out.add_vertex(Point(mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2)));

  std::vector<int> uses(static_cast<std::size_t>(nv), 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    VertexIndex corner[3];
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      corner[c] = VertexIndex(static_cast<SurfaceMesh::size_type>(v));
      ++uses[static_cast<std::size_t>(v)];
    }
    if (corner[0] == corner[1] || corner[1] == corner[2] || corner[2] == corner[0] ||
        CGAL::collinear(out.point(corner[0]), out.point(corner[1]), out.point(corner[2])))
      throw InvalidInput("geodesic: " + face_text(mesh, f) + " is degenerate (see repair_mesh)");
    // add_face refuses a face whose edge already has a face on that side:
    // a third face on an edge, an inconsistently oriented or duplicate face.
    if (out.add_face(corner[0], corner[1], corner[2]) == SurfaceMesh::null_face())
      throw InvalidInput("geodesic: " + face_text(mesh, f) +
                         " makes the mesh non-manifold or inconsistently oriented (see repair_mesh)");
  }
  for (Eigen::Index i = 0; i < nv; ++i) {
    // One umbrella: the halfedge cycle around the vertex meets every face
    // using it and at most one border (PMP::is_non_manifold_vertex tests the
    // same but is linear per vertex).
    std::size_t faces = 0, borders = 0;
    for (auto h : CGAL::halfedges_around_target(VertexIndex(static_cast<SurfaceMesh::size_type>(i)), out))
      ++(out.is_border(h) ? borders : faces);
    if (borders > 1 || faces != static_cast<std::size_t>(uses[static_cast<std::size_t>(i)]))
      throw InvalidInput("geodesic: vertex " + std::to_string(i) + " is non-manifold (see repair_mesh)");
  }
  if (const std::size_t components = count_components(mesh); components != 1)
    throw InvalidInput("geodesic: the mesh has " + std::to_string(components) +
                       " connected components, expected 1 (see repair_mesh)");
  if (!CGAL::is_valid_polygon_mesh(out)) throw InvalidInput("geodesic: the mesh is not a valid polygon mesh");
  check_angles(mesh);
  return out;
}

}  // namespace

// CGAL's query APIs are not const (both keep the current source set and
// per-query work buffers), so distances() locks `mutex`: a solver may be
// shared across threads, but its queries then run one at a time. For
// parallel queries build one solver per thread.
//
// Lives on the heap and never moves: both CGAL solvers keep references to
// `mesh` (and the heat solver to its own intrinsic triangulation).
struct GeodesicSolver::Impl {
  GeodesicMethod method;
  SurfaceMesh mesh;
  std::mutex mutex;
  std::unique_ptr<HeatSolver> heat;
  std::unique_ptr<ShortestPath> exact;
  SurfaceMesh::Property_map<VertexIndex, double> field;  // heat output, reused across queries

  Impl(const TriMesh& input, GeodesicMethod m) : method(m), mesh(to_surface_mesh(input)) {
    try {
      if (method == GeodesicMethod::Heat) {
        // Builds the intrinsic Delaunay triangulation and factors both
        // systems (heat flow and Poisson) once; queries only back-substitute.
        field = mesh.add_property_map<VertexIndex, double>("v:isc_geodesic_distance", 0.0).first;
        heat = std::make_unique<HeatSolver>(mesh);
      } else {
        exact = std::make_unique<ShortestPath>(mesh);
      }
    } catch (const CGAL::Failure_exception& e) {
      throw SolverError(std::string("geodesic: ") + to_string(method) + " solver setup failed: " + one_line(e.what()));
    }
  }

  Eigen::VectorXd heat_distances(VertexIndex source) {
    heat->clear_sources();
    heat->add_source(source);
    heat->estimate_geodesic_distances(field);
    Eigen::VectorXd d(static_cast<Eigen::Index>(mesh.number_of_vertices()));
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      const double x = field[VertexIndex(static_cast<SurfaceMesh::size_type>(i))];
      if (!std::isfinite(x)) throw SolverError("geodesic: heat method gave a non-finite distance");
      // CGAL 5.5 already returns |phi(v) - phi(source)|, so this clamp is a
      // guard: the recovered phi is only defined up to a constant and noisy
      // near the source, and callers rely on d >= 0 with d(source) == 0.
      d[i] = std::max(x, 0.0);
    }
    d[static_cast<Eigen::Index>(source)] = 0.0;
    return d;
  }

  Eigen::VectorXd exact_distances(VertexIndex source) {
    exact->remove_all_source_points();
    exact->add_source_point(source);
    exact->build_sequence_tree();
    Eigen::VectorXd d(static_cast<Eigen::Index>(mesh.number_of_vertices()));
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      const double x = CGAL::to_double(
          exact->shortest_distance_to_source_points(VertexIndex(static_cast<SurfaceMesh::size_type>(i))).first);
      // Negative means unreachable, impossible on the validated connected mesh.
      if (!(x >= 0.0) || !std::isfinite(x))
        throw SolverError("geodesic: exact shortest path found no path to vertex " + std::to_string(i));
      d[i] = x;
    }
    d[static_cast<Eigen::Index>(source)] = 0.0;
    return d;
  }
};

GeodesicSolver::GeodesicSolver(const TriMesh& mesh, GeodesicMethod method)
    : impl_(std::make_unique<Impl>(mesh, method)) {}
GeodesicSolver::~GeodesicSolver() = default;
GeodesicSolver::GeodesicSolver(GeodesicSolver&&) noexcept = default;
GeodesicSolver& GeodesicSolver::operator=(GeodesicSolver&&) noexcept = default;

Eigen::VectorXd GeodesicSolver::distances(int source) const {
  const std::size_t n = num_vertices();
  if (source < 0 || static_cast<std::size_t>(source) >= n)
    throw InvalidInput("geodesic: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(n) +
                       ")");
  const VertexIndex s(static_cast<SurfaceMesh::size_type>(source));
  std::lock_guard<std::mutex> lock(impl_->mutex);
  try {
    return impl_->method == GeodesicMethod::Heat ? impl_->heat_distances(s) : impl_->exact_distances(s);
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("geodesic: ") + to_string(impl_->method) + " solver failed: " + one_line(e.what()));
  }
}

std::size_t GeodesicSolver::num_vertices() const { return impl_->mesh.number_of_vertices(); }

GeodesicMethod GeodesicSolver::method() const { return impl_->method; }

}  // namespace isc
