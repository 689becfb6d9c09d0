#include "isc/descriptor/global_descriptor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "isc/core/exceptions.h"

namespace isc {

std::vector<float> shape_dna(const Eigen::VectorXd& eigenvalues, int count) {
  if (count < 1) throw InvalidInput("shape-DNA: count must be at least 1");
  const double top = eigenvalues.size() > 0 ? eigenvalues.maxCoeff() : 0.0;
  std::vector<double> logs;
  for (Eigen::Index k = 1; k < eigenvalues.size() && static_cast<int>(logs.size()) < count; ++k)
    if (std::isfinite(eigenvalues[k]) && eigenvalues[k] > 1e-12 * top) logs.push_back(std::log(eigenvalues[k]));
  if (logs.size() < 2)
    throw InvalidInput("shape-DNA: the spectrum has " + std::to_string(logs.size()) +
                       " usable non-zero eigenvalues, at least 2 are needed");
  double mean = 0.0;
  for (double v : logs) mean += v;
  mean /= static_cast<double>(logs.size());
  std::vector<float> out;
  out.reserve(logs.size());
  for (double v : logs) out.push_back(static_cast<float>(v - mean));
  return out;
}

namespace {

/// The surface's quadrature points (three per face, at (4a + b + c) / 6 and
/// its turns), their weights (a third of their face's area), the total area,
/// the area-weighted centre and the mean distance ρ of the surface from it.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  double area = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double rho = 0.0;
};

SurfaceSamples surface_samples(const TriMesh& mesh) {
  const auto n = mesh.V.rows();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= n)
        throw InvalidInput("shell harmonics: face " + std::to_string(f) + " refers to vertex " +
                           std::to_string(mesh.F(f, k)) + " (" + std::to_string(n) + " vertices)");
  const std::size_t count = 3 * static_cast<std::size_t>(mesh.F.rows());
  SurfaceSamples s;
  s.points.reserve(count);
  s.weights.reserve(count);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    const Eigen::Vector3d at[3] = {(4 * a + b + c) / 6, (a + 4 * b + c) / 6, (a + b + 4 * c) / 6};
    for (const Eigen::Vector3d& p : at) {
      s.points.push_back(p);
      s.weights.push_back(third);
      s.centre += third * p;
    }
    s.area += 3 * third;
  }
  if (!(s.area > 0.0) || !std::isfinite(s.area)) throw InvalidInput("shell harmonics: the surface has no area");
  s.centre /= s.area;
  for (std::size_t i = 0; i < count; ++i) s.rho += s.weights[i] * (s.points[i] - s.centre).norm();
  s.rho /= s.area;
  if (!(s.rho > 0.0) || !std::isfinite(s.rho)) throw InvalidInput("shell harmonics: the surface's points all coincide");
  return s;
}

}  // namespace

std::vector<float> shell_harmonics(const TriMesh& mesh, int shells, int bands) {
  if (shells < 1 || bands < 1) throw InvalidInput("shell harmonics: shells and bands must be at least 1");
  const SurfaceSamples surface = surface_samples(mesh);
  const std::vector<Eigen::Vector3d>& points = surface.points;
  const std::vector<double>& weights = surface.weights;
  const double area = surface.area, rho = surface.rho;
  const Eigen::Vector3d& centre = surface.centre;
  const std::size_t count = points.size();

  // re + i·im at cell (s · bands + l) · bands + m: Σ_p w_ps y_lm(θ_p) e^{i m φ_p}
  // for m ≥ 0, y_lm(θ) = Y_lm(θ, 0); each m < 0 has the modulus of −m.
  const auto at_lm = [bands](int l, int m) { return static_cast<std::size_t>(l * bands + m); };
  const auto cells =
      static_cast<std::size_t>(shells) * static_cast<std::size_t>(bands) * static_cast<std::size_t>(bands);
  std::vector<double> re(cells, 0.0), im(cells, 0.0);
  std::vector<double> y(static_cast<std::size_t>(bands) * static_cast<std::size_t>(bands));
  std::vector<double> cos_m(static_cast<std::size_t>(bands), 0.0), sin_m(static_cast<std::size_t>(bands), 0.0);
  cos_m[0] = 1.0;
  // y_lm = a_lm (cos θ y_{l−1,m} − b_lm y_{l−2,m}) for l ≥ m + 2.
  std::vector<double> recurrence_a(y.size(), 0.0), recurrence_b(y.size(), 0.0);
  for (int l = 2; l < bands; ++l)
    for (int m = 0; m + 2 <= l; ++m) {
      const double l2 = static_cast<double>(l) * l, m2 = static_cast<double>(m) * m, k2 = (l - 1.0) * (l - 1.0);
      recurrence_a[at_lm(l, m)] = std::sqrt((4 * l2 - 1) / (l2 - m2));
      recurrence_b[at_lm(l, m)] = std::sqrt((k2 - m2) / (4 * k2 - 1));
    }
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d x = (points[i] - centre) / rho;
    const double r = x.norm();
    const double w = weights[i] / area;
    // The shells whose middles r lies between, and the share of the outer.
    const double at = std::clamp(r / kHarmonicRange * shells - 0.5, 0.0, shells - 1.0);
    const int inner = std::min(static_cast<int>(at), shells - 1);
    const double outer_share = at - inner;
    // A point at the centre has no direction: it counts in degree 0 only.
    const int top = r > 0.0 ? bands : 1;
    // y_lm = Y_lm(θ, 0) by the three-term recurrences of the orthonormal
    // associated Legendre functions in cos θ and sin θ, and e^{i m φ} by
    // powers of e^{i φ}: no trigonometric call.
    const double rxy = std::hypot(x.x(), x.y());
    const double cos_theta = r > 0.0 ? x.z() / r : 1.0, sin_theta = r > 0.0 ? rxy / r : 0.0;
    const double cos_phi = rxy > 0.0 ? x.x() / rxy : 1.0, sin_phi = rxy > 0.0 ? x.y() / rxy : 0.0;
    for (int m = 1; m < top; ++m) {
      const auto k = static_cast<std::size_t>(m);
      cos_m[k] = cos_m[k - 1] * cos_phi - sin_m[k - 1] * sin_phi;
      sin_m[k] = sin_m[k - 1] * cos_phi + cos_m[k - 1] * sin_phi;
    }
    y[0] = 0.5 / std::sqrt(M_PI);
    for (int m = 0; m < top; ++m) {
      if (m > 0) y[at_lm(m, m)] = -std::sqrt((2.0 * m + 1) / (2.0 * m)) * sin_theta * y[at_lm(m - 1, m - 1)];
      if (m + 1 < top) y[at_lm(m + 1, m)] = std::sqrt(2.0 * m + 3) * cos_theta * y[at_lm(m, m)];
      for (int l = m + 2; l < top; ++l)
        y[at_lm(l, m)] = recurrence_a[at_lm(l, m)] *
                         (cos_theta * y[at_lm(l - 1, m)] - recurrence_b[at_lm(l, m)] * y[at_lm(l - 2, m)]);
    }
    for (const auto& [shell, share] : {std::pair{inner, 1.0 - outer_share}, std::pair{inner + 1, outer_share}}) {
      if (shell >= shells || share == 0.0) continue;
      const double ws = w * share;
      for (int l = 0; l < top; ++l)
        for (int m = 0; m <= l; ++m) {
          const std::size_t cell = static_cast<std::size_t>(shell) * bands * bands + at_lm(l, m);
          const double v = ws * y[at_lm(l, m)];
          re[cell] += v * cos_m[static_cast<std::size_t>(m)];
          im[cell] += v * sin_m[static_cast<std::size_t>(m)];
        }
    }
  }
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(shells) * static_cast<std::size_t>(bands));
  for (int s = 0; s < shells; ++s)
    for (int l = 0; l < bands; ++l) {
      double energy = 0.0;
      for (int m = 0; m <= l; ++m) {
        const std::size_t cell = static_cast<std::size_t>(s) * bands * bands + at_lm(l, m);
        energy += (m == 0 ? 1.0 : 2.0) * (re[cell] * re[cell] + im[cell] * im[cell]);
      }
      out.push_back(static_cast<float>(std::sqrt(energy)));
    }
  return out;
}

double shape_dna_distance(const GlobalDescriptor& a, const GlobalDescriptor& b) {
  const std::size_t m = std::min(a.shape_dna.size(), b.shape_dna.size());
  if (m == 0) throw InvalidInput("shape-DNA distance: a profile is empty");
  double s = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double e = static_cast<double>(a.shape_dna[k]) - b.shape_dna[k];
    s += e * e;
  }
  return std::sqrt(s);
}

double harmonics_distance(const GlobalDescriptor& a, const GlobalDescriptor& b) {
  if (a.harmonics.empty() || a.harmonics.size() != b.harmonics.size())
    throw InvalidInput("shell harmonics distance: " + std::to_string(a.harmonics.size()) + " and " +
                       std::to_string(b.harmonics.size()) + " values");
  double s = 0.0;
  for (std::size_t k = 0; k < a.harmonics.size(); ++k) {
    const double e = static_cast<double>(a.harmonics[k]) - b.harmonics[k];
    s += e * e;
  }
  return std::sqrt(s);
}

}  // namespace isc
