#include "isc/spectral/hks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace isc {
namespace {

/// A torus with its vertices moved slightly off the surface, so that no
/// eigenvalue is multiple: a truncation at k that splits a multiple
/// eigenvalue would make the signature depend on the solver's basis.
TriMesh bumpy_torus(int nu, int nv) {
  TriMesh mesh = test::torus(nu, nv);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    mesh.V.row(i) *= 1.0 + 0.03 * std::sin(3.1 * i) + 0.02 * std::cos(1.7 * mesh.V(i, 0));
  return mesh;
}

Spectrum torus_spectrum(const TriMesh& mesh, int k = 60) {
  SpectrumOptions options;
  options.k = k;
  return spectrum(laplacian(mesh, LaplacianKind::Cotan), options);
}

TEST(Hks, MatchesTheFormulaOnAKnownSpectrum) {
  Spectrum s;
  s.values = Eigen::Vector2d(0.0, 2.0);
  s.vectors.resize(3, 2);
  s.vectors << 0.5, 1.0, 0.5, -2.0, 0.5, 0.0;
  const Eigen::MatrixXd h = heat_kernel_signature(s, std::vector<double>{0.5, 1.0});
  ASSERT_EQ(h.rows(), 3);
  ASSERT_EQ(h.cols(), 2);
  EXPECT_DOUBLE_EQ(h(0, 0), 0.25 + std::exp(-1.0));
  EXPECT_DOUBLE_EQ(h(1, 0), 0.25 + 4.0 * std::exp(-1.0));
  EXPECT_DOUBLE_EQ(h(2, 1), 0.25);
  EXPECT_DOUBLE_EQ(h(1, 1), 0.25 + 4.0 * std::exp(-2.0));
}

TEST(Hks, InvariantUnderRigidMotion) {
  const TriMesh mesh = bumpy_torus(30, 12);
  const TriMesh moved = test::rigid_motion(mesh, 3);
  const HksOptions options = hks_options_from_string("log");
  const Eigen::MatrixXd a = heat_kernel_signature(torus_spectrum(mesh), options);
  const Eigen::MatrixXd b = heat_kernel_signature(torus_spectrum(moved), options);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7 * a.cwiseAbs().maxCoeff());
}

TEST(Hks, FollowsAVertexRenumbering) {
  const TriMesh mesh = bumpy_torus(28, 11);
  std::vector<int> perm;
  const TriMesh renumbered = test::renumber(mesh, 11, &perm);
  const HksOptions options = hks_options_from_string("log");
  const Eigen::MatrixXd a = heat_kernel_signature(torus_spectrum(mesh), options);
  const Eigen::MatrixXd b = heat_kernel_signature(torus_spectrum(renumbered), options);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    worst = std::max(worst, (a.row(i) - b.row(perm[i])).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-7 * a.cwiseAbs().maxCoeff());
}

TEST(Hks, SeedPresetScalesEachColumnToUnitRange) {
  // Not a grid torus: it is vertex-transitive under the graph Laplacian, so
  // its HKS is constant and only round-off varies. A 30 × 30 grid has a
  // boundary and λ_2 ≈ (π/30)², so even at t = 1000 the heat has not fully
  // diffused (e^−11 relative variation).
  const TriMesh mesh = test::grid(30);
  SpectrumOptions options;
  options.k = 40;
  const Spectrum s = spectrum(laplacian(mesh, LaplacianKind::Graph), options);
  const Eigen::MatrixXd h = heat_kernel_signature(s, HksOptions{HksPreset::Seed, 100, {}});
  ASSERT_EQ(h.cols(), 10);
  for (Eigen::Index j = 0; j < h.cols(); ++j) {
    // Every column varies, so it spans exactly [0, 1].
    EXPECT_DOUBLE_EQ(h.col(j).minCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(h.col(j).maxCoeff(), 1.0);
  }
}

TEST(Hks, SeedPresetNeverGivesNaNWhenHeatHasDiffused) {
  // On a large cotangent eigenvalue scale every seed time is "infinite": all
  // columns are constant, and must come out as zeros, not 0/0.
  const TriMesh mesh = test::icosphere(2, 0.01);
  const Eigen::MatrixXd h = heat_kernel_signature(torus_spectrum(mesh, 20), HksOptions{HksPreset::Seed, 100, {}});
  EXPECT_TRUE(h.allFinite());
  EXPECT_EQ(h.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Hks, LogPresetTimesAndHeatTraceNormalization) {
  const TriMesh mesh = test::torus(30, 12);
  const Spectrum s = torus_spectrum(mesh);
  HksOptions options = hks_options_from_string("log");
  const std::vector<double> t = hks_times(s, options);
  ASSERT_EQ(t.size(), 100u);
  EXPECT_NEAR(t.front(), 4.0 * std::log(10.0) / s.values[s.values.size() - 1], 1e-12 * t.front());
  EXPECT_NEAR(t.back(), 4.0 * std::log(10.0) / s.values[1], 1e-12 * t.back());
  EXPECT_NEAR(t[1] / t[0], t[99] / t[98], 1e-9);
  // Σ_x M(x) h_t(x) = Σ_i exp(−λ_i t) because the φ_i are M-orthonormal, so
  // after dividing by the heat trace every column integrates to 1.
  const Eigen::VectorXd M = laplacian(mesh, LaplacianKind::Cotan).M;
  const Eigen::MatrixXd h = heat_kernel_signature(s, options);
  for (Eigen::Index j = 0; j < h.cols(); ++j) EXPECT_NEAR(M.dot(h.col(j)), 1.0, 1e-8);
}

TEST(Hks, ParsesTimeLists) {
  const HksOptions o = hks_options_from_string("10,20.5,1e3");
  EXPECT_EQ(o.preset, HksPreset::Explicit);
  EXPECT_EQ(o.times, (std::vector<double>{10.0, 20.5, 1000.0}));
  EXPECT_EQ(hks_options_from_string("seed").preset, HksPreset::Seed);
  const HksOptions log10 = hks_options_from_string("log:10");
  EXPECT_EQ(log10.preset, HksPreset::Log);
  EXPECT_EQ(log10.count, 10);
  EXPECT_EQ(hks_options_from_string("log").count, 100);
  for (auto preset : {HksPreset::Seed, HksPreset::Log, HksPreset::Explicit})
    EXPECT_EQ(from_string<HksPreset>(to_string(preset)), preset);
  EXPECT_THROW(from_string<HksPreset>("bogus"), InvalidInput);
  for (const char* bad :
       {"", "fast", "10,,20", "10,-1", "1,nan", "3x", "0", "log:", "log:0", "log:-3", "log:2.5", "log:10x"})
    EXPECT_THROW(hks_options_from_string(bad), InvalidInput) << bad;
}

TEST(Hks, TruncationKIsTheFirstNegligibleTerm) {
  const Eigen::VectorXd lambda = (Eigen::VectorXd(5) << 0.0, 1.0, 2.0, 10.0, 20.0).finished();
  // exp(−λ t) < 1e-6 needs λ t > 13.8: with t = 1 that is λ = 20 (k = 5).
  EXPECT_EQ(hks_truncation_k(lambda, 1.0), 5);
  EXPECT_EQ(hks_truncation_k(lambda, 2.0), 4);  // 10·2 = 20 > 13.8
  EXPECT_EQ(hks_truncation_k(lambda, 0.1), 5);  // none small enough: all of them
}

TEST(Hks, AutomaticKIsTheSmallestWithNegligibleTruncation) {
  const TriMesh mesh = bumpy_torus(30, 12);  // 360 vertices
  for (auto kind : {LaplacianKind::Graph, LaplacianKind::IntrinsicCotan}) {
    const Laplacian L = laplacian(mesh, kind);
    SpectrumOptions full;
    full.k = 360;
    full.solver = EigenSolverKind::Dense;
    const Spectrum all = spectrum(L, full);
    // A time at which about a tenth of the spectrum matters.
    const double t_min = 13.9 / all.values[36];
    const Spectrum s = spectrum_for_hks(L, t_min, SpectrumOptions{});
    const int expected = hks_truncation_k(all.values, t_min);
    ASSERT_EQ(s.values.size(), expected) << to_string(kind);
    EXPECT_LT(std::exp(-s.values[expected - 1] * t_min), 1e-6);
    EXPECT_GE(std::exp(-s.values[expected - 2] * t_min), 1e-6);
    EXPECT_LT((s.values - all.values.head(expected)).cwiseAbs().maxCoeff(), 1e-9 * all.values[expected]);
  }
  // Times so short that no k is enough.
  EXPECT_THROW(spectrum_for_hks(laplacian(mesh, LaplacianKind::Graph), 1e-6, SpectrumOptions{}), InvalidInput);
}

}  // namespace
}  // namespace isc
