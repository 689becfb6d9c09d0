#include "isc/spectral/wks.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "isc/core/exceptions.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/mesh_hks.h"
#include "support/shapes.h"

namespace isc {
namespace {

double relative_spread(const Eigen::VectorXd& column) {
  return (column.maxCoeff() - column.minCoeff()) / column.cwiseAbs().maxCoeff();
}

TEST(Wks, MatchesTheFormulaOnAKnownSpectrum) {
  // λ = 0 (skipped), 1 and e: log energies 0 and 1; with N = 2 the energies
  // are 0 and 1 / 1.02, σ = 6 / 1.02.
  Spectrum s;
  s.values = Eigen::Vector3d(0.0, 1.0, std::exp(1.0));
  s.vectors.resize(2, 3);
  s.vectors << 0.5, 1.0, 2.0, 0.5, -3.0, 0.0;
  WksOptions options;
  options.energies = 2;
  const std::vector<double> e = wks_energies(s, options);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0], 0.0);
  EXPECT_DOUBLE_EQ(e[1], 1.0 / 1.02);
  const double sigma = 6.0 / 1.02;
  const Eigen::MatrixXd w = wave_kernel_signature(s, options);
  ASSERT_EQ(w.rows(), 2);
  ASSERT_EQ(w.cols(), 2);
  for (int j = 0; j < 2; ++j) {
    const double a = std::exp(-e[j] * e[j] / (2 * sigma * sigma));
    const double b = std::exp(-(e[j] - 1.0) * (e[j] - 1.0) / (2 * sigma * sigma));
    EXPECT_NEAR(w(0, j), (1.0 * a + 4.0 * b) / (a + b), 1e-14);
    EXPECT_NEAR(w(1, j), (9.0 * a + 0.0 * b) / (a + b), 1e-14);
  }
}

TEST(Wks, EnergiesSpanTheSpectrumAsTheAuthorsCodeDoes) {
  const Spectrum s = mesh_spectrum(test::bumpy_torus(24, 10), {LaplacianKind::Cotan, {40}});
  const std::vector<double> e = wks_energies(s);
  ASSERT_EQ(e.size(), 100u);
  EXPECT_NEAR(e.front(), std::log(s.values[1]), 1e-12);
  EXPECT_NEAR(e.back(), std::log(s.values[39]) / 1.02, 1e-12);
  for (std::size_t j = 1; j < e.size(); ++j) EXPECT_NEAR(e[j] - e[j - 1], e[1] - e[0], 1e-12);
}

TEST(Wks, EveryColumnIntegratesToOne) {
  // The φ_k are M-orthonormal and the weights of each energy sum to 1 (C_e),
  // so Σ_x M(x) WKS(x, e) = 1 for every energy.
  const TriMesh mesh = test::bumpy_torus(24, 10);
  const Eigen::VectorXd M = laplacian(mesh, LaplacianKind::Cotan).M;
  const Eigen::MatrixXd w = wave_kernel_signature(mesh_spectrum(mesh, {LaplacianKind::Cotan, {40}}));
  ASSERT_EQ(w.cols(), 100);
  for (Eigen::Index j = 0; j < w.cols(); ++j) EXPECT_NEAR(M.dot(w.col(j)), 1.0, 1e-9);
}

TEST(Wks, IsNearlyConstantOnASphere) {
  // 25 eigenpairs: the complete eigenspaces of degree 0 to 4, whose Σ φ² is
  // the same at every point of a round sphere (the icosphere's 2562 vertices
  // keep each cluster of eigenvalues tight). A torus is far from that.
  const Eigen::MatrixXd sphere = wave_kernel_signature(mesh_spectrum(test::icosphere(4), {LaplacianKind::Cotan, {25}}));
  const Eigen::MatrixXd torus =
      wave_kernel_signature(mesh_spectrum(test::bumpy_torus(24, 10), {LaplacianKind::Cotan, {25}}));
  double worst_sphere = 0.0, worst_torus = 0.0;
  for (Eigen::Index j = 0; j < sphere.cols(); ++j) {
    worst_sphere = std::max(worst_sphere, relative_spread(sphere.col(j)));
    worst_torus = std::max(worst_torus, relative_spread(torus.col(j)));
  }
  EXPECT_LT(worst_sphere, 0.03);
  EXPECT_GT(worst_torus, 0.5);
}

TEST(Wks, AgreesWithADenseDecompositionOfASmallMesh) {
  const TriMesh mesh = test::bumpy_torus(12, 6);  // 72 vertices
  const Laplacian L = laplacian(mesh, LaplacianKind::Cotan);
  const int k = 30;
  const Eigen::MatrixXd W = Eigen::MatrixXd(L.W);
  const Eigen::MatrixXd M = L.M.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(W, M);
  ASSERT_EQ(dense.info(), Eigen::Success);
  const Eigen::VectorXd lambda = dense.eigenvalues().head(k);
  const Eigen::MatrixXd phi = dense.eigenvectors().leftCols(k);
  // The authors' recipe, straight: skip λ_1 = 0, N = 100 energies from
  // log λ_2 to log λ_k / 1.02, σ = 6 increments.
  const int n = 100;
  const double lo = std::log(lambda[1]), hi = std::log(lambda[k - 1]) / 1.02;
  const double sigma = 6.0 * (hi - lo) / (n - 1);
  Eigen::MatrixXd expected(mesh.V.rows(), n);
  for (int j = 0; j < n; ++j) {
    const double e = lo + (hi - lo) * j / (n - 1);
    double c = 0.0;
    for (int i = 1; i < k; ++i)
      c += std::exp(-(e - std::log(lambda[i])) * (e - std::log(lambda[i])) / (2 * sigma * sigma));
    for (Eigen::Index x = 0; x < mesh.V.rows(); ++x) {
      double sum = 0.0;
      for (int i = 1; i < k; ++i)
        sum += phi(x, i) * phi(x, i) *
               std::exp(-(e - std::log(lambda[i])) * (e - std::log(lambda[i])) / (2 * sigma * sigma));
      expected(x, j) = sum / c;
    }
  }
  const Eigen::MatrixXd got = wave_kernel_signature(mesh_spectrum(mesh, {LaplacianKind::Cotan, {k}}));
  ASSERT_EQ(got.rows(), expected.rows());
  ASSERT_EQ(got.cols(), expected.cols());
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-7 * expected.cwiseAbs().maxCoeff());
}

TEST(Wks, NeverNaNWhenTheGaussianIsNarrowBesideTheGaps) {
  // σ far below the gaps of a 3-eigenvalue spectrum: exp(−d²/2σ²) underflows
  // for every eigenvalue at most energies, yet the ratio is well defined.
  Spectrum s;
  s.values = Eigen::Vector3d(0.0, 1.0, 1e6);
  s.vectors = Eigen::Matrix3d::Identity();
  WksOptions options;
  options.variance = 1e-3;
  const Eigen::MatrixXd w = wave_kernel_signature(s, options);
  EXPECT_TRUE(w.allFinite());
  EXPECT_DOUBLE_EQ(w(1, 0), 1.0);   // e_1 = log λ_2: all weight on φ_2
  EXPECT_DOUBLE_EQ(w(2, 99), 1.0);  // e_N near log λ_3
}

TEST(Wks, RefusesTooFewEigenpairsAndBadOptions) {
  const Spectrum s = mesh_spectrum(test::icosphere(2), {LaplacianKind::Cotan, {2}});  // λ = 0 and one positive
  try {
    wave_kernel_signature(s);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 positive eigenvalues"), std::string::npos) << e.what();
  }
  EXPECT_THROW(wave_kernel_signature(Spectrum{}), InvalidInput);
  const Spectrum ok = mesh_spectrum(test::icosphere(2), {LaplacianKind::Cotan, {20}});
  EXPECT_THROW(wave_kernel_signature(ok, WksOptions{1, 6.0}), InvalidInput);
  EXPECT_THROW(wave_kernel_signature(ok, WksOptions{100, 0.0}), InvalidInput);
  EXPECT_THROW(wave_kernel_signature(ok, WksOptions{100, std::nan("")}), InvalidInput);
  // Equal positive eigenvalues above 1: log λ_max / 1.02 falls below
  // log λ_min, an empty range of energies.
  Spectrum flat;
  flat.values = Eigen::Vector3d(0.0, 2.0, 2.0);
  flat.vectors = Eigen::Matrix3d::Identity();
  EXPECT_THROW(wave_kernel_signature(flat), InvalidInput);
}

}  // namespace
}  // namespace isc
