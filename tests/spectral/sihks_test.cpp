#include "isc/spectral/sihks.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "isc/core/exceptions.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/mesh_hks.h"
#include "support/shapes.h"

namespace isc {
namespace {

TriMesh scaled(const TriMesh& mesh, double factor) {
  TriMesh out = mesh;
  out.V *= factor;
  return out;
}

double max_relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    worst = std::max(worst, (a.col(j) - b.col(j)).cwiseAbs().maxCoeff() / a.col(j).cwiseAbs().maxCoeff());
  return worst;
}

TEST(Sihks, TimesFollowThePapersGrid) {
  const Spectrum s = mesh_spectrum(test::bumpy_torus(24, 10), {LaplacianKind::Cotan, {40}});
  const std::vector<double> t = sihks_times(s);
  ASSERT_EQ(t.size(), 385u);  // τ = 1, 1 + 1/16, …, 25
  EXPECT_NEAR(t.front(), 0.01 / s.values[39], 1e-12 * t.front());
  EXPECT_NEAR(t.back() / t.front(), std::pow(2.0, 24.0), 1e-6);
  EXPECT_NEAR(t[1] / t[0], std::pow(2.0, 1.0 / 16), 1e-12);
  SihksOptions paper;
  paper.time_unit = 1.0;
  const std::vector<double> literal = sihks_times(s, paper);
  EXPECT_DOUBLE_EQ(literal.front(), 2.0);
  EXPECT_DOUBLE_EQ(literal.back(), std::pow(2.0, 25.0));
  EXPECT_EQ(scale_invariant_hks(s).cols(), 6);
}

TEST(Sihks, IsNearlyConstantOnASphere) {
  // 25 eigenpairs: the complete eigenspaces of degree 0 to 4 (see wks_test.cpp).
  const Eigen::MatrixXd sphere = scale_invariant_hks(mesh_spectrum(test::icosphere(4), {LaplacianKind::Cotan, {25}}));
  const Eigen::MatrixXd torus =
      scale_invariant_hks(mesh_spectrum(test::bumpy_torus(24, 10), {LaplacianKind::Cotan, {25}}));
  double worst_sphere = 0.0, worst_torus = 0.0;
  for (Eigen::Index j = 0; j < sphere.cols(); ++j) {
    const auto spread = [](const Eigen::VectorXd& c) {
      return (c.maxCoeff() - c.minCoeff()) / c.cwiseAbs().maxCoeff();
    };
    worst_sphere = std::max(worst_sphere, spread(sphere.col(j)));
    worst_torus = std::max(worst_torus, spread(torus.col(j)));
  }
  EXPECT_LT(worst_sphere, 0.03);
  EXPECT_GT(worst_torus, 0.2);
}

TEST(Sihks, UniformScaleLeavesItUnchangedButNotTheHks) {
  const TriMesh mesh = test::bumpy_torus(24, 10);
  const Spectrum a = mesh_spectrum(mesh, {LaplacianKind::Cotan, {40}});
  const Spectrum b = mesh_spectrum(scaled(mesh, 3.0), {LaplacianKind::Cotan, {40}});
  EXPECT_LT(max_relative_difference(scale_invariant_hks(a), scale_invariant_hks(b)), 1e-7);
  // The HKS at the same times is another function altogether.
  const std::vector<double> times = sihks_times(a);
  const std::vector<double> some = {times[100], times[200], times[300]};
  EXPECT_GT(max_relative_difference(heat_kernel_signature(a, some), heat_kernel_signature(b, some)), 0.5);
}

TEST(Sihks, DftRemovesTheShiftOfThePapersFixedGrid) {
  // With the paper's times t = 2^τ the scaled shape's log-HKS is the
  // original's shifted by 2 log_2(β) in τ: 32 samples for β = 2. A mesh
  // large enough that the whole diffusion lies inside the window for both
  // sizes (λ_max t_1 ≈ 1e-3, λ_2 t_n near 100).
  const TriMesh mesh = scaled(test::bumpy_torus(24, 10), 300.0);
  SihksOptions paper;
  paper.time_unit = 1.0;
  const Spectrum a = mesh_spectrum(mesh, {LaplacianKind::Cotan, {40}}),
                 b = mesh_spectrum(scaled(mesh, 2.0), {LaplacianKind::Cotan, {40}});
  ASSERT_LT(a.values[39] * 2.0, 2e-3);
  ASSERT_GT(b.values[1] * std::pow(2.0, 25.0), 50.0);
  EXPECT_LT(max_relative_difference(scale_invariant_hks(a, paper), scale_invariant_hks(b, paper)), 2e-3);
  // Without the DFT the log-HKS derivative would differ: check the shift is
  // real by comparing the HKS at the paper's times.
  const std::vector<double> t = sihks_times(a, paper);
  EXPECT_GT(max_relative_difference(heat_kernel_signature(a, t), heat_kernel_signature(b, t)), 0.5);
}

TEST(Sihks, AgreesWithADenseDecompositionOfASmallMesh) {
  const TriMesh mesh = test::bumpy_torus(12, 6);  // 72 vertices
  const Laplacian L = laplacian(mesh, LaplacianKind::Cotan);
  const int k = 30;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Eigen::MatrixXd(L.W),
                                                                  Eigen::MatrixXd(L.M.asDiagonal()));
  ASSERT_EQ(dense.info(), Eigen::Success);
  const Eigen::VectorXd lambda = dense.eigenvalues().head(k).cwiseMax(0.0);
  const Eigen::MatrixXd phi = dense.eigenvectors().leftCols(k);
  // The paper's recipe, straight: t_j = u 2^(1 + j/16), j = 0 … 384, with
  // u 2 = 0.01 / λ_k; log h; forward differences over 1/16; |DFT| of the 384
  // differences at frequencies 0 … 5.
  const int n = 385, m = n - 1, frequencies = 6;
  const double u = 0.01 / (lambda[k - 1] * 2.0);
  Eigen::MatrixXd expected(mesh.V.rows(), frequencies);
  for (Eigen::Index x = 0; x < mesh.V.rows(); ++x) {
    std::vector<double> log_h(n);
    for (int j = 0; j < n; ++j) {
      const double t = u * std::pow(2.0, 1.0 + j / 16.0);
      double h = 0.0;
      for (int i = 0; i < k; ++i) h += phi(x, i) * phi(x, i) * std::exp(-lambda[i] * t);
      log_h[j] = std::log(h);
    }
    for (int w = 0; w < frequencies; ++w) {
      std::complex<double> sum = 0.0;
      for (int j = 0; j < m; ++j) sum += (log_h[j + 1] - log_h[j]) * 16.0 * std::polar(1.0, -2.0 * M_PI * w * j / m);
      expected(x, w) = std::abs(sum);
    }
  }
  const Eigen::MatrixXd got = scale_invariant_hks(mesh_spectrum(mesh, {LaplacianKind::Cotan, {k}}));
  ASSERT_EQ(got.rows(), expected.rows());
  ASSERT_EQ(got.cols(), expected.cols());
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.cwiseAbs().maxCoeff());
}

TEST(Sihks, RefusesTooFewEigenpairsAndBadOptions) {
  Spectrum one;
  one.values = Eigen::VectorXd::Zero(1);
  one.vectors = Eigen::MatrixXd::Ones(3, 1);
  try {
    scale_invariant_hks(one);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 eigenpairs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(scale_invariant_hks(Spectrum{}), InvalidInput);
  const Spectrum s = mesh_spectrum(test::icosphere(2), {LaplacianKind::Cotan, {20}});
  const auto with = [](auto change) {
    SihksOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.frequencies = 0; })), InvalidInput);
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.frequencies = 194; })), InvalidInput);
  EXPECT_EQ(scale_invariant_hks(s, with([](SihksOptions& o) { o.frequencies = 193; })).cols(), 193);
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.alpha = 1.0; })), InvalidInput);
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.tau_step = 0.7; })), InvalidInput);
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.tau_last = o.tau_first; })), InvalidInput);
  EXPECT_THROW(scale_invariant_hks(s, with([](SihksOptions& o) { o.time_unit = -1.0; })), InvalidInput);
}

TEST(Sihks, NeverNaNWhereTheHeatKernelVanishes) {
  // A vertex on which every eigenvector is 0: h = 0 there, log h undefined.
  Spectrum s;
  s.values = Eigen::Vector2d(0.0, 1.0);
  s.vectors.resize(2, 2);
  s.vectors << 1.0, 1.0, 0.0, 0.0;
  EXPECT_THROW(scale_invariant_hks(s), SolverError);
}

}  // namespace
}  // namespace isc
