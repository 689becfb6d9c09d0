#include "isc/mesh/resample.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/mesh/mesh_check.h"

namespace isc {
namespace {

// The edge collapse only constructs points (its only predicate-like test,
// the normal check, is a plain dot product), so exact predicates buy
// nothing; plain doubles are about 15% faster (measured on SHREC meshes).
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SMS = CGAL::Surface_mesh_simplification;
using Index = Eigen::Index;
using Vector = Eigen::Vector3d;
using Face = std::array<int, 3>;

/// No collapse may leave a vertex with more neighbours than this. Plane
/// quadrics cost nothing on flat regions, where collapses would otherwise
/// keep piling onto one vertex: fans of hundreds of slivers, and an edge
/// collapse that slows down quadratically (a SHREC `mech` mesh took 5 s).
constexpr std::size_t kMaxValence = 16;

/// A collapse may leave a triangle of shape quality (see quality()) below
/// this only if its neighbourhood already had one as bad. Plane quadrics
/// alone happily make needles of quality 1e-16 on flat, CAD-like parts,
/// which would ruin the cotangent weights downstream.
constexpr double kMinQuality = 0.05;

/// Regulariser added to the plane-quadric cost, times the squared edge
/// length: on flat regions, where the quadric cost is zero, the shortest
/// edges go first (keeping triangles even) rather than whichever comes
/// first in index order; elsewhere the quadric term dominates it.
constexpr double kLengthWeight = 1e-4;

// ---------------------------------------------------------------------------
// The mesh as a list of faces over used vertices.

struct Soup {
  std::vector<Vector> points;
  std::vector<Face> faces;
};

/// The input without its unused vertices (indices already checked).
Soup compact(const TriMesh& input) {
  std::vector<int> index(static_cast<std::size_t>(input.V.rows()), -1);
  for (Index f = 0; f < input.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) index[static_cast<std::size_t>(input.F(f, c))] = 0;
  Soup soup;
  for (Index v = 0; v < input.V.rows(); ++v)
    if (index[static_cast<std::size_t>(v)] == 0) {
      index[static_cast<std::size_t>(v)] = static_cast<int>(soup.points.size());
      soup.points.emplace_back(input.V.row(v).transpose());
    }
  soup.faces.resize(static_cast<std::size_t>(input.F.rows()));
  for (Index f = 0; f < input.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      soup.faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] =
          index[static_cast<std::size_t>(input.F(f, c))];
  return soup;
}

TriMesh to_trimesh(const Soup& soup) {
  TriMesh out;
  out.V.resize(static_cast<Index>(soup.points.size()), 3);
  out.F.resize(static_cast<Index>(soup.faces.size()), 3);
  for (std::size_t v = 0; v < soup.points.size(); ++v) out.V.row(static_cast<Index>(v)) = soup.points[v].transpose();
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) out.F(static_cast<Index>(f), c) = soup.faces[f][static_cast<std::size_t>(c)];
  return out;
}

/// Shape quality of a triangle, 4·sqrt(3)·area / (sum of squared edge
/// lengths): 1 when equilateral, 0 when degenerate.
double quality(const Vector& a, const Vector& b, const Vector& c) {
  const double lengths = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return lengths > 0 ? 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / lengths : 0.0;
}

/// Whether a triangle keeping corners `a`, `b` may move its third corner
/// from `before` to `after`: its normal must not turn by 90° or more (nor
/// vanish), and its quality must stay at least `floor`.
bool acceptable_move(const Vector& a, const Vector& b, const Vector& before, const Vector& after, double floor) {
  const Vector n_before = (b - a).cross(before - a), n_after = (b - a).cross(after - a);
  return n_after.dot(n_before) > 0 && quality(a, b, after) >= floor;
}

// ---------------------------------------------------------------------------
// The frame the subdivision and the collapse work in.

/// The mesh's own frame: its bounding box's centre at the origin, its
/// largest extent divided by the power of two 2^e just above it (so in
/// [0.5, 1)). The collapse compares quadric errors and places points in
/// absolute coordinates: far from the origin they drown in round-off (a
/// mesh moved by 1e9 came out another surface, one moved by 1e7 another
/// score), and relative to where the mesh sits they differ in rounding
/// from one position to the next. Here a moved copy is worked on at the
/// same place as the original, differing only by the rounding of its
/// input, and a copy scaled by a power of two gives the very same bits
/// (the centre scales with it, and multiplying by 2^-e is exact). Every
/// test of the collapse is a ratio or a sign (costs, quality, normals), so
/// the scale changes nothing else.
class CentredFrame {
 public:
  explicit CentredFrame(const std::vector<Vector>& points) {
    if (points.empty()) return;
    Vector lo = points.front(), hi = points.front();
    for (const Vector& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // 0.5 lo + 0.5 hi: no overflow near the largest doubles, and exact
    // halves, so the centre of a copy scaled by 2^k is the centre times 2^k.
    centre_ = 0.5 * lo + 0.5 * hi;
    const double extent = (hi - lo).maxCoeff();
    if (extent > 0.0 && std::isfinite(extent)) std::frexp(extent, &exponent_);  // extent < 2^exponent_
  }
  Vector to_local(const Vector& p) const { return std::ldexp(1.0, -exponent_) * (p - centre_); }
  Vector to_input(const Vector& q) const { return std::ldexp(1.0, exponent_) * q + centre_; }

 private:
  Vector centre_ = Vector::Zero();
  int exponent_ = 0;
};

// ---------------------------------------------------------------------------
// Garland–Heckbert plane quadrics.

/// Throws InvalidInput for what a halfedge structure cannot hold (repair_mesh
/// makes every mesh fit).
Mesh to_cgal(const Soup& soup) {
  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(soup.points.size()),
               static_cast<Mesh::size_type>(3 * soup.faces.size() / 2),
               static_cast<Mesh::size_type>(soup.faces.size()));
  for (const Vector& p : soup.points) mesh.add_vertex(Point(p.x(), p.y(), p.z()));
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const Face& t = soup.faces[f];
    const auto a = Mesh::Vertex_index(static_cast<Mesh::size_type>(t[0]));
    const auto b = Mesh::Vertex_index(static_cast<Mesh::size_type>(t[1]));
    const auto c = Mesh::Vertex_index(static_cast<Mesh::size_type>(t[2]));
    if (a == b || b == c || c == a || mesh.add_face(a, b, c) == Mesh::null_face())
      throw InvalidInput("resample: face " + std::to_string(f) +
                         " makes the mesh non-manifold or inconsistently oriented (repair the mesh first)");
  }
  return mesh;
}

/// Back to a compact TriMesh: the surviving vertices in their (input) order,
/// faces likewise. (Not collect_garbage(), which fills holes from the end.)
TriMesh from_cgal(const Mesh& mesh) {
  TriMesh out;
  out.V.resize(static_cast<Index>(mesh.number_of_vertices()), 3);
  out.F.resize(static_cast<Index>(mesh.number_of_faces()), 3);
  std::vector<int> index(mesh.num_vertices(), -1);
  int next = 0;
  for (auto v : mesh.vertices()) {  // skips removed ones, in index order
    const Point& p = mesh.point(v);
    out.V.row(next) << p.x(), p.y(), p.z();
    index[v.idx()] = next++;
  }
  Index f = 0;
  for (auto face : mesh.faces()) {
    int c = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) out.F(f, c++) = index[v.idx()];
    ++f;
  }
  return out;
}

/// Stops the collapse once the mesh has `target` vertices: every collapse
/// removes exactly one, so the count is hit exactly unless no collapsible
/// edge is left; or by throwing Cancelled (cancel.h).
struct StopAtVertexCount {
  std::size_t target;
  template <typename FT, typename Profile>
  bool operator()(const FT&, const Profile& profile, std::size_t, std::size_t) const {
    check_cancelled();  // asked before every collapse
    return profile.surface_mesh().number_of_vertices() <= target;
  }
};

/// The plane-quadric cost plus kLengthWeight times the squared edge length. The quadrics live in the Garland–Heckbert
/// policy, which CGAL initialises and updates through the cost oracle, so those calls are passed on.
template <typename Inner>
struct RegularisedCost {
  const Inner& inner;
  using Update_tag = CGAL::Tag_true;

  template <typename Mesh_, typename PointMap, typename Traits>
  void initialize(const Mesh_& mesh, const PointMap points, const Traits& traits) const {
    inner.initialize(mesh, points, traits);
  }
  template <typename Profile, typename Vertex>
  void update_after_collapse(const Profile& profile, const Vertex kept) const {
    inner.update_after_collapse(profile, kept);
  }
  template <typename Profile, typename OptionalPoint>
  boost::optional<typename Profile::FT> operator()(const Profile& profile, const OptionalPoint& placement) const {
    auto cost = inner(profile, placement);
    if (cost) *cost += kLengthWeight * CGAL::squared_distance(profile.p0(), profile.p1());
    return cost;
  }
};

/// Refuses collapses that would leave a vertex of valence above kMaxValence
/// or make a sliver (acceptable_move()), otherwise defers to `Inner`
/// (which refuses normals turned by 90° or more).
template <typename Inner>
struct GuardedPlacement {
  Inner inner;
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const {
    if (profile.link().size() > kMaxValence) return boost::none;
    const boost::optional<typename Profile::Point> placed = inner(profile);
    if (!placed) return placed;
    auto vec = [](const Point& p) { return Vector(p.x(), p.y(), p.z()); };
    const Vector after = vec(*placed);
    const auto& vpm = profile.vertex_point_map();
    // As in CGAL's Bounded_normal_change_placement: the faces on the edge
    // come first and go away; in the others the second corner moves.
    const auto& triangles = profile.triangles();
    std::size_t first = 0;
    if (profile.left_face_exists()) ++first;
    if (profile.right_face_exists()) ++first;
    auto moves_within = [&](double floor) {
      for (std::size_t i = first; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        if (!acceptable_move(vec(get(vpm, t.v2)), vec(get(vpm, t.v0)), vec(get(vpm, t.v1)), after, floor)) return false;
      }
      return true;
    };
    // The floor is kMinQuality, or the worst face around now if that is
    // worse. Most placements pass at kMinQuality itself, and then at any
    // lower floor too, so the faces around are measured only when one fails.
    if (moves_within(kMinQuality)) return placed;
    double floor = kMinQuality;
    for (const auto& t : triangles)
      floor = std::min(floor, quality(vec(get(vpm, t.v0)), vec(get(vpm, t.v1)), vec(get(vpm, t.v2))));
    if (floor < kMinQuality && moves_within(floor)) return placed;
    return boost::none;
  }
};

// GCC 12 sees CGAL's Garland–Heckbert 4x4 quadric (an Eigen matrix) as
// "maybe uninitialized" once inlined here; it is assigned before use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
/// How careful the CGAL collapse is: Full refuses slivers, high valences and
/// turned-over faces; Normals only the last (a fallback should Full get
/// stuck: better a sliver than no result, never a fold-over).
enum class Guard { Full, Normals };

/// CGAL's Garland–Heckbert edge collapse down to `target` vertices, edges
/// whose placement the guard refuses staying as they are. The relaxed heap
/// is about 30% faster than the default, and as deterministic.
void simplify(Mesh& mesh, std::size_t target, Guard guard) {
  using Policies = SMS::GarlandHeckbert_plane_policies<Mesh, Kernel>;
  using Unflipped = SMS::Bounded_normal_change_placement<Policies::Get_placement>;
  Policies policies(mesh);
  const StopAtVertexCount stop{target};
  const RegularisedCost<Policies::Get_cost> cost{policies.get_cost()};
  auto collapse = [&](const auto& placement) {
    SMS::edge_collapse(mesh, stop,
                       CGAL::parameters::get_cost(cost).get_placement(placement).use_relaxed_order(CGAL::Tag_true()));
  };
  if (guard == Guard::Full)
    collapse(GuardedPlacement<Unflipped>{Unflipped(policies.get_placement())});
  else
    collapse(Unflipped(policies.get_placement()));
}
#pragma GCC diagnostic pop

/// One round of midpoint subdivision: every triangle into four similar ones
/// (so the surface and the triangle shapes stay exactly as they were), about
/// four times the vertices. New vertices follow the old, in order of the
/// first face that has their edge.
///
/// Not isotropic remeshing, which on SHREC meshes lost up to 18% of the area
/// (a thin spring) by collapsing and flipping edges across thin parts; nor
/// splitting long edges, which turns the slivers of CAD-like meshes into
/// many more slivers that the guarded collapse then cannot remove.
Soup subdivide(const Soup& soup) {
  Soup out;
  out.points = soup.points;
  out.faces.reserve(4 * soup.faces.size());
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(2 * soup.faces.size());
  auto mid = [&](int a, int b) {
    const auto [lo, hi] = std::minmax(a, b);
    const std::uint64_t key = std::uint64_t(static_cast<std::uint32_t>(lo)) << 32 | static_cast<std::uint32_t>(hi);
    const auto [it, added] = midpoint.emplace(key, static_cast<int>(out.points.size()));
    if (added)
      out.points.push_back(0.5 * (soup.points[static_cast<std::size_t>(a)] + soup.points[static_cast<std::size_t>(b)]));
    return it->second;
  };
  for (const Face& t : soup.faces) {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.faces.push_back({t[0], ab, ca});
    out.faces.push_back({t[1], bc, ab});
    out.faces.push_back({t[2], ca, bc});
    out.faces.push_back({ab, bc, ca});
  }
  return out;
}

/// Refuses, before any subdivision, a target that subdivide() would
/// overshoot by more than kMaxUpsampleCollapses vertices: the collapse back
/// to the target would take minutes. Each round adds a vertex per edge and
/// makes E' = 2E + 3F edges and F' = 4F faces, so the counts follow from
/// the mesh's edges alone.
void check_upsampling(const Soup& soup, std::size_t target) {
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * soup.faces.size());
  for (const Face& t : soup.faces)
    for (int c = 0; c < 3; ++c) {
      const auto [lo, hi] = std::minmax(t[static_cast<std::size_t>(c)], t[static_cast<std::size_t>((c + 1) % 3)]);
      edges.push_back(std::uint64_t(static_cast<std::uint32_t>(lo)) << 32 | static_cast<std::uint32_t>(hi));
    }
  std::sort(edges.begin(), edges.end());
  std::uint64_t e = static_cast<std::uint64_t>(std::unique(edges.begin(), edges.end()) - edges.begin());
  std::uint64_t v = soup.points.size(), f = soup.faces.size(), before = v;
  while (v < target) {
    before = v;
    v += e;
    e = 2 * e + 3 * f;
    f *= 4;
  }
  if (v - target > kMaxUpsampleCollapses)
    throw InvalidInput("resample: subdividing " + std::to_string(soup.points.size()) + " vertices towards " +
                       std::to_string(target) + " makes " + std::to_string(v) + ", and collapsing " +
                       std::to_string(v - target) + " edges back is more than the " +
                       std::to_string(kMaxUpsampleCollapses) + " collapses allowed (minutes beyond): ask for at most " +
                       std::to_string(before) + " vertices (vertices), the mesh subdivided once less");
}

}  // namespace

TriMesh resample(const TriMesh& input, const ResampleOptions& options) {
  const std::size_t target = options.vertices;
  if (target == 0) return input;
  if (target < 4) throw InvalidInput("resample: target vertex count " + std::to_string(target) + " is below 4");
  // kMaxResampleVertices: the descriptors of a million-vertex mesh take
  // hours, and subdividing towards a far larger target would exhaust memory.
  if (target > kMaxResampleVertices)
    throw InvalidInput("resample: target vertex count " + std::to_string(target) + " is above " +
                       std::to_string(kMaxResampleVertices));
  // Both collapses need a finite, oriented manifold; say so rather than
  // fail inside CGAL. Unused vertices are fine: compact() drops them.
  require_pipeline_mesh(input, "resample", UnusedVertices::Allow);
  const MeshReport report = check_mesh(input);
  if (report.non_manifold_edges > 0 || report.non_manifold_vertices > 0 || report.inconsistent_edges > 0)
    throw InvalidInput("resample: the mesh must be an oriented manifold (repair it first): " +
                       std::to_string(report.non_manifold_edges) + " non-manifold edges, " +
                       std::to_string(report.non_manifold_vertices) + " non-manifold vertices, " +
                       std::to_string(report.inconsistent_edges) + " inconsistently oriented edges");
  Soup soup = compact(input);
  const std::size_t start = soup.points.size();
  if (start == target) return to_trimesh(soup);
  // kMaxResampleValence: refuse rather than run for minutes. One vertex of
  // valence d costs about d³, measured on a cone, target 50 vertices:
  // d = 250 0.5 s, 500 3.3 s, 1000 24 s. Real meshes stay far below: the
  // largest valence in the SHREC 2007 and TOSCA sets is 27; a UV sphere's
  // pole has one per segment.
  {
    std::vector<std::size_t> valence(static_cast<std::size_t>(input.V.rows()), 0);
    for (Index f = 0; f < input.F.rows(); ++f)
      for (int c = 0; c < 3; ++c) ++valence[static_cast<std::size_t>(input.F(f, c))];
    const auto worst = std::max_element(valence.begin(), valence.end());
    if (*worst > kMaxResampleValence)
      throw InvalidInput("resample: vertex " + std::to_string(worst - valence.begin()) + " is a corner of " +
                         std::to_string(*worst) + " triangles, more than the " + std::to_string(kMaxResampleValence) +
                         " that edge collapse handles in reasonable time (its cost grows as the cube of that number)");
  }
  // The collapse works in a frame of the mesh's own: see CentredFrame.
  const CentredFrame frame(soup.points);
  for (Vector& p : soup.points) p = frame.to_local(p);
  // Small meshes: subdivide to more than the target, then simplify.
  if (soup.points.size() < target) check_upsampling(soup, target);
  while (soup.points.size() < target) soup = subdivide(soup);
  Mesh mesh = to_cgal(soup);
  // Should the full guard leave too many edges that cannot go, loosen it
  // rather than fail; the second pass goes on from where the first stopped.
  for (Guard guard : {Guard::Full, Guard::Normals})
    if (mesh.number_of_vertices() > target) simplify(mesh, target, guard);

  const std::size_t reached = mesh.number_of_vertices();
  const double off = std::abs(static_cast<double>(reached) - static_cast<double>(target));
  if (off > 0.01 * static_cast<double>(target))
    throw SolverError("resample: reached " + std::to_string(reached) + " vertices instead of " +
                      std::to_string(target) + " (from " + std::to_string(start) +
                      "): no edge left that can be collapsed without breaking the surface");
  TriMesh out = from_cgal(mesh);
  for (Index v = 0; v < out.V.rows(); ++v) out.V.row(v) = frame.to_input(out.V.row(v).transpose()).transpose();
  return out;
}

}  // namespace isc
