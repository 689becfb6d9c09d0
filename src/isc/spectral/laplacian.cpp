#include "isc/spectral/laplacian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

/// Lengths of the three edges of every face: column c is the edge opposite
/// corner c, i.e. from corner c+1 to corner c+2.
using FaceLengths = Eigen::Matrix<double, Eigen::Dynamic, 3>;

FaceLengths face_lengths(const TriMesh& mesh) {
  FaceLengths L(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      L(f, c) = (mesh.V.row(mesh.F(f, (c + 1) % 3)) - mesh.V.row(mesh.F(f, (c + 2) % 3))).norm();
  return L;
}

/// Area from edge lengths (Kahan's stable form of Heron's formula). Lengths
/// that violate the triangle inequality give 0.
double triangle_area(double a, double b, double c) {
  std::array<double, 3> s = {a, b, c};
  std::sort(s.begin(), s.end(), std::greater<>());  // s[0] >= s[1] >= s[2]
  const double p = (s[0] + (s[1] + s[2])) * (s[2] - (s[0] - s[1])) * (s[2] + (s[0] - s[1])) * (s[0] + (s[1] - s[2]));
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

/// Cotangent of the angle opposite edge a in a triangle with edges a, b, c
/// and area `area`: (b² + c² − a²) / (4 area).
double cot_opposite(double a, double b, double c, double area) { return (b * b + c * c - a * a) / (4.0 * area); }

/// Assembles W (cotangent stiffness) and the mixed Voronoi mass from per-face
/// edge lengths, so the extrinsic and intrinsic operators share one formula.
void cotan_from_lengths(int n, const Faces& F, const FaceLengths& L, Eigen::SparseMatrix<double>& W,
                        Eigen::VectorXd& M) {
  Triplets triplets;
  triplets.reserve(static_cast<std::size_t>(F.rows()) * 12);
  M = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double area = triangle_area(L(f, 0), L(f, 1), L(f, 2));
    if (!(area > 0.0))
      throw InvalidInput("laplacian: face " + std::to_string(f) + " has zero area (repair the mesh first)");
    std::array<double, 3> cot;
    for (int c = 0; c < 3; ++c) cot[c] = cot_opposite(L(f, c), L(f, (c + 1) % 3), L(f, (c + 2) % 3), area);
    for (int c = 0; c < 3; ++c) {
      // The edge opposite corner c joins corners c+1 and c+2.
      const int i = F(f, (c + 1) % 3), j = F(f, (c + 2) % 3);
      const double w = 0.5 * cot[c];
      triplets.emplace_back(i, j, -w);
      triplets.emplace_back(j, i, -w);
      triplets.emplace_back(i, i, w);
      triplets.emplace_back(j, j, w);
    }
    // Meyer et al. 2003, mixed area: the Voronoi part for non-obtuse
    // triangles, else half the area to the obtuse corner, a quarter to each
    // of the others.
    int obtuse = -1;
    for (int c = 0; c < 3; ++c)
      if (cot[c] < 0.0) obtuse = c;
    for (int c = 0; c < 3; ++c) {
      const int v = F(f, c);
      if (obtuse < 0) {
        // Edges at corner c: opposite corners c+1 (length L(c+1)) and c+2.
        const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        M[v] += (L(f, c1) * L(f, c1) * cot[c1] + L(f, c2) * L(f, c2) * cot[c2]) / 8.0;
      } else {
        M[v] += (c == obtuse) ? area / 2.0 : area / 4.0;
      }
    }
  }
  W.resize(n, n);
  W.setFromTriplets(triplets.begin(), triplets.end());
  W.makeCompressed();
}

// ---------------------------------------------------------------------------
// Intrinsic Delaunay triangulation by edge flips (Bobenko & Springborn 2007,
// Fisher et al. 2006). The connectivity is a corner table: halfedge 3f + c
// runs from corner c to corner c+1 of face f; twin[h] is the opposite
// halfedge (or -1 on the boundary); len[h] is the intrinsic length.
// ---------------------------------------------------------------------------
class IntrinsicTriangulation {
 public:
  explicit IntrinsicTriangulation(const TriMesh& mesh) : F_(mesh.F) {
    const auto nh = static_cast<std::size_t>(F_.rows()) * 3;
    twin_.assign(nh, -1);
    len_.resize(nh);
    std::unordered_map<long long, int> open;  // directed key (from, to) -> halfedge
    open.reserve(nh);
    const long long n = mesh.V.rows();
    for (int h = 0; h < static_cast<int>(nh); ++h) {
      const int a = tail(h), b = head(h);
      len_[h] = (mesh.V.row(a) - mesh.V.row(b)).norm();
      auto it = open.find(static_cast<long long>(b) * n + a);
      if (it != open.end() && twin_[it->second] < 0) {
        twin_[h] = it->second;
        twin_[it->second] = h;
        open.erase(it);
      } else if (!open.emplace(static_cast<long long>(a) * n + b, h).second) {
        throw InvalidInput(
            "laplacian idt: mesh is not edge-manifold or not consistently oriented "
            "(repair the mesh first)");
      }
    }
    mollify();
  }

  /// Flips every edge that is not locally Delaunay until none is left.
  /// Returns the number of flips.
  long long make_delaunay() {
    std::deque<int> queue;
    std::vector<char> queued(len_.size(), 0);
    for (int h = 0; h < static_cast<int>(len_.size()); ++h)
      if (twin_[h] > h) {
        queue.push_back(h);
        queued[h] = 1;
      }
    long long flips = 0;
    // Every flip strictly lowers the Dirichlet energy, so this terminates; the
    // cap only guards against floating-point cycling on cocircular quads.
    const long long cap = 100LL * static_cast<long long>(len_.size()) + 1000;
    while (!queue.empty() && flips < cap) {
      const int h = queue.front();
      queue.pop_front();
      queued[h] = 0;
      const int t = twin_[h];
      if (t < 0 || is_delaunay(h)) continue;
      if (!flip(h)) continue;
      ++flips;
      // The four outer edges of the quad may no longer be Delaunay.
      const int f0 = h / 3, f1 = t / 3;
      for (int e : {3 * f0, 3 * f0 + 1, 3 * f0 + 2, 3 * f1, 3 * f1 + 1, 3 * f1 + 2}) {
        const int rep = twin_[e] >= 0 ? std::min(e, twin_[e]) : e;
        if (twin_[rep] >= 0 && !queued[rep]) {
          queue.push_back(rep);
          queued[rep] = 1;
        }
      }
    }
    return flips;
  }

  const Faces& faces() const { return F_; }

  FaceLengths lengths() const {
    FaceLengths L(F_.rows(), 3);
    for (Eigen::Index f = 0; f < F_.rows(); ++f)
      for (int c = 0; c < 3; ++c) L(f, c) = len_[static_cast<std::size_t>(3 * f + (c + 1) % 3)];
    return L;
  }

 private:
  static int next(int h) { return (h % 3 == 2) ? h - 2 : h + 1; }
  static int prev(int h) { return (h % 3 == 0) ? h + 2 : h - 1; }
  int tail(int h) const { return F_(h / 3, h % 3); }
  int head(int h) const { return F_(h / 3, (h % 3 + 1) % 3); }

  /// Sharp & Crane 2020: lengthen every edge by the same δ so that each
  /// triangle satisfies the triangle inequality with a margin; δ = 0 for any
  /// mesh whose triangles are not (nearly) degenerate.
  void mollify() {
    double mean = 0.0;
    for (double l : len_) mean += l;
    mean /= static_cast<double>(len_.size());
    const double eps = 1e-6 * mean;
    double delta = 0.0;
    for (std::size_t f = 0; f < len_.size() / 3; ++f)
      for (int c = 0; c < 3; ++c) {
        const double a = len_[3 * f + c], b = len_[3 * f + (c + 1) % 3], d = len_[3 * f + (c + 2) % 3];
        delta = std::max(delta, eps - (b + d - a));
      }
    if (delta > 0.0)
      for (double& l : len_) l += delta;
  }

  /// Angle sum test: cot α + cot β ≥ 0, with α, β opposite the edge.
  bool is_delaunay(int h) const {
    const int t = twin_[h];
    return cot_opposite_edge(h) + cot_opposite_edge(t) >= -1e-12;
  }

  double cot_opposite_edge(int h) const {
    const double a = len_[h], b = len_[next(h)], c = len_[prev(h)];
    const double area = triangle_area(a, b, c);
    return area > 0.0 ? cot_opposite(a, b, c, area) : -1e300;
  }

  /// Flips the edge of halfedge h (faces f0 = (a, b, c) and f1 = (b, a, d))
  /// into the edge c–d: f0 becomes (a, d, c) and f1 becomes (d, b, c).
  bool flip(int h) {
    const int t = twin_[h];
    const int f0 = h / 3, f1 = t / 3;
    if (f0 == f1) return false;
    const int hn = next(h), hp = prev(h), tn = next(t), tp = prev(t);
    const int a = tail(h), b = head(h), c = tail(hp), d = tail(tp);
    if (c == d) return false;
    // Lay the quad out in the plane: a at the origin, b on the x axis, c
    // above and d below; the new edge is |c − d|.
    const double lab = len_[h];
    const double lbc = len_[hn], lca = len_[hp], lad = len_[tn], ldb = len_[tp];
    const double cx = (lab * lab + lca * lca - lbc * lbc) / (2.0 * lab);
    const double cy = std::sqrt(std::max(0.0, lca * lca - cx * cx));
    const double dx = (lab * lab + lad * lad - ldb * ldb) / (2.0 * lab);
    const double dy = -std::sqrt(std::max(0.0, lad * lad - dx * dx));
    const double lcd = std::hypot(cx - dx, cy - dy);
    if (!(lcd > 0.0) || !std::isfinite(lcd)) return false;

    const int o_hn = twin_[hn], o_hp = twin_[hp], o_tn = twin_[tn], o_tp = twin_[tp];
    const double l_hn = lbc, l_hp = lca, l_tn = lad, l_tp = ldb;
    F_.row(f0) << a, d, c;
    F_.row(f1) << d, b, c;
    // f0: (a→d) (d→c) (c→a);  f1: (d→b) (b→c) (c→d).
    set(3 * f0 + 0, o_tn, l_tn);
    set(3 * f0 + 2, o_hp, l_hp);
    set(3 * f1 + 0, o_tp, l_tp);
    set(3 * f1 + 1, o_hn, l_hn);
    twin_[3 * f0 + 1] = 3 * f1 + 2;
    twin_[3 * f1 + 2] = 3 * f0 + 1;
    len_[3 * f0 + 1] = len_[3 * f1 + 2] = lcd;
    return true;
  }

  void set(int h, int outer_twin, double length) {
    twin_[h] = outer_twin;
    if (outer_twin >= 0) twin_[outer_twin] = h;
    len_[h] = length;
  }

  Faces F_;
  std::vector<int> twin_;
  std::vector<double> len_;
};

Laplacian graph_laplacian(const TriMesh& mesh, bool normalized) {
  const auto n = static_cast<int>(mesh.V.rows());
  Triplets adjacency;
  adjacency.reserve(static_cast<std::size_t>(mesh.F.rows()) * 6);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.F(f, c), j = mesh.F(f, (c + 1) % 3);
      adjacency.emplace_back(i, j, 1.0);
      adjacency.emplace_back(j, i, 1.0);
    }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(adjacency.begin(), adjacency.end());
  // Interior edges were added once from each face: reset every entry to 1.
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) it.valueRef() = 1.0;
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) degree[it.row()] += 1.0;

  Laplacian L;
  L.kind = normalized ? LaplacianKind::Normalized : LaplacianKind::Graph;
  Triplets t;
  t.reserve(static_cast<std::size_t>(A.nonZeros()) + static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, normalized ? 1.0 : degree[i]);
  for (Eigen::Index k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
      const auto i = it.row(), j = it.col();
      const double w = normalized ? 1.0 / std::sqrt(degree[i] * degree[j]) : 1.0;
      t.emplace_back(static_cast<int>(i), static_cast<int>(j), -w);
    }
  L.W.resize(n, n);
  L.W.setFromTriplets(t.begin(), t.end());
  L.W.makeCompressed();
  L.M = Eigen::VectorXd::Ones(n);
  return L;
}

}  // namespace

Eigen::VectorXd mixed_voronoi_area(const TriMesh& mesh) {
  require_pipeline_mesh(mesh, "laplacian");
  Eigen::SparseMatrix<double> W;
  Eigen::VectorXd M;
  cotan_from_lengths(static_cast<int>(mesh.V.rows()), mesh.F, face_lengths(mesh), W, M);
  return M;
}

Laplacian laplacian(const TriMesh& mesh, LaplacianKind kind) {
  require_pipeline_mesh(mesh, "laplacian");
  const auto n = static_cast<int>(mesh.V.rows());
  switch (kind) {
    case LaplacianKind::Graph:
      return graph_laplacian(mesh, false);
    case LaplacianKind::Normalized:
      return graph_laplacian(mesh, true);
    case LaplacianKind::Cotan: {
      Laplacian L;
      L.kind = kind;
      cotan_from_lengths(n, mesh.F, face_lengths(mesh), L.W, L.M);
      return L;
    }
    case LaplacianKind::IntrinsicCotan: {
      IntrinsicTriangulation idt(mesh);
      idt.make_delaunay();
      Laplacian L;
      L.kind = kind;
      cotan_from_lengths(n, idt.faces(), idt.lengths(), L.W, L.M);
      return L;
    }
  }
  throw InvalidInput("laplacian: unknown kind");
}

}  // namespace isc
