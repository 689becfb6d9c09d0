#include "isc/mesh/mesh_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {
namespace {

// Exact predicates: "zero area" is decided exactly on the double coordinates,
// so check_mesh() and CGAL's degenerate-face removal agree on every face.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Index = Eigen::Index;
using Face = std::array<int, 3>;

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Union-find (union by size, path halving). Only the partition is used,
/// never which member is the root, so results are order-independent.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) { reset(n); }
  void reset(std::size_t n) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), 0);
    size_.assign(n, 1);
  }
  int find(int x) {
    while (parent_[static_cast<std::size_t>(x)] != x) {
      int& p = parent_[static_cast<std::size_t>(x)];
      p = parent_[static_cast<std::size_t>(p)];
      x = p;
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[static_cast<std::size_t>(a)] < size_[static_cast<std::size_t>(b)]) std::swap(a, b);
    parent_[static_cast<std::size_t>(b)] = a;
    size_[static_cast<std::size_t>(a)] += size_[static_cast<std::size_t>(b)];
  }

 private:
  std::vector<int> parent_, size_;
};

Face face_at(const Faces& F, Index f) { return {F(f, 0), F(f, 1), F(f, 2)}; }
bool is_proper(const Face& t) { return t[0] != t[1] && t[1] != t[2] && t[2] != t[0]; }
Point to_point(const Vertices& V, int v) { return {V(v, 0), V(v, 1), V(v, 2)}; }

void check_indices(const TriMesh& mesh) {
  const Index nv = mesh.V.rows();
  for (Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (mesh.F(f, c) < 0 || mesh.F(f, c) >= nv)
        throw InvalidInput("face " + std::to_string(f) + " has vertex index " + std::to_string(mesh.F(f, c)) +
                           " out of range (the mesh has " + std::to_string(nv) + " vertices)");
}

std::uint64_t mix(std::uint64_t h, double x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  return h * 0xbf58476d1ce4e5b9ULL;
}

/// rep[v] = the lowest-numbered vertex at exactly v's position (v itself if
/// none, or if v is not finite). Open-addressing hash on the coordinates;
/// adding 0.0 turns -0.0 into 0.0, which == considers equal.
std::vector<int> position_representatives(const Vertices& V) {
  const auto nv = static_cast<std::size_t>(V.rows());
  std::size_t size = 16;
  while (size < 2 * nv) size *= 2;
  std::vector<int> table(size, -1);
  std::vector<int> rep(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    rep[v] = static_cast<int>(v);
    const auto p = V.row(static_cast<Index>(v));
    if (!p.allFinite()) continue;
    std::size_t slot = mix(mix(mix(0, p[0] + 0.0), p[1] + 0.0), p[2] + 0.0) & (size - 1);
    for (;; slot = (slot + 1) & (size - 1)) {
      const int u = table[slot];
      if (u < 0) {
        table[slot] = static_cast<int>(v);
        break;
      }
      if (V.row(u) == p) {
        rep[v] = u;
        break;
      }
    }
  }
  return rep;
}

/// rep[v] = the vertex v should be merged onto: the lowest-numbered vertex
/// at v's position that v is linked to, where two used vertices at one
/// position are linked if each has a boundary edge to a common neighbour
/// position (merging closes a crack there), or an edge between them (a zero
/// length edge), and linking is transitive. Vertices at one position that
/// merely touch (a pinch) stay apart: merging them would make a non-manifold
/// vertex or edge. rep[v] = v for unused vertices.
std::vector<int> merge_representatives(const TriMesh& mesh) {
  const std::vector<int> position = position_representatives(mesh.V);
  const auto nv = position.size();
  std::vector<char> shared(nv, 0);  // at a position with several vertices
  bool any = false;
  for (std::size_t v = 0; v < nv; ++v)
    if (position[v] != static_cast<int>(v)) {
      shared[v] = shared[static_cast<std::size_t>(position[v])] = 1;
      any = true;
    }
  std::vector<int> rep(nv);
  std::iota(rep.begin(), rep.end(), 0);
  if (!any) return rep;
  // Edges (v, w) at shared vertices v, once per face: an edge seen once is a
  // boundary edge.
  std::vector<std::pair<int, int>> edges;
  for (Index f = 0; f < mesh.F.rows(); ++f) {
    const Face t = face_at(mesh.F, f);
    if (!is_proper(t)) continue;
    for (std::size_t k = 0; k < 3; ++k)
      if (shared[static_cast<std::size_t>(t[k])]) {
        edges.emplace_back(t[k], t[(k + 1) % 3]);
        edges.emplace_back(t[k], t[(k + 2) % 3]);
      }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int, 3>> links;  // (position of v, position of w, v)
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto [v, w] = edges[i];
    const bool once = (i == 0 || edges[i - 1] != edges[i]) && (i + 1 == edges.size() || edges[i + 1] != edges[i]);
    const int pv = position[static_cast<std::size_t>(v)], pw = position[static_cast<std::size_t>(w)];
    if (once || pv == pw) links.push_back({pv, pw, v});
  }
  std::sort(links.begin(), links.end());
  UnionFind linked(nv);
  for (std::size_t i = 1; i < links.size(); ++i)
    if (links[i][0] == links[i - 1][0] && links[i][1] == links[i - 1][1]) linked.unite(links[i][2], links[i - 1][2]);
  std::vector<int> lowest(nv, -1);
  for (const auto& link : links) {
    int& low = lowest[static_cast<std::size_t>(linked.find(link[2]))];
    if (low < 0 || link[2] < low) low = link[2];
  }
  for (const auto& link : links)
    rep[static_cast<std::size_t>(link[2])] = lowest[static_cast<std::size_t>(linked.find(link[2]))];
  return rep;
}

/// Exact "are these three corners collinear" (zero area), with a cheap
/// floating-point filter first: a computed cross product this far from zero
/// relative to the edge lengths cannot be an exact zero (rounding errors are
/// around 1e-15 of |ab|·|ac|).
bool zero_area(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const double cross2 = ab.cross(ac).squaredNorm();
  if (cross2 > 1e-20 * ab.squaredNorm() * ac.squaredNorm()) return false;
  return CGAL::collinear(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z()), Point(c.x(), c.y(), c.z()));
}

/// The link of a vertex v as a list of entries, two per corner of v: entry
/// 2i is the vertex after v in corner i's face (that face runs v -> w,
/// "out"), entry 2i + 1 the vertex before it (w -> v, "in"). Grouping the
/// entries by w groups the faces on each edge (v, w): leader[e] is the first
/// entry with e's vertex, next[e] the following one (-1 after the last) and
/// count[leader] how many there are.
class Link {
 public:
  explicit Link(std::size_t vertices) : slots_(vertices) {}

  std::vector<int> w, leader, next, count;

  /// Groups the entries of vertex v's link in linear time: a per-vertex
  /// slot remembers, for the current v only, where w was last seen.
  void group(int v) {
    const std::size_t m = w.size();
    leader.resize(m);
    next.assign(m, -1);
    count.assign(m, 0);
    for (std::size_t e = 0; e < m; ++e) {
      Slot& slot = slots_[static_cast<std::size_t>(w[e])];
      const int self = static_cast<int>(e);
      if (slot.owner != v) {
        slot = {v, self, self};
      } else {
        next[static_cast<std::size_t>(slot.last)] = self;
        slot.last = self;
      }
      leader[e] = slot.first;
      ++count[static_cast<std::size_t>(slot.first)];
    }
  }

 private:
  struct Slot {
    int owner = -1, first = 0, last = 0;
  };
  std::vector<Slot> slots_;
};

/// Vertex pass: counts the non-finite vertices and sets the bounding box of
/// the finite ones.
void check_vertices(const Vertices& V, MeshReport& r) {
  const auto nv = static_cast<std::size_t>(V.rows());
  bool any_finite = false;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto p = V.row(static_cast<Index>(v));
    if (!p.allFinite()) {
      ++r.nonfinite_vertices;
      continue;
    }
    if (!any_finite) {
      r.bbox_min = r.bbox_max = p.transpose();
      any_finite = true;
    }
    r.bbox_min = r.bbox_min.cwiseMin(p.transpose());
    r.bbox_max = r.bbox_max.cwiseMax(p.transpose());
  }
}

/// The number of vertices merge_representatives() would merge onto another.
std::size_t count_duplicate_vertices(const TriMesh& mesh) {
  const std::vector<int> rep = merge_representatives(mesh);
  std::size_t duplicates = 0;
  for (std::size_t v = 0; v < rep.size(); ++v) duplicates += rep[v] != static_cast<int>(v);
  return duplicates;
}

/// The point the volume is summed about, for conditioning: the centre of the
/// box of the finite vertices faces use (an unused vertex far away would
/// move the whole box's centre off the surface), or the origin if none.
Eigen::Vector3d volume_centre(const Vertices& V, const Faces& F) {
  Eigen::Vector3d used_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d used_max = -used_min;
  for (Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);  // in range: check_indices
      if (!V.row(v).allFinite()) continue;
      used_min = used_min.cwiseMin(V.row(v).transpose());
      used_max = used_max.cwiseMax(V.row(v).transpose());
    }
  return used_min.allFinite() ? Eigen::Vector3d(0.5 * (used_min + used_max)) : Eigen::Vector3d::Zero();
}

/// Face pass, over all faces in order: counts degenerate faces and sums the
/// area and signed volume into r; marks used[v], unites each face's vertices
/// in vertex_sets, and counts the corners of proper faces at v in first[v + 2].
void check_faces(const TriMesh& mesh, MeshReport& r, std::vector<char>& used, std::vector<int>& first,
                 UnionFind& vertex_sets) {
  const Vertices& V = mesh.V;
  const Faces& F = mesh.F;
  const auto nf = static_cast<std::size_t>(F.rows());
  // Areas take differences of the corners themselves.
  const Eigen::Vector3d centre = volume_centre(V, F);
  double volume6 = 0.0;
  auto finite = [&](int v) { return V.row(v).allFinite(); };
  for (std::size_t f = 0; f < nf; ++f) {
    const Face t = face_at(F, static_cast<Index>(f));
    for (int v : t) used[static_cast<std::size_t>(v)] = 1;
    vertex_sets.unite(t[0], t[1]);
    vertex_sets.unite(t[0], t[2]);
    if (!is_proper(t)) {
      ++r.degenerate_faces;
      continue;
    }
    for (int v : t) ++first[static_cast<std::size_t>(v) + 2];
    if (!(finite(t[0]) && finite(t[1]) && finite(t[2]))) continue;
    const Eigen::Vector3d a = V.row(t[0]).transpose() - centre, b = V.row(t[1]).transpose() - centre,
                          c = V.row(t[2]).transpose() - centre;
    r.area += 0.5 * (V.row(t[1]) - V.row(t[0])).cross(V.row(t[2]) - V.row(t[0])).norm();
    if (zero_area(V.row(t[0]).transpose(), V.row(t[1]).transpose(), V.row(t[2]).transpose()))
      ++r.degenerate_faces;
    else
      volume6 += a.dot(b.cross(c));
  }
  r.signed_volume = volume6 / 6.0;
}

/// Counts the isolated vertices (not used) and the components (one per
/// root of vertex_sets among the used vertices) into r.
void count_components(const std::vector<char>& used, UnionFind& vertex_sets, MeshReport& r) {
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v])
      ++r.isolated_vertices;
    else if (vertex_sets.find(static_cast<int>(v)) == static_cast<int>(v))
      ++r.components;
  }
}

/// A corner of a proper face: its half-edge h = 3f + k (corner k of face f)
/// and the two other vertices of the face, so that the pass over vertices
/// reads memory in order.
struct Corner {
  int half_edge, out, in;
};

/// The corners of proper faces bucketed by vertex, in face order. `first`
/// comes in as the prefix sum of check_faces()' counts and leaves with vertex
/// v's corners at [first[v] .. first[v + 1]).
std::vector<Corner> bucket_corners(const Faces& F, std::vector<int>& first) {
  const auto nf = static_cast<std::size_t>(F.rows());
  std::vector<Corner> corners(static_cast<std::size_t>(first.back()));
  for (std::size_t f = 0; f < nf; ++f) {
    const Face t = face_at(F, static_cast<Index>(f));
    if (!is_proper(t)) continue;
    for (std::size_t k = 0; k < 3; ++k)
      corners[static_cast<std::size_t>(first[static_cast<std::size_t>(t[k]) + 1]++)] = {static_cast<int>(3 * f + k),
                                                                                        t[(k + 1) % 3], t[(k + 2) % 3]};
  }
  return corners;
}

/// a[i], for the int indices of the link.
int at(const std::vector<int>& a, int i) { return a[static_cast<std::size_t>(i)]; }

/// One vertex with its corners and its grouped link (entry e belongs to
/// corner e / 2; see Link): what the per-vertex passes of check_mesh read.
struct Star {
  int self;
  const Corner* corner;
  int degree;
  const Link& link;

  /// The number of link entries, two per corner.
  int entries() const { return 2 * degree; }
  /// The number of faces on entry e's edge.
  int size_of(int e) const { return at(link.count, at(link.leader, e)); }
  /// For an edge with two faces, the other entry on it.
  int partner(int e) const { return at(link.leader, e) == e ? at(link.next, e) : at(link.leader, e); }
  /// The half-edge of the face of entry e that runs along e's edge.
  int boundary_half_edge(int e) const {
    const int h = corner[e / 2].half_edge;
    return (e & 1) ? h - h % 3 + (h % 3 + 2) % 3 : h;  // an in-entry's edge ends the face
  }
};

/// What count_edges() saw at one vertex.
struct EdgesAtVertex {
  bool simple = true;  // every edge at v has one face, or two oriented consistently
  int alone = 0;       // entries of boundary edges
};

/// Counts the edges at the star's vertex whose lower end it is into r
/// (boundary, inconsistent, non-manifold), appending each boundary edge's
/// half-edge to `boundary`.
EdgesAtVertex count_edges(const Star& s, MeshReport& r, std::vector<int>& boundary) {
  const Link& link = s.link;
  EdgesAtVertex edges;
  for (int e = 0; e < s.entries(); ++e) {
    if (at(link.leader, e) != e) continue;
    const int n = at(link.count, e);
    const bool consistent = n == 2 && (e & 1) != (at(link.next, e) & 1);
    edges.simple = edges.simple && (n == 1 || consistent);
    edges.alone += n == 1;
    if (s.self > at(link.w, e)) continue;
    if (n == 1) {
      ++r.boundary_edges;
      boundary.push_back(s.boundary_half_edge(e));
    } else if (n == 2) {
      r.inconsistent_edges += !consistent;
    } else {
      ++r.non_manifold_edges;
    }
  }
  return edges;
}

/// The usual case of the fan pass: a walk around the vertex, where the face
/// after corner c (across its out-edge) is the corner whose in-edge that is.
/// Returns whether one walk reached every corner (one fan), then chaining its
/// two boundary edges, if any; false, changing nothing, if the walk cannot tell.
bool walk_single_fan(const Star& s, const EdgesAtVertex& edges, std::vector<std::pair<int, int>>& chains) {
  if (!(edges.simple && (edges.alone == 0 || edges.alone == 2))) return false;
  const int degree = s.degree;
  int reached = 1, c = 0, forward_end = -1, backward_end = -1;
  for (; reached <= degree; ++reached) {
    if (s.size_of(2 * c) == 1) {
      forward_end = 2 * c;
      break;
    }
    c = s.partner(2 * c) / 2;
    if (c == 0) break;
  }
  if (forward_end >= 0) {
    for (c = 0; reached <= degree; ++reached) {
      if (s.size_of(2 * c + 1) == 1) {
        backward_end = 2 * c + 1;
        break;
      }
      c = s.partner(2 * c + 1) / 2;
    }
  }
  const bool walked = reached == degree && (edges.alone == 0) == (forward_end < 0);
  if (walked && forward_end >= 0)
    chains.emplace_back(s.boundary_half_edge(forward_end), s.boundary_half_edge(backward_end));
  return walked;
}

/// The general case of the fan pass: corners sharing an edge are in the same
/// fan; counts the vertex as non-manifold in r if it has several fans, and
/// chains the boundary edges of each fan to its first one. fan and
/// fan_boundary are scratch space.
void split_fans(const Star& s, UnionFind& fan, std::vector<int>& fan_boundary, MeshReport& r,
                std::vector<std::pair<int, int>>& chains) {
  const int degree = s.degree, entries = s.entries();
  fan.reset(static_cast<std::size_t>(degree));
  for (int e = 0; e < entries; ++e) fan.unite(e / 2, at(s.link.leader, e) / 2);
  std::size_t fans = 0;
  for (int i = 0; i < degree; ++i) fans += fan.find(i) == i;
  if (fans > 1) ++r.non_manifold_vertices;
  fan_boundary.assign(static_cast<std::size_t>(degree), -1);
  for (int e = 0; e < entries; ++e) {
    if (s.size_of(e) != 1) continue;
    int& chain = fan_boundary[static_cast<std::size_t>(fan.find(e / 2))];
    if (chain < 0)
      chain = s.boundary_half_edge(e);
    else
      chains.emplace_back(chain, s.boundary_half_edge(e));
  }
}

/// Counts into r the faces whose lowest vertex is the star's that are
/// duplicates: an earlier face on one of their edges there has the same two
/// other vertices.
void count_duplicate_faces(const Star& s, MeshReport& r) {
  const Link& link = s.link;
  const Corner* corner = s.corner;
  for (int i = 0; i < s.degree; ++i) {
    const int out = corner[i].out, in = corner[i].in, f = corner[i].half_edge / 3;
    if (out < s.self || in < s.self) continue;
    for (int x = at(link.leader, 2 * i); x >= 0; x = at(link.next, x)) {
      const int j = x / 2;
      const int other = at(link.w, (x & 1) ? 2 * j : 2 * j + 1);  // corner j's vertex that is not `out`
      if (corner[j].half_edge / 3 < f && other == in) {
        ++r.duplicate_faces;
        break;
      }
    }
  }
}

/// The number of boundary loops: classes of the boundary half-edges joined by
/// chains. Sorts `boundary`.
std::size_t count_boundary_loops(std::vector<int>& boundary, const std::vector<std::pair<int, int>>& chains) {
  std::sort(boundary.begin(), boundary.end());
  UnionFind loops(boundary.size());
  auto boundary_index = [&](int half_edge) {
    return static_cast<int>(std::lower_bound(boundary.begin(), boundary.end(), half_edge) - boundary.begin());
  };
  for (const auto& [a, b] : chains) loops.unite(boundary_index(a), boundary_index(b));
  std::size_t count = 0;
  for (std::size_t i = 0; i < boundary.size(); ++i) count += loops.find(static_cast<int>(i)) == static_cast<int>(i);
  return count;
}

/// Edge and fan pass, vertex by vertex over its link (see Link): one face on
/// an edge makes it a boundary edge, two an interior one (consistent if one
/// runs out and one in), more a non-manifold one. Each edge is counted at its
/// lower end. Corners sharing an edge are in the same fan; boundary edges at
/// v are chained to the first boundary edge of their fan, and the chains,
/// joined over all vertices, are the boundary loops. A boundary edge is named
/// by its one half-edge (3f + k runs from corner k of face f to corner k + 1).
/// Fills the edge, fan, duplicate-face and loop counts of r.
void check_links(const std::vector<int>& first, const std::vector<Corner>& corners, MeshReport& r) {
  const std::size_t nv = first.size() - 2;
  Link link(nv);
  UnionFind fan;                            // over the corners of v; reused
  std::vector<int> fan_boundary;            // per fan root: a boundary half-edge of it, or -1
  std::vector<int> boundary;                // every boundary half-edge, once
  std::vector<std::pair<int, int>> chains;  // boundary half-edges adjacent in a loop
  for (std::size_t v = 0; v < nv; ++v) {
    const int begin = first[v], degree = first[v + 1] - begin;
    if (degree == 0) continue;
    const int self = static_cast<int>(v);
    const Corner* corner = corners.data() + begin;
    link.w.clear();
    for (int i = 0; i < degree; ++i) {
      link.w.push_back(corner[i].out);
      link.w.push_back(corner[i].in);
    }
    link.group(self);
    const Star star{self, corner, degree, link};
    const EdgesAtVertex edges = count_edges(star, r, boundary);
    if (!walk_single_fan(star, edges, chains)) split_fans(star, fan, fan_boundary, r, chains);
    count_duplicate_faces(star, r);
  }
  r.boundary_loops += count_boundary_loops(boundary, chains);
}

}  // namespace

MeshReport check_mesh(const TriMesh& mesh) {
  check_indices(mesh);
  const auto nv = static_cast<std::size_t>(mesh.V.rows());
  MeshReport r;
  r.vertices = nv;
  r.faces = static_cast<std::size_t>(mesh.F.rows());
  check_vertices(mesh.V, r);
  r.duplicate_vertices += count_duplicate_vertices(mesh);
  // Corners of proper faces per vertex, in first[v + 2] and then, after the
  // prefix sum and bucket_corners(), as the bucket bounds [first[v], first[v + 1]).
  std::vector<char> used(nv, 0);
  std::vector<int> first(nv + 2, 0);
  UnionFind vertex_sets(nv);
  check_faces(mesh, r, used, first, vertex_sets);
  count_components(used, vertex_sets, r);
  std::partial_sum(first.begin(), first.end(), first.begin());
  const std::vector<Corner> corners = bucket_corners(mesh.F, first);
  check_links(first, corners, r);
  return r;
}

std::string MeshReport::size_problem() const {
  std::ostringstream s;
  s << "size " << size() << " (bounding box diagonal) outside " << kMinSize << " .. " << kMaxSize
    << ", where areas overflow or underflow; scale the mesh";
  return s.str();
}

std::vector<std::string> MeshReport::problems() const {
  std::vector<std::string> out;
  if (faces == 0) out.push_back("no faces");
  if (nonfinite_vertices > 0)
    out.push_back(counted(nonfinite_vertices, "vertex", "vertices") + " with NaN or infinite coordinates");
  if (!size_in_range()) out.push_back(size_problem());
  if (components > 1) out.push_back(counted(components, "connected component", "connected components"));
  if (non_manifold_edges > 0) out.push_back(counted(non_manifold_edges, "non-manifold edge", "non-manifold edges"));
  if (non_manifold_vertices > 0)
    out.push_back(counted(non_manifold_vertices, "non-manifold vertex", "non-manifold vertices"));
  if (inconsistent_edges > 0)
    out.push_back(counted(inconsistent_edges, "edge", "edges") + " with inconsistent orientation");
  if (faces > 0 && closed() && non_manifold_edges == 0 && inconsistent_edges == 0 && signed_volume < 0)
    out.push_back("faces point inward (negative volume)");
  if (degenerate_faces > 0) out.push_back(counted(degenerate_faces, "degenerate face", "degenerate faces"));
  if (duplicate_faces > 0) out.push_back(counted(duplicate_faces, "duplicate face", "duplicate faces"));
  if (duplicate_vertices > 0) out.push_back(counted(duplicate_vertices, "duplicate vertex", "duplicate vertices"));
  if (isolated_vertices > 0) out.push_back(counted(isolated_vertices, "isolated vertex", "isolated vertices"));
  return out;
}

namespace {

TriMesh with_faces(const Vertices& V, const std::vector<Face>& faces) {
  TriMesh m;
  m.V = V;
  m.F.resize(static_cast<Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) m.F(static_cast<Index>(f), c) = faces[f][static_cast<std::size_t>(c)];
  return m;
}

/// Counts what CGAL's soup orientation does, for the notes. CGAL takes the
/// visitor by value, hence the pointers to the counts.
struct OrientationVisitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor {
  std::vector<char>* reversed = nullptr;
  std::size_t* duplicated = nullptr;
  void polygon_orientation_reversed(std::size_t p) { (*reversed)[p] ^= 1; }
  void duplicated_vertex(std::size_t, std::size_t) { ++*duplicated; }
};

/// Makes orientation consistent and splits non-manifold edges and vertices
/// (CGAL duplicates the vertices there, appending them to V). reversed[f]
/// flips for every face CGAL turned over; returns the number of new vertices.
std::size_t orient(TriMesh& work, std::vector<char>& reversed) {
  std::vector<Point> points(static_cast<std::size_t>(work.V.rows()));
  for (Index v = 0; v < work.V.rows(); ++v) points[static_cast<std::size_t>(v)] = to_point(work.V, static_cast<int>(v));
  std::vector<std::array<std::size_t, 3>> polygons(static_cast<std::size_t>(work.F.rows()));
  for (Index f = 0; f < work.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      polygons[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = static_cast<std::size_t>(work.F(f, c));
  std::size_t duplicated = 0;
  OrientationVisitor visitor;
  visitor.reversed = &reversed;
  visitor.duplicated = &duplicated;
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
  const Index old_rows = work.V.rows();
  work.V.conservativeResize(static_cast<Index>(points.size()), 3);
  for (std::size_t v = static_cast<std::size_t>(old_rows); v < points.size(); ++v)
    work.V.row(static_cast<Index>(v)) << points[v].x(), points[v].y(), points[v].z();
  for (std::size_t f = 0; f < polygons.size(); ++f)
    for (int c = 0; c < 3; ++c)
      work.F(static_cast<Index>(f), c) = static_cast<int>(polygons[f][static_cast<std::size_t>(c)]);
  return duplicated;
}

struct ComponentChoice {
  std::size_t components = 0, kept_faces = 0, total_faces = 0;
};

/// Keeps the largest component (most faces; ties to the lowest vertex
/// index), and reversed[] in step with the faces.
ComponentChoice keep_largest_component(TriMesh& work, std::vector<char>& reversed) {
  const auto nv = static_cast<std::size_t>(work.V.rows());
  UnionFind sets(nv);
  for (Index f = 0; f < work.F.rows(); ++f) {
    sets.unite(work.F(f, 0), work.F(f, 1));
    sets.unite(work.F(f, 0), work.F(f, 2));
  }
  std::vector<std::size_t> size(nv, 0);  // faces per component, indexed by its root
  std::vector<char> used(nv, 0);
  for (Index f = 0; f < work.F.rows(); ++f) {
    ++size[static_cast<std::size_t>(sets.find(work.F(f, 0)))];
    for (int c = 0; c < 3; ++c) used[static_cast<std::size_t>(work.F(f, c))] = 1;
  }
  // Visiting vertices in order meets each component first at its lowest
  // vertex, so keeping only strictly larger ones leaves ties to the lowest.
  std::vector<char> seen(nv, 0);
  std::size_t count = 0;
  int best = -1;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const int root = sets.find(static_cast<int>(v));
    if (seen[static_cast<std::size_t>(root)]) continue;
    seen[static_cast<std::size_t>(root)] = 1;
    ++count;
    if (best < 0 || size[static_cast<std::size_t>(root)] > size[static_cast<std::size_t>(best)]) best = root;
  }
  const auto total = static_cast<std::size_t>(work.F.rows());
  if (count <= 1) return {count, total, total};
  std::vector<Face> kept;
  std::vector<char> kept_reversed;
  for (Index f = 0; f < work.F.rows(); ++f)
    if (sets.find(work.F(f, 0)) == best) {
      kept.push_back(face_at(work.F, f));
      kept_reversed.push_back(reversed[static_cast<std::size_t>(f)]);
    }
  work = with_faces(work.V, kept);
  reversed.swap(kept_reversed);
  return {count, kept.size(), total};
}

// GCC 12 reports a false -Warray-bounds inside Surface_mesh::clear() once it
// is inlined here (a known GCC issue, not a bug in CGAL or in this code).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
/// Removes zero-area faces with CGAL, which collapses or flips edges rather
/// than cutting holes. Needs an edge- and vertex-manifold, oriented mesh.
/// Returns false (leaving `work` alone) if CGAL cannot take the mesh.
bool remove_zero_area_faces(TriMesh& work) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<std::array<std::size_t, 3>> polygons(static_cast<std::size_t>(work.F.rows()));
  for (Index f = 0; f < work.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      polygons[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = static_cast<std::size_t>(work.F(f, c));
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  std::vector<Point> points(static_cast<std::size_t>(work.V.rows()));
  for (Index v = 0; v < work.V.rows(); ++v) points[static_cast<std::size_t>(v)] = to_point(work.V, static_cast<int>(v));
  SurfaceMesh sm;
  // Isolated vertices are inserted too, so vertex i of sm is vertex i of work.
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  if (sm.number_of_vertices() != points.size()) return false;
  PMP::remove_degenerate_faces(sm);
  // Surviving vertices in their old order (the removed ones were merged).
  std::vector<int> index(sm.num_vertices(), -1);
  std::vector<Eigen::RowVector3d> rows;
  for (auto v : sm.vertices()) {
    index[v.idx()] = static_cast<int>(rows.size());
    const Point& p = sm.point(v);
    rows.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<Face> faces;
  faces.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    Face t{};
    int c = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) t[static_cast<std::size_t>(c++)] = index[v.idx()];
    faces.push_back(t);
  }
  work.V.resize(static_cast<Index>(rows.size()), 3);
  for (std::size_t v = 0; v < rows.size(); ++v) work.V.row(static_cast<Index>(v)) = rows[v];
  work = with_faces(work.V, faces);
  return true;
}
#pragma GCC diagnostic pop

/// Drops the vertices no face uses, keeping the others in order.
void compact(TriMesh& work) {
  std::vector<int> index(static_cast<std::size_t>(work.V.rows()), -1);
  for (Index f = 0; f < work.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) index[static_cast<std::size_t>(work.F(f, c))] = 0;
  int next = 0;
  for (int& i : index)
    if (i == 0) i = next++;
  Vertices V(next, 3);
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] >= 0) V.row(index[v]) = work.V.row(static_cast<Index>(v));
  for (Index f = 0; f < work.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) work.F(f, c) = index[static_cast<std::size_t>(work.F(f, c))];
  work.V.swap(V);
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : separator) + part;
  return out;
}

/// The problems check_mesh() finds in a mesh to repair. Throws InvalidInput
/// for a mesh no repair can fix (no faces, non-finite coordinates, a size
/// out of range), and with options.strict for any problem.
std::vector<std::string> problems_to_repair(const TriMesh& mesh, const RepairOptions& options) {
  if (mesh.F.rows() == 0) throw InvalidInput("mesh has no faces");
  const MeshReport report = check_mesh(mesh);
  if (report.nonfinite_vertices > 0)
    throw InvalidInput("mesh has " + counted(report.nonfinite_vertices, "vertex", "vertices") +
                       " with NaN or infinite coordinates");
  if (!report.size_in_range()) throw InvalidInput("mesh has " + report.size_problem());
  std::vector<std::string> problems = report.problems();
  if (!problems.empty() && options.strict) throw InvalidInput("mesh has problems (strict): " + join(problems, "; "));
  return problems;
}

/// Step 1: rep[v], the vertex v merges onto (see merge_representatives),
/// with a note if any merge.
std::vector<int> merge_duplicate_vertices(const TriMesh& mesh, std::vector<std::string>& notes) {
  std::vector<int> rep = merge_representatives(mesh);
  std::size_t merged = 0;
  for (std::size_t v = 0; v < rep.size(); ++v) merged += rep[v] != static_cast<int>(v);
  if (merged > 0) notes.push_back("merged " + counted(merged, "duplicate vertex", "duplicate vertices"));
  return rep;
}

/// Step 2, faces: mesh's faces with their corners mapped through rep, less
/// those with a repeated corner and repeats of an earlier face's vertex set
/// (in either orientation), in order, with a note for each kind removed.
std::vector<Face> proper_unique_faces(const TriMesh& mesh, const std::vector<int>& rep,
                                      std::vector<std::string>& notes) {
  std::vector<Face> faces;
  std::vector<std::pair<Face, std::size_t>> keyed;
  std::size_t repeated = 0;
  for (Index f = 0; f < mesh.F.rows(); ++f) {
    Face t = face_at(mesh.F, f);
    for (int& v : t) v = rep[static_cast<std::size_t>(v)];
    if (!is_proper(t)) {
      ++repeated;
      continue;
    }
    Face key = t;
    std::sort(key.begin(), key.end());
    keyed.emplace_back(key, faces.size());
    faces.push_back(t);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> drop(faces.size(), 0);
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < keyed.size(); ++i)
    if (keyed[i].first == keyed[i - 1].first) {
      drop[keyed[i].second] = 1;  // the sort put the earliest face of the set first
      ++duplicates;
    }
  if (repeated > 0) notes.push_back("removed " + counted(repeated, "face", "faces") + " with a repeated corner");
  if (duplicates > 0) notes.push_back("removed " + counted(duplicates, "duplicate face", "duplicate faces"));
  std::vector<Face> unique;
  unique.reserve(faces.size() - duplicates);
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (!drop[f]) unique.push_back(faces[f]);
  return unique;
}

/// Step 2, vertices: a note for the vertices that neither `faces` use nor were
/// merged onto another (compact() removes them at the end).
void note_unused_vertices(const std::vector<int>& rep, const std::vector<Face>& faces,
                          std::vector<std::string>& notes) {
  std::vector<char> used(rep.size(), 0);
  for (const Face& t : faces)
    for (int v : t) used[static_cast<std::size_t>(v)] = 1;
  std::size_t unused = 0;
  for (std::size_t v = 0; v < rep.size(); ++v) unused += !used[v] && rep[v] == static_cast<int>(v);
  if (unused > 0) notes.push_back("removed " + counted(unused, "unused vertex", "unused vertices"));
}

/// Steps 3 and 4, once: makes orientation consistent and splits non-manifold
/// edges and vertices if needed, then keeps the largest component, with
/// notes. Returns how many faces end up reversed (the orientation most of
/// them had wins).
std::size_t orient_and_keep_largest(TriMesh& work, std::vector<std::string>& notes) {
  std::vector<char> reversed(static_cast<std::size_t>(work.F.rows()), 0);
  MeshReport now = check_mesh(work);
  if (now.non_manifold_edges > 0 || now.non_manifold_vertices > 0 || now.inconsistent_edges > 0) {
    const std::size_t split = orient(work, reversed);
    if (split > 0)
      notes.push_back("split non-manifold edges and vertices by duplicating " + counted(split, "vertex", "vertices"));
    now.components = 0;  // splitting may have separated parts
  }
  if (now.components != 1) {
    const ComponentChoice choice = keep_largest_component(work, reversed);
    if (choice.components > 1)
      notes.push_back("kept the largest of " + std::to_string(choice.components) + " components (" +
                      std::to_string(choice.kept_faces) + " of " + std::to_string(choice.total_faces) + " faces)");
  }
  // CGAL propagates orientation from each component's first face; keep the
  // orientation most of the faces had instead.
  std::size_t flipped = static_cast<std::size_t>(std::count(reversed.begin(), reversed.end(), 1));
  if (2 * flipped > reversed.size()) {
    for (Index f = 0; f < work.F.rows(); ++f) std::swap(work.F(f, 1), work.F(f, 2));
    flipped = reversed.size() - flipped;
  }
  return flipped;
}

/// Step 5's fallback: cuts out the zero-area faces (`degenerate` of them, for
/// the note), leaving a tiny hole. Throws InvalidInput if no face is left.
void cut_out_zero_area_faces(TriMesh& work, std::size_t degenerate, std::vector<std::string>& notes) {
  std::vector<Face> nondegenerate;
  for (Index f = 0; f < work.F.rows(); ++f) {
    const Face t = face_at(work.F, f);
    if (!CGAL::collinear(to_point(work.V, t[0]), to_point(work.V, t[1]), to_point(work.V, t[2])))
      nondegenerate.push_back(t);
  }
  if (nondegenerate.empty()) throw InvalidInput("mesh has only zero-area faces");
  notes.push_back("cut out " + counted(degenerate, "zero-area face", "zero-area faces") +
                  " that could not be collapsed");
  work = with_faces(work.V, nondegenerate);
}

/// Steps 3-5: orientation and manifoldness, the largest component, then
/// zero-area faces. Should CGAL fail to remove some zero-area faces they are
/// cut out and steps 3-4 run again on what is left. Returns the faces
/// reversed in all. Throws InvalidInput if nothing or no clean mesh is left.
std::size_t orient_and_remove_zero_area_faces(TriMesh& work, std::vector<std::string>& notes) {
  std::size_t total_reversed = 0;
  bool tried_cgal = false;
  for (int pass = 0;; ++pass) {
    if (pass == 4) throw InvalidInput("mesh could not be repaired (zero-area faces keep coming back)");
    total_reversed += orient_and_keep_largest(work, notes);
    const MeshReport now = check_mesh(work);
    if (now.degenerate_faces == 0) break;
    if (!tried_cgal) {
      tried_cgal = true;
      if (remove_zero_area_faces(work)) {
        // Collapsing a mesh whose every face is flat leaves nothing.
        if (work.F.rows() == 0) throw InvalidInput("mesh has only zero-area faces");
        notes.push_back("removed " + counted(now.degenerate_faces, "zero-area face", "zero-area faces") +
                        " by collapsing or flipping edges");
        continue;
      }
    }
    cut_out_zero_area_faces(work, now.degenerate_faces, notes);
  }
  return total_reversed;
}

/// Step 6: drops unused vertices, then reverses every face of a closed mesh
/// with a negative signed volume, with a note.
void orient_outward(TriMesh& work, std::vector<std::string>& notes) {
  compact(work);
  const MeshReport final_report = check_mesh(work);
  if (final_report.closed() && final_report.signed_volume < 0) {
    for (Index f = 0; f < work.F.rows(); ++f) std::swap(work.F(f, 1), work.F(f, 2));
    notes.push_back("reversed all faces to point outward (the signed volume was negative)");
  }
}

}  // namespace

RepairResult repair_mesh(const TriMesh& mesh, const RepairOptions& options) {
  if (problems_to_repair(mesh, options).empty()) return {mesh, {}};
  RepairResult result;
  std::vector<std::string>& notes = result.notes;
  const std::vector<int> rep = merge_duplicate_vertices(mesh, notes);
  const std::vector<Face> faces = proper_unique_faces(mesh, rep, notes);
  TriMesh work = with_faces(mesh.V, faces);
  if (faces.empty()) throw InvalidInput("mesh has no faces left after removing degenerate and duplicate faces");
  note_unused_vertices(rep, faces, notes);
  const std::size_t total_reversed = orient_and_remove_zero_area_faces(work, notes);
  if (total_reversed > 0)
    notes.push_back("reversed " + counted(total_reversed, "face", "faces") + " to make the orientation consistent");
  orient_outward(work, notes);
  result.mesh = std::move(work);
  return result;
}

}  // namespace isc
