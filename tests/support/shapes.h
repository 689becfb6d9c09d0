#pragma once
// Procedural test shapes with known geometry.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "isc/core/mesh.h"

namespace isc::test {

/// Icosahedron subdivided `levels` times, projected to the sphere of radius
/// `radius`: 10·4^levels + 2 vertices, closed, genus 0, outward normals.
inline TriMesh icosphere(int levels, double radius = 1.0) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    next.reserve(f.size() * 4);
    for (const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f.swap(next);
  }
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  mesh.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = radius * v[i].transpose();
  for (std::size_t i = 0; i < f.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
  return mesh;
}

/// Torus with major radius R and minor radius r, nu × nv quads split into
/// triangles: nu·nv vertices, closed, genus 1, outward normals.
inline TriMesh torus(int nu, int nv, double R = 1.0, double r = 0.35) {
  TriMesh mesh;
  mesh.V.resize(nu * nv, 3);
  mesh.F.resize(2 * nu * nv, 3);
  const double two_pi = 2.0 * M_PI;
  for (int i = 0; i < nu; ++i) {
    const double u = two_pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double w = two_pi * j / nv;
      mesh.V.row(i * nv + j) << (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
          r * std::sin(w);
    }
  }
  int k = 0;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j;
      const int c = ((i + 1) % nu) * nv + (j + 1) % nv, d = i * nv + (j + 1) % nv;
      mesh.F.row(k++) << a, b, c;
      mesh.F.row(k++) << a, c, d;
    }
  }
  return mesh;
}

/// Unit square [0,1]² in the z = 0 plane, n × n quads split into triangles
/// (an open mesh with one boundary loop).
inline TriMesh grid(int n) {
  TriMesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 3);
  mesh.F.resize(2 * n * n, 3);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) mesh.V.row(i * (n + 1) + j) << double(j) / n, double(i) / n, 0.0;
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.F.row(k++) << a, b, c;
      mesh.F.row(k++) << a, c, d;
    }
  return mesh;
}

/// A random rotation, translation and uniform scale applied to every vertex.
inline TriMesh rigid_motion(const TriMesh& mesh, unsigned seed, double scale = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  const Eigen::Vector3d shift(normal(rng), normal(rng), normal(rng));
  TriMesh out = mesh;
  for (Eigen::Index i = 0; i < out.V.rows(); ++i)
    out.V.row(i) = (scale * (q * mesh.V.row(i).transpose()) + shift).transpose();
  return out;
}

/// The least Euclidean distance from `p` to a row of `V`, by brute force:
/// what a nearest-vertex search is checked against.
inline double nearest_distance(const Eigen::RowVector3d& p, const Vertices& V) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index v = 0; v < V.rows(); ++v) best = std::min(best, (V.row(v) - p).norm());
  return best;
}

/// The same mesh with vertices renumbered by a random permutation.
/// perm[old] = new.
inline TriMesh renumber(const TriMesh& mesh, unsigned seed, std::vector<int>* perm_out = nullptr) {
  std::vector<int> perm(mesh.V.rows());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  TriMesh out;
  out.V.resize(mesh.V.rows(), 3);
  out.F.resize(mesh.F.rows(), 3);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) out.V.row(perm[i]) = mesh.V.row(i);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) out.F(f, c) = perm[mesh.F(f, c)];
  if (perm_out) *perm_out = perm;
  return out;
}

/// Both meshes in one, b's vertices after a's (its faces renumbered).
inline TriMesh join(const TriMesh& a, const TriMesh& b) {
  TriMesh both;
  both.V.resize(a.V.rows() + b.V.rows(), 3);
  both.V << a.V, b.V;
  both.F.resize(a.F.rows() + b.F.rows(), 3);
  both.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return both;
}

/// A closed tetrahedron on the origin and the unit points, faces outward.
inline TriMesh tetrahedron() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

/// torus(nu, nv) with bumps of three and five waves, so that no two points
/// look alike to the ISC-HKS descriptor. It keeps the mirror symmetry
/// z → −z, and the bumps keep it exactly symmetric under the half turn
/// (x, y, z) → (−x, y, −z): match it to a renumbered copy of itself and
/// either answer is as good.
inline TriMesh bumpy_torus(int nu, int nv) {
  TriMesh mesh = torus(nu, nv);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const double x = mesh.V(i, 0), y = mesh.V(i, 1);
    mesh.V.row(i) *= 1.0 + 0.08 * std::sin(3.0 * std::atan2(y, x)) + 0.03 * std::cos(5.0 * x);
  }
  return mesh;
}

/// bumpy_torus(nu, nv) with every coordinate moved by up to ±0.01 (a fixed
/// pseudo-random sequence, so that no two edge collapses, samples or bins
/// tie) and rounded to a multiple of 2^-20: a move by any multiple of 2^-20
/// up to 2^30 is then exact, as is a scaling by a power of two.
inline TriMesh dyadic_lumpy_torus(int nu, int nv) {
  TriMesh mesh = bumpy_torus(nu, nv);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index i = 0; i < mesh.V.size(); ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
    const double unit = static_cast<double>(state >> 11) * 0x1p-53;   // [0, 1)
    mesh.V.data()[i] = std::ldexp(std::round(std::ldexp(mesh.V.data()[i] + 0.02 * (unit - 0.5), 20)), -20);
  }
  return mesh;
}

/// An egg stretched along x (icosphere(3), 642 vertices), symmetric under
/// x → −x and under nothing else: the only isometries are the identity and
/// that mirror, so a map that preserves orientation is unique.
inline TriMesh mirror_symmetric_egg() {
  TriMesh mesh = icosphere(3);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    const double x = mesh.V(i, 0), y = mesh.V(i, 1), z = mesh.V(i, 2);
    const double s = 1.0 + 0.3 * y + 0.25 * z * z * z + 0.2 * x * x;
    mesh.V.row(i) << 1.6 * x * s, y * s, 0.8 * z * s;
  }
  return mesh;
}

/// Two components: the unit icosphere(2) (162 vertices) and, 5 units along
/// x, a sphere of radius 0.3 (icosphere(1), 42 vertices).
inline TriMesh two_spheres() {
  TriMesh small = icosphere(1, 0.3);
  small.V.rowwise() += Eigen::RowVector3d(5, 0, 0);
  return join(icosphere(2), small);
}

/// A closed cone of height 1 over the unit disc: apex, `rings` rings of
/// `segments` vertices down its side, the base a fan around its centre
/// (rings·segments + 2 vertices, 2·rings·segments faces). Its side is flat,
/// where exact geodesics keep every window alive: their cost per source
/// grows far faster than on a curved shape.
inline TriMesh closed_cone(int rings, int segments) {
  TriMesh mesh;
  const int n = rings * segments + 2;
  mesh.V.resize(n, 3);
  mesh.V.row(0) << 0, 0, 1;
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const double t = static_cast<double>(r) / rings, a = 2 * M_PI * k / segments;
      mesh.V.row(1 + (r - 1) * segments + k) << t * std::cos(a), t * std::sin(a), 1 - t;
    }
  mesh.V.row(n - 1) << 0, 0, 0;
  std::vector<Eigen::Vector3i> faces;
  for (int k = 0; k < segments; ++k) faces.emplace_back(0, 1 + k, 1 + (k + 1) % segments);
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const int a = 1 + (r - 1) * segments, b = 1 + r * segments, k1 = (k + 1) % segments;
      faces.emplace_back(a + k, b + k, b + k1);
      faces.emplace_back(a + k, b + k1, a + k1);
    }
  const int last = 1 + (rings - 1) * segments;
  for (int k = 0; k < segments; ++k) faces.emplace_back(n - 1, last + (k + 1) % segments, last + k);
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return mesh;
}

}  // namespace isc::test
