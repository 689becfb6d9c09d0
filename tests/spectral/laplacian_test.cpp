#include "isc/spectral/laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "isc/core/exceptions.h"
#include "support/shapes.h"

namespace isc {
namespace {

double max_asymmetry(const Eigen::SparseMatrix<double>& W) {
  return Eigen::MatrixXd(W - Eigen::SparseMatrix<double>(W.transpose())).cwiseAbs().maxCoeff();
}

/// A mesh with many obtuse triangles: a grid whose rows are sheared and
/// squashed so that plain cotangent weights turn negative.
TriMesh obtuse_grid(int n) {
  TriMesh m = test::grid(n);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    m.V(i, 0) += 0.9 * m.V(i, 1);
    m.V(i, 1) *= 0.3;
    m.V(i, 2) = 0.05 * std::sin(7.0 * m.V(i, 0));
  }
  return m;
}

class AllKinds : public ::testing::TestWithParam<LaplacianKind> {};

TEST_P(AllKinds, SymmetricWithPositiveMass) {
  for (const TriMesh& mesh : {test::icosphere(2), test::torus(20, 12), obtuse_grid(8)}) {
    const Laplacian L = laplacian(mesh, GetParam());
    EXPECT_EQ(L.W.rows(), mesh.V.rows());
    EXPECT_LT(max_asymmetry(L.W), 1e-12);
    EXPECT_GT(L.M.minCoeff(), 0.0);
  }
}

TEST_P(AllKinds, PositiveSemiDefiniteWithOneZeroEigenvalue) {
  const TriMesh mesh = test::torus(16, 10);
  const Laplacian L = laplacian(mesh, GetParam());
  const Eigen::VectorXd s = L.M.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = s.asDiagonal() * Eigen::MatrixXd(L.W) * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd lambda = eig.eigenvalues();
  EXPECT_NEAR(lambda[0], 0.0, 1e-10 * lambda.maxCoeff());
  EXPECT_GT(lambda[1], 1e-6 * lambda.maxCoeff());  // connected: a single zero
}

INSTANTIATE_TEST_SUITE_P(Laplacian, AllKinds,
                         ::testing::Values(LaplacianKind::Graph, LaplacianKind::Normalized, LaplacianKind::Cotan,
                                           LaplacianKind::IntrinsicCotan),
                         [](const auto& param_info) { return to_string(param_info.param); });

TEST(Laplacian, ConstantIsInTheNullSpace) {
  for (auto kind : {LaplacianKind::Graph, LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan})
    for (const TriMesh& mesh : {test::icosphere(3), test::torus(24, 10), obtuse_grid(10)}) {
      const Laplacian L = laplacian(mesh, kind);
      const Eigen::VectorXd r = L.W * Eigen::VectorXd::Ones(mesh.V.rows());
      EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-11 * L.W.diagonal().maxCoeff()) << to_string(kind);
    }
}

TEST(Laplacian, NormalizedNullSpaceIsSqrtDegree) {
  const TriMesh mesh = test::torus(10, 7);
  const Laplacian G = laplacian(mesh, LaplacianKind::Graph);
  const Laplacian N = laplacian(mesh, LaplacianKind::Normalized);
  const Eigen::VectorXd sqrt_degree = G.W.diagonal().cwiseSqrt();
  EXPECT_LT((N.W * sqrt_degree).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(N.W.diagonal().isOnes(0.0));
}

TEST(Laplacian, GraphLaplacianOfATetrahedronIsExact) {
  TriMesh tet;
  tet.V.resize(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.F.resize(4, 3);
  tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  const Eigen::MatrixXd W(laplacian(tet, LaplacianKind::Graph).W);
  const Eigen::MatrixXd expected = 4.0 * Eigen::MatrixXd::Identity(4, 4) - Eigen::MatrixXd::Ones(4, 4);
  EXPECT_EQ(W, expected);
}

TEST(Laplacian, CotanWeightsOfARightTriangleGridAreExact) {
  // Grid of right isosceles triangles split along one diagonal: interior
  // axis edges see two 45° angles (weight 1), diagonals two 90° (weight 0).
  const int n = 4;
  const TriMesh mesh = test::grid(n);
  const Eigen::MatrixXd W(laplacian(mesh, LaplacianKind::Cotan).W);
  const int c = 2 * (n + 1) + 2;  // an interior vertex
  EXPECT_NEAR(W(c, c), 4.0, 1e-12);
  EXPECT_NEAR(W(c, c + 1), -1.0, 1e-12);
  EXPECT_NEAR(W(c, c + n + 1), -1.0, 1e-12);
  EXPECT_NEAR(W(c, c + n + 2), 0.0, 1e-12);
}

TEST(Laplacian, MassSumsToSurfaceArea) {
  for (auto kind : {LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan})
    for (const TriMesh& mesh : {test::icosphere(3, 2.5), test::torus(30, 12), obtuse_grid(9)}) {
      const double area = surface_area(mesh);
      EXPECT_NEAR(laplacian(mesh, kind).M.sum(), area, 1e-10 * area) << to_string(kind);
    }
}

TEST(Laplacian, MixedVoronoiAreaFollowsMeyersRule) {
  TriMesh tri;
  tri.V.resize(3, 3);
  tri.F.resize(1, 3);
  tri.F << 0, 1, 2;
  // Obtuse at vertex 2: it gets half the area, the others a quarter each.
  tri.V << 0, 0, 0, 4, 0, 0, 2, 0.5, 0;
  const double area = 1.0;
  Eigen::VectorXd M = mixed_voronoi_area(tri);
  EXPECT_NEAR(M[2], area / 2, 1e-14);
  EXPECT_NEAR(M[0], area / 4, 1e-14);
  EXPECT_NEAR(M[1], area / 4, 1e-14);
  // Equilateral: the Voronoi areas are a third each.
  tri.V << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0;
  M = mixed_voronoi_area(tri);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(M[i], std::sqrt(3.0) / 12, 1e-14);
  // Right triangle (legs 1, 1): the right-angle corner's Voronoi cell is
  // (1·1 + 1·1)/8 = 1/4; the others get (1·1·cot45 + 2·cot90)/8 = 1/8.
  tri.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  M = mixed_voronoi_area(tri);
  EXPECT_NEAR(M[0], 0.25, 1e-14);
  EXPECT_NEAR(M[1], 0.125, 1e-14);
  EXPECT_NEAR(M[2], 0.125, 1e-14);
}

TEST(Laplacian, IntrinsicDelaunayHasNonNegativeWeights) {
  // A closed mesh of long, thin, obtuse triangles (boundary edges cannot be
  // flipped, so an open mesh could keep a negative weight there).
  const int nu = 6, nv = 40;
  TriMesh mesh = test::torus(nu, nv);
  // Twist each ring by 3.5 steps: the quads become long parallelograms whose
  // diagonal faces are obtuse.
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, w = 2 * M_PI * (j + 3.5 * i) / nv;
      mesh.V.row(i * nv + j) << (1 + 0.35 * std::cos(w)) * std::cos(u), (1 + 0.35 * std::cos(w)) * std::sin(u),
          0.35 * std::sin(w);
    }
  const Laplacian plain = laplacian(mesh, LaplacianKind::Cotan);
  const Laplacian idt = laplacian(mesh, LaplacianKind::IntrinsicCotan);
  auto max_offdiagonal = [](const Eigen::SparseMatrix<double>& W) {
    double m = -1e300;
    for (Eigen::Index k = 0; k < W.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(W, k); it; ++it)
        if (it.row() != it.col()) m = std::max(m, it.value());
    return m;
  };
  EXPECT_GT(max_offdiagonal(plain.W), 0.1);  // negative cotangent weights
  EXPECT_LE(max_offdiagonal(idt.W), 1e-12);  // all weights >= 0 after flips
}

TEST(Laplacian, IntrinsicDelaunayEqualsCotanOnADelaunayMesh) {
  const TriMesh mesh = test::icosphere(3);
  const Laplacian a = laplacian(mesh, LaplacianKind::Cotan);
  const Laplacian b = laplacian(mesh, LaplacianKind::IntrinsicCotan);
  EXPECT_LT(Eigen::MatrixXd(a.W - b.W).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((a.M - b.M).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Laplacian, NamesRoundTripAndUnknownNameIsRefused) {
  for (auto kind :
       {LaplacianKind::Graph, LaplacianKind::Normalized, LaplacianKind::Cotan, LaplacianKind::IntrinsicCotan})
    EXPECT_EQ(from_string<LaplacianKind>(to_string(kind)), kind);
  try {
    from_string<LaplacianKind>("heat");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "unknown Laplacian 'heat' (expected graph, normalized, cotan or idt)");
  }
}

TEST(Laplacian, RefusesBadMeshes) {
  TriMesh mesh = test::icosphere(1);
  mesh.F(3, 1) = 1000;
  EXPECT_THROW(laplacian(mesh, LaplacianKind::Cotan), InvalidInput);
  TriMesh unused = test::icosphere(1);
  unused.V.conservativeResize(unused.V.rows() + 1, 3);
  unused.V.row(unused.V.rows() - 1) << 5, 5, 5;
  EXPECT_THROW(laplacian(unused, LaplacianKind::Graph), InvalidInput);
  TriMesh flat = test::icosphere(1);
  flat.V.row(flat.F(0, 2)) = flat.V.row(flat.F(0, 0));  // a zero-area face
  EXPECT_THROW(laplacian(flat, LaplacianKind::Cotan), InvalidInput);
  EXPECT_THROW(laplacian(TriMesh{}, LaplacianKind::Graph), InvalidInput);
  // The shared checks (require_pipeline_mesh) under the stage's prefix.
  try {
    laplacian(unused, LaplacianKind::Graph);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "laplacian: vertex 42 is used by no face (see repair_mesh)");
  }
  TriMesh nan = test::icosphere(1);
  nan.V(0, 0) = std::nan("");
  EXPECT_THROW(mixed_voronoi_area(nan), InvalidInput);
}

}  // namespace
}  // namespace isc
