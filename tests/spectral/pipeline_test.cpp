// The foundation pipeline on real meshes: read → repair → resample →
// Laplacian → spectrum → HKS.

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "isc/spectral/hks.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

const fs::path kShrec = fs::path(ISC_DATA_DIR) / "shrec07-dev";

/// Files of one class in the SHREC 2007 manifest.
std::vector<fs::path> shrec_class(const std::string& cls) {
  std::vector<fs::path> files;
  std::ifstream in(kShrec / "manifest.csv");
  std::string line;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma != std::string::npos && line.substr(comma + 1) == cls) files.push_back(kShrec / line.substr(0, comma));
  }
  return files;
}

TriMesh prepared(const fs::path& path, std::size_t vertices = 2000) {
  return resample(repair_mesh(read_mesh(path.string())).mesh, {vertices});
}

#define REQUIRE_SHREC()                     \
  if (!fs::exists(kShrec / "manifest.csv")) \
  GTEST_SKIP() << "SHREC 2007 set not found in " << kShrec << " (needs ../shared/data at configure time)"

// That Spectra finds the k lowest eigenpairs of a real mesh, without a
// dense decomposition (Spectrum.SpectraAgreesWithDense compares with one on
// small meshes; here a 2000 × 2000 one took most of this test's 50 s): in
// the symmetric form A = M^-1/2 W M^-1/2 each ψ = M^1/2 φ is a unit vector
// with ‖Aψ − λψ‖ ≤ 1e-8 λ_k, so within that of an eigenvalue, the ψ are
// orthonormal, and A − σI for σ just above λ_k has exactly k negative
// pivots in its LDLᵀ factorization (Sylvester's law of inertia): no lower
// eigenvalue was missed.
TEST(Pipeline, SpectraFindsTheLowestEigenpairsOfAResampledShrecMesh) {
  REQUIRE_SHREC();
  const auto humans = shrec_class("human");
  ASSERT_FALSE(humans.empty());
  const TriMesh mesh = prepared(humans.front());
  ASSERT_NEAR(static_cast<double>(mesh.V.rows()), 2000.0, 20.0);
  const TriMesh coarse = prepared(humans.front(), 1000);
  // The default operator at the default size and k, the others on a
  // 1000-vertex resampling.
  for (auto kind : {LaplacianKind::IntrinsicCotan, LaplacianKind::Graph, LaplacianKind::Cotan}) {
    const Laplacian L = laplacian(kind == LaplacianKind::IntrinsicCotan ? mesh : coarse, kind);
    SpectrumOptions options;
    options.k = kind == LaplacianKind::IntrinsicCotan ? 300 : 100;
    const Spectrum s = spectrum(L, options);
    const Eigen::VectorXd m_sqrt = L.M.cwiseSqrt();
    const Eigen::SparseMatrix<double> A = m_sqrt.cwiseInverse().asDiagonal() * L.W * m_sqrt.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd psi = m_sqrt.asDiagonal() * s.vectors;
    const double top = s.values[options.k - 1];
    const Eigen::MatrixXd gram = psi.transpose() * psi;
    EXPECT_LT((gram - Eigen::MatrixXd::Identity(options.k, options.k)).cwiseAbs().maxCoeff(), 1e-8) << to_string(kind);
    for (int i = 0; i < options.k; ++i) {
      ASSERT_LE(Eigen::VectorXd(A * psi.col(i) - s.values[i] * psi.col(i)).norm(), 1e-8 * top)
          << to_string(kind) << " index " << i;
      if (i > 0) {
        ASSERT_LE(s.values[i - 1], s.values[i]) << to_string(kind) << " index " << i;
      }
    }
    Eigen::SparseMatrix<double> I(A.rows(), A.cols());
    I.setIdentity();
    const Eigen::SparseMatrix<double> shifted = A - (top + 1e-6 * std::abs(top)) * I;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(shifted);
    ASSERT_EQ(ldlt.info(), Eigen::Success) << to_string(kind);
    EXPECT_EQ((ldlt.vectorD().array() < 0.0).count(), options.k) << to_string(kind);
  }
}

TEST(Pipeline, MechMeshesGiveFiniteSignaturesWithTheRobustOperator) {
  REQUIRE_SHREC();
  const auto mechs = shrec_class("mech");
  ASSERT_FALSE(mechs.empty());
  int refused = 0;
  for (const auto& path : mechs) {
    const TriMesh mesh = prepared(path);
    SpectrumOptions options;
    options.k = 50;
    // The robust operator always works and its signature is finite.
    const Spectrum s = spectrum(laplacian(mesh, LaplacianKind::IntrinsicCotan), options);
    EXPECT_GE(s.values.minCoeff(), -1e-8 * s.values.maxCoeff()) << path;
    const Eigen::MatrixXd h = heat_kernel_signature(s, hks_options_from_string("log"));
    EXPECT_TRUE(h.allFinite()) << path;
    // The plain operator either works (finite, non-negative) or is refused
    // with a SolverError naming the cause: never a NaN.
    try {
      const Spectrum plain = spectrum(laplacian(mesh, LaplacianKind::Cotan), options);
      EXPECT_TRUE(heat_kernel_signature(plain, hks_options_from_string("log")).allFinite()) << path;
    } catch (const SolverError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("negative eigenvalue"), std::string::npos) << e.what();
    }
  }
  std::cout << "[ info     ] plain cotan refused on " << refused << " of " << mechs.size() << " mech meshes\n";
}

TEST(Pipeline, ResampledRealMeshesAreOneClosedComponent) {
  REQUIRE_SHREC();
  for (const std::string cls : {"ant", "teddy", "octopus", "spring"}) {
    const auto files = shrec_class(cls);
    ASSERT_FALSE(files.empty()) << cls;
    const TriMesh mesh = prepared(files.front());
    const MeshReport r = check_mesh(mesh);
    EXPECT_NEAR(static_cast<double>(r.vertices), 2000.0, 20.0) << files.front();
    EXPECT_EQ(r.components, 1u) << files.front();
    EXPECT_TRUE(r.closed()) << files.front();
    EXPECT_TRUE(r.manifold()) << files.front();
  }
}

}  // namespace
}  // namespace isc
