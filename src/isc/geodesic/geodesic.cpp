#include "isc/geodesic/geodesic.h"

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/exceptions.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = SurfaceMesh::Vertex_index;

/// The matrix type of CGAL's heat method, which also holds its right-hand
/// sides: the source's unit vector and the divergence, n × 1, rebuilt at
/// every query coefficient by coefficient. CGAL's Eigen_sparse_matrix
/// collects those as triplets, assembles them into a sparse column, and the
/// solver copies that column back into a dense one. This one keeps an n × 1
/// matrix as a dense column from the start; n × n ones are CGAL's.
///
/// The values are the same bits: coefficients are summed in the order they
/// come, as setFromTriplets sums repeated ones, and the solve reads the same
/// dense column.
class HeatMatrix : public CGAL::Eigen_sparse_matrix<double> {
 public:
  using Base = CGAL::Eigen_sparse_matrix<double>;
  HeatMatrix() = default;
  HeatMatrix(int rows, int cols)
      : Base(rows, cols), column_(cols == 1 ? Eigen::VectorXd::Zero(rows) : Eigen::VectorXd()), dense_(cols == 1) {}
  HeatMatrix(const Base& matrix) : Base(matrix) {}  // NOLINT: CGAL's operators return the base type
  void set_coef(std::size_t i, std::size_t j, double value, bool new_coef = false) {
    if (dense_)
      column_[static_cast<Eigen::Index>(i)] = value;
    else
      Base::set_coef(i, j, value, new_coef);
  }
  void add_coef(std::size_t i, std::size_t j, double value) {
    if (dense_)
      column_[static_cast<Eigen::Index>(i)] += value;
    else
      Base::add_coef(i, j, value);
  }
  void swap(HeatMatrix& other) {
    Base::swap(other);
    column_.swap(other.column_);
    std::swap(dense_, other.dense_);
  }
  bool dense() const { return dense_; }
  const Eigen::VectorXd& column() const { return column_; }

 private:
  Eigen::VectorXd column_;
  bool dense_ = false;
};

/// CGAL's default linear algebra for the heat method (sparse LDLᵀ), with
/// HeatMatrix: a dense right-hand side is solved as it is.
struct HeatLinearAlgebra : CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<HeatMatrix::Base::EigenType>> {
  using Base = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<HeatMatrix::Base::EigenType>>;
  using Matrix = HeatMatrix;
  using Base::linear_solver;
  bool linear_solver(const HeatMatrix& B, Vector& X) {
    if (!B.dense()) return Base::linear_solver(B, X);
    X = solver().solve(B.column());
    return solver().info() == Eigen::Success;
  }
};

// HeatMatrix relies on how CGAL 5.5's heat method uses its matrices (the
// right-hand sides reach the solver through linear_solver alone); another
// CGAL gets its own default.
#if CGAL_VERSION_NR >= 1050500000 && CGAL_VERSION_NR < 1050600000
using HeatAlgebra = HeatLinearAlgebra;
#else
using HeatAlgebra = CGAL::Default;
#endif
using HeatSolver =
    CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<SurfaceMesh, CGAL::Heat_method_3::Intrinsic_Delaunay,
                                                           CGAL::Default, HeatAlgebra>;
using PathTraits = CGAL::Surface_mesh_shortest_path_traits<Kernel, SurfaceMesh>;

/// CGAL's exact shortest-path traits, counting the triangles it unfolds:
/// one per node of its cone tree (expand_left_child, expand_right_child), a
/// measure of a query's work that depends on the mesh alone, not on the
/// machine (what kMaxExactWork bounds).
struct CountingTraits : PathTraits {
  struct Construct_triangle_3_along_segment_2_flattening : PathTraits::Construct_triangle_3_along_segment_2_flattening {
    using Base = PathTraits::Construct_triangle_3_along_segment_2_flattening;
    std::uint64_t* count = nullptr;
    Construct_triangle_3_along_segment_2_flattening(const Base& base, std::uint64_t* c) : Base(base), count(c) {}
    template <class... Args>
    auto operator()(Args&&... args) const {
      ++*count;
      return Base::operator()(std::forward<Args>(args)...);
    }
  };
  std::uint64_t* count;
  explicit CountingTraits(std::uint64_t* c) : count(c) {}
  Construct_triangle_3_along_segment_2_flattening construct_triangle_3_along_segment_2_flattening_object() const {
    return {PathTraits::construct_triangle_3_along_segment_2_flattening_object(), count};
  }
};
using ShortestPath = CGAL::Surface_mesh_shortest_path<CountingTraits>;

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

  // Exact method only: the input and its longest edge, for the fields
  // wanted within a horizon (local_exact_distances).
  TriMesh input;
  double longest_edge = 0.0;
  std::uint64_t work = 0;  // triangles unfolded by every exact query so far

  Impl(const TriMesh& given, GeodesicMethod m) : method(m), mesh(to_surface_mesh(given)) {
    try {
      if (method == GeodesicMethod::Heat) {
        // Builds the intrinsic Delaunay triangulation and factors both
        // systems (heat flow and Poisson) once; queries only back-substitute.
        field = mesh.add_property_map<VertexIndex, double>("v:isc_geodesic_distance", 0.0).first;
        heat = std::make_unique<HeatSolver>(mesh);
      } else {
        exact = std::make_unique<ShortestPath>(mesh, CountingTraits(&work));
        // The heat method too, to find the part of the mesh a field within
        // a horizon needs (local_exact_distances).
        field = mesh.add_property_map<VertexIndex, double>("v:isc_geodesic_distance", 0.0).first;
        heat = std::make_unique<HeatSolver>(mesh);
        input = given;
        for (Eigen::Index f = 0; f < given.F.rows(); ++f)
          for (int c = 0; c < 3; ++c)
            longest_edge =
                std::max(longest_edge, (given.V.row(given.F(f, c)) - given.V.row(given.F(f, (c + 1) % 3))).norm());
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

  /// The faces whose corners are all `chosen`, in mesh order.
  std::vector<int> faces_within(const std::vector<char>& chosen) const {
    std::vector<int> part;
    for (Eigen::Index f = 0; f < input.F.rows(); ++f)
      if (chosen[input.F(f, 0)] && chosen[input.F(f, 1)] && chosen[input.F(f, 2)]) part.push_back(static_cast<int>(f));
    return part;
  }

  /// Exact distances up to `horizon` from `source`, +infinity beyond, from
  /// shortest paths on a part of the mesh: the faces `part` (faces_within),
  /// glued along every edge the mesh has between two of them. A
  /// vertex whose faces in the part fall into several fans (a gap between
  /// them) is split, one copy per fan. Paths in the part are paths on the
  /// surface, so its distances d_P >= d.
  ///
  /// Returns nothing when the part cannot be shown to hold every shortest
  /// path of length <= horizon. With `check`, it is shown so by the cut
  /// edges (an edge between a face of the part and one outside): if along
  /// each d_P > horizon, a lower bound on the edge being
  /// (d_P(a) + d_P(b) − |ab|) / 2, then a shortest path of length <= h that
  /// left the part would reach its first cut point q along a prefix inside
  /// the part, d_P(q) <= h, which cannot be; so every such path stays in the
  /// part and d_P = d up to h. Without `check` the caller vouches for it.
  std::optional<Eigen::VectorXd> exact_on_part(int source, double horizon, const std::vector<int>& part, bool check) {
    std::vector<int> local(static_cast<std::size_t>(input.F.rows()), -1);  // place in `part`, or -1
    for (std::size_t k = 0; k < part.size(); ++k) local[static_cast<std::size_t>(part[k])] = static_cast<int>(k);

    // Corners of the part's faces (3·k + c), merged across each edge both of
    // whose faces are in the part: the classes are the part's vertices. The
    // cut edges are kept as pairs of corners.
    std::vector<int> parent(3 * part.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[static_cast<std::size_t>(x)] != x)
        x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      return x;
    };
    auto corner_of = [&](int k, int v) {  // the corner of part face k at vertex v
      const int f = part[static_cast<std::size_t>(k)];
      return 3 * k + (input.F(f, 0) == v ? 0 : input.F(f, 1) == v ? 1 : 2);
    };
    std::vector<std::pair<int, int>> cut;
    for (std::size_t k = 0; k < part.size(); ++k) {
      const int f = part[k];
      for (int c = 0; c < 3; ++c) {
        const int a = input.F(f, c), b = input.F(f, (c + 1) % 3);
        // The face across edge a–b, from `mesh`, whose vertices and faces are
        // the input's in order (to_surface_mesh); none on a border.
        const auto across = mesh.opposite(mesh.halfedge(VertexIndex(static_cast<SurfaceMesh::size_type>(a)),
                                                        VertexIndex(static_cast<SurfaceMesh::size_type>(b))));
        if (mesh.is_border(across)) continue;
        const int other = local[mesh.face(across).idx()];
        if (other < 0) {
          cut.emplace_back(3 * static_cast<int>(k) + c, 3 * static_cast<int>(k) + (c + 1) % 3);
          continue;
        }
        const int x = find(3 * static_cast<int>(k) + c), y = find(corner_of(other, a));
        if (x != y) parent[static_cast<std::size_t>(std::max(x, y))] = std::min(x, y);
      }
    }
    SurfaceMesh piece;
    std::vector<int> vertex_of(parent.size(), -1), original;
    for (std::size_t k = 0; k < part.size(); ++k) {
      VertexIndex corner[3];
      for (int c = 0; c < 3; ++c) {
        const int root = find(3 * static_cast<int>(k) + c);
        if (vertex_of[static_cast<std::size_t>(root)] < 0) {
          const int v = input.F(part[k], c);
          vertex_of[static_cast<std::size_t>(root)] = static_cast<int>(original.size());
          original.push_back(v);
          piece.add_vertex(Point(input.V(v, 0), input.V(v, 1), input.V(v, 2)));
        }
        corner[c] = VertexIndex(static_cast<SurfaceMesh::size_type>(vertex_of[static_cast<std::size_t>(root)]));
      }
      if (piece.add_face(corner[0], corner[1], corner[2]) == SurfaceMesh::null_face()) return std::nullopt;
    }
    // The source's copy: one only when all its faces are in the part.
    int start = -1;
    for (std::size_t i = 0; i < original.size(); ++i)
      if (original[i] == source) {
        if (start >= 0) return std::nullopt;
        start = static_cast<int>(i);
      }
    if (start < 0) return std::nullopt;

    ShortestPath paths(piece, CountingTraits(&work));
    paths.add_source_point(VertexIndex(static_cast<SurfaceMesh::size_type>(start)));
    paths.build_sequence_tree();
    std::vector<double> along(original.size());  // d_P; +infinity: unreachable
    for (std::size_t i = 0; i < original.size(); ++i) {
      const double x = CGAL::to_double(
          paths.shortest_distance_to_source_points(VertexIndex(static_cast<SurfaceMesh::size_type>(i))).first);
      along[i] = x >= 0.0 ? x : std::numeric_limits<double>::infinity();
    }
    if (check)
      for (const auto& [p, q] : cut) {
        const int a = vertex_of[static_cast<std::size_t>(find(p))], b = vertex_of[static_cast<std::size_t>(find(q))];
        const double length =
            (input.V.row(original[static_cast<std::size_t>(a)]) - input.V.row(original[static_cast<std::size_t>(b)]))
                .norm();
        if (!(along[static_cast<std::size_t>(a)] + along[static_cast<std::size_t>(b)] - length > 2.0 * horizon))
          return std::nullopt;
      }
    Eigen::VectorXd d = Eigen::VectorXd::Constant(input.V.rows(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < original.size(); ++i)
      if (along[i] <= horizon) d[original[i]] = std::min(d[original[i]], along[i]);
    d[source] = 0.0;
    return d;
  }

  /// distances(source, horizon) for the exact method. First on the part
  /// within 1.05·h + (longest edge) of the source by the heat method,
  /// shown to suffice by its cut edges (exact_on_part; the heat method errs
  /// by a few percent, so it nearly always is); else on the part within
  /// Euclidean distance h + (longest edge), which suffices: a surface point
  /// p with d(s, p) <= h is within Euclidean distance h of s, so every
  /// corner of p's face is within h + (longest edge). Beyond nine tenths of
  /// the mesh, on the whole mesh.
  Eigen::VectorXd local_exact_distances(int source, double horizon) {
    const Eigen::Index nv = input.V.rows();
    auto small = [&](const std::vector<int>& part) {
      return 10 * part.size() <= 9 * static_cast<std::size_t>(input.F.rows());
    };
    std::vector<char> chosen(static_cast<std::size_t>(nv));
    const Eigen::VectorXd guide = heat_distances(VertexIndex(static_cast<SurfaceMesh::size_type>(source)));
    const double guide_reach = 1.05 * horizon + longest_edge;
    for (Eigen::Index v = 0; v < nv; ++v) chosen[static_cast<std::size_t>(v)] = guide[v] <= guide_reach;
    if (const std::vector<int> part = faces_within(chosen); small(part))
      if (auto d = exact_on_part(source, horizon, part, true)) return *d;

    const double reach = (horizon + longest_edge) * (1.0 + 1e-12);
    const Eigen::RowVector3d centre = input.V.row(source);
    for (Eigen::Index v = 0; v < nv; ++v)
      chosen[static_cast<std::size_t>(v)] = (input.V.row(v) - centre).norm() <= reach;
    if (const std::vector<int> part = faces_within(chosen); small(part))
      if (auto d = exact_on_part(source, horizon, part, false)) return *d;

    Eigen::VectorXd d = exact_distances(VertexIndex(static_cast<SurfaceMesh::size_type>(source)));
    for (Eigen::Index v = 0; v < nv; ++v)
      if (!(d[v] <= horizon)) d[v] = std::numeric_limits<double>::infinity();
    return d;
  }
};

GeodesicSolver::GeodesicSolver(const TriMesh& mesh, GeodesicMethod method)
    : impl_(std::make_unique<Impl>(mesh, method)) {}
GeodesicSolver::~GeodesicSolver() = default;
GeodesicSolver::GeodesicSolver(GeodesicSolver&&) noexcept = default;
GeodesicSolver& GeodesicSolver::operator=(GeodesicSolver&&) noexcept = default;

Eigen::VectorXd GeodesicSolver::distances(int source) const {
  return distances(source, std::numeric_limits<double>::infinity());
}

Eigen::VectorXd GeodesicSolver::distances(int source, double horizon) const {
  const std::size_t n = num_vertices();
  if (!(horizon >= 0.0))
    throw InvalidInput("geodesic: horizon " + std::to_string(horizon) + " is not a non-negative distance");
  if (source < 0 || static_cast<std::size_t>(source) >= n)
    throw InvalidInput("geodesic: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(n) +
                       ")");
  const VertexIndex s(static_cast<SurfaceMesh::size_type>(source));
  std::lock_guard<std::mutex> lock(impl_->mutex);
  try {
    if (impl_->method == GeodesicMethod::Heat) return impl_->heat_distances(s);
    return std::isinf(horizon) ? impl_->exact_distances(s) : impl_->local_exact_distances(source, horizon);
  } catch (const CGAL::Failure_exception& e) {
    throw SolverError(std::string("geodesic: ") + to_string(impl_->method) + " solver failed: " + one_line(e.what()));
  }
}

std::size_t GeodesicSolver::num_vertices() const { return impl_->mesh.number_of_vertices(); }

GeodesicMethod GeodesicSolver::method() const { return impl_->method; }

std::uint64_t GeodesicSolver::work() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->work;
}

}  // namespace isc
