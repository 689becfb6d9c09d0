#include "isc/spectral/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace isc {
namespace {

void expect_eigenpairs(const Laplacian& L, const Spectrum& s, double tol) {
  const Eigen::MatrixXd& phi = s.vectors;
  // M-orthonormal: φᵀ M φ = I.
  const Eigen::MatrixXd gram = phi.transpose() * L.M.asDiagonal() * phi;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff(), tol);
  // Residual ‖Wφ − λMφ‖ relative to the largest eigenvalue.
  const Eigen::MatrixXd residual = L.W * phi - L.M.asDiagonal() * phi * s.values.asDiagonal();
  const double scale = s.values.maxCoeff() * (L.M.asDiagonal() * phi).cwiseAbs().maxCoeff();
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), tol * scale);
  for (Eigen::Index i = 1; i < s.values.size(); ++i) EXPECT_LE(s.values[i - 1], s.values[i]);
}

TEST(Spectrum, SphereEigenvaluesApproachLTimesLPlusOneOverRSquared) {
  const double R = 2.0;
  const TriMesh mesh = test::icosphere(4, R);  // 2562 vertices
  for (auto kind : {LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan}) {
    SpectrumOptions options;
    // l = 0..5 has 36 eigenvalues; only l <= 4 is checked, so that the
    // cut does not fall inside a multiple eigenvalue (Lanczos may return any
    // subset of a cluster split by k).
    options.k = 36;
    const Spectrum s = spectrum(laplacian(mesh, kind), options);
    EXPECT_NEAR(s.values[0], 0.0, 1e-8);
    int index = 0;
    for (int l = 0; l <= 4; ++l) {
      const double exact = l * (l + 1) / (R * R);
      for (int m = 0; m < 2 * l + 1; ++m, ++index)
        EXPECT_NEAR(s.values[index], exact, 0.01 * exact + 1e-9) << "l = " << l << ", " << to_string(kind);
    }
  }
}

TEST(Spectrum, EigenpairsSatisfyTheGeneralizedProblem) {
  const TriMesh mesh = test::torus(40, 16);
  for (auto kind :
       {LaplacianKind::Graph, LaplacianKind::Normalized, LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan}) {
    const Laplacian L = laplacian(mesh, kind);
    SpectrumOptions options;
    options.k = 60;
    expect_eigenpairs(L, spectrum(L, options), 1e-8);
  }
}

TEST(Spectrum, SpectraAgreesWithDense) {
  const TriMesh mesh = test::torus(30, 14);
  for (auto kind : {LaplacianKind::Graph, LaplacianKind::Normalized, LaplacianKind::Cotan}) {
    const Laplacian L = laplacian(mesh, kind);
    SpectrumOptions options;
    options.k = 80;
    const Spectrum sparse = spectrum(L, options);
    options.solver = EigenSolverKind::Dense;
    const Spectrum dense = spectrum(L, options);
    for (int i = 0; i < options.k; ++i)
      EXPECT_NEAR(sparse.values[i], dense.values[i], 1e-9 * dense.values[options.k - 1]) << to_string(kind);
    expect_eigenpairs(L, dense, 1e-9);
  }
}

TEST(Spectrum, GraphLaplacianNullVectorIsConstant) {
  const TriMesh mesh = test::icosphere(2);
  SpectrumOptions options;
  options.k = 5;
  const Spectrum s = spectrum(laplacian(mesh, LaplacianKind::Graph), options);
  const double c = 1.0 / std::sqrt(static_cast<double>(mesh.V.rows()));
  EXPECT_LT((s.vectors.col(0).array() - c).abs().maxCoeff(), 1e-9);  // sign fixed positive
}

TEST(Spectrum, EigenvaluesScaleWithInverseSquaredSize) {
  const TriMesh small = test::torus(24, 10, 1.0, 0.4);
  const TriMesh big = test::rigid_motion(small, 7, 3.0);
  SpectrumOptions options;
  options.k = 20;
  const Spectrum a = spectrum(laplacian(small, LaplacianKind::Cotan), options);
  const Spectrum b = spectrum(laplacian(big, LaplacianKind::Cotan), options);
  for (int i = 1; i < options.k; ++i) EXPECT_NEAR(b.values[i] * 9.0, a.values[i], 1e-8 * a.values[i]);
}

TEST(Spectrum, IsDeterministic) {
  const TriMesh mesh = test::torus(20, 10);
  const Laplacian L = laplacian(mesh, LaplacianKind::Cotan);
  SpectrumOptions options;
  options.k = 30;
  const Spectrum a = spectrum(L, options);
  const Spectrum b = spectrum(L, options);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.vectors, b.vectors);
}

TEST(Spectrum, RefusesKOutOfRange) {
  const TriMesh mesh = test::icosphere(1);  // 42 vertices
  const Laplacian L = laplacian(mesh, LaplacianKind::Cotan);
  SpectrumOptions options;
  options.k = 300;
  try {
    spectrum(L, options);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "spectrum: k = 300 is out of range: a mesh of 42 vertices allows 1 to 41 eigenpairs with the "
                 "spectra solver");
  }
  options.k = 0;
  EXPECT_THROW(spectrum(L, options), InvalidInput);
  options.k = 42;
  options.solver = EigenSolverKind::Dense;
  EXPECT_EQ(spectrum(L, options).values.size(), 42);
}

TEST(Spectrum, TheDenseSolverRefusesLargeMeshesUpFront) {
  // A path graph's Laplacian of kMaxDenseVertices + 1 vertices: refused
  // before any O(n^3) work, saying what to do instead.
  const int n = kMaxDenseVertices + 1;
  Laplacian L;
  L.kind = LaplacianKind::Graph;
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i + 1 < n; ++i) {
    entries.emplace_back(i, i + 1, -1.0);
    entries.emplace_back(i + 1, i, -1.0);
    entries.emplace_back(i, i, 1.0);
    entries.emplace_back(i + 1, i + 1, 1.0);
  }
  L.W.resize(n, n);
  L.W.setFromTriplets(entries.begin(), entries.end());
  L.M = Eigen::VectorXd::Ones(n);
  SpectrumOptions options;
  options.k = 10;
  options.solver = EigenSolverKind::Dense;
  try {
    spectrum(L, options);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), ("spectrum: the dense solver takes at most " + std::to_string(kMaxDenseVertices) +
                            " vertices (O(n^3): this mesh of " + std::to_string(n) +
                            " would take minutes); use the spectra solver or resample to fewer vertices")
                               .c_str());
  }
  // The iterative solver takes it.
  options.solver = EigenSolverKind::Spectra;
  const Spectrum s = spectrum(L, options);
  ASSERT_EQ(s.values.size(), 10);
  // The path's eigenvalues: 2 − 2 cos(π j / n).
  for (int j = 0; j < 10; ++j) EXPECT_NEAR(s.values[j], 2.0 - 2.0 * std::cos(M_PI * j / n), 1e-9) << j;
}

TEST(Spectrum, ANegativeEigenvalueIsRefusedWithTheCause) {
  // An indefinite "cotangent" operator, as round-off on extreme triangles can
  // produce: the spectrum must be refused, never passed on.
  const int n = 30;
  Laplacian L;
  L.kind = LaplacianKind::Cotan;
  L.W.resize(n, n);
  for (int i = 0; i < n; ++i) L.W.insert(i, i) = i == 0 ? -0.5 : i;
  L.M = Eigen::VectorXd::Ones(n);
  SpectrumOptions options;
  options.k = 5;
  for (auto solver : {EigenSolverKind::Spectra, EigenSolverKind::Dense}) {
    options.solver = solver;
    try {
      spectrum(L, options);
      FAIL() << "no exception";
    } catch (const SolverError& e) {
      EXPECT_NE(std::string(e.what()).find("negative eigenvalue (-0.5)"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'idt'"), std::string::npos) << e.what();
    }
  }
}

TEST(Spectrum, KOneIsTheZeroEigenvalueAtAnyScale) {
  // With k = 1 the largest eigenvalue found is the zero one, a round-off
  // sized ±1e-17: a sign test relative to it alone refused such meshes at
  // random as "negative". Closed meshes of several sizes, every operator,
  // both solvers.
  for (const TriMesh& shape : {test::icosphere(2), test::torus(24, 10)}) {
    for (const double scale : {1e-6, 1.0, 1e6}) {
      const TriMesh mesh = test::rigid_motion(shape, 7, scale);
      for (auto kind :
           {LaplacianKind::Graph, LaplacianKind::Normalized, LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan}) {
        const Laplacian L = laplacian(mesh, kind);
        SpectrumOptions one, two;
        one.k = 1;
        two.k = 2;
        for (auto solver : {EigenSolverKind::Spectra, EigenSolverKind::Dense}) {
          one.solver = two.solver = solver;
          const std::string what = to_string(kind) + " " + to_string(solver) + " scale " + std::to_string(scale);
          Spectrum s;
          ASSERT_NO_THROW(s = spectrum(L, one)) << what;
          ASSERT_EQ(s.values.size(), 1) << what;
          // Zero up to round-off, relative to the first non-zero eigenvalue.
          EXPECT_LT(std::abs(s.values[0]), 1e-8 * spectrum(L, two).values[1]) << what;
        }
      }
    }
  }
}

TEST(Spectrum, NonConvergenceIsAnError) {
  const TriMesh mesh = test::torus(30, 12);
  SpectrumOptions options;
  options.k = 100;
  options.ncv = 102;
  options.max_iterations = 1;
  options.tolerance = 1e-14;
  EXPECT_THROW(spectrum(laplacian(mesh, LaplacianKind::Cotan), options), SolverError);
}

}  // namespace
}  // namespace isc
