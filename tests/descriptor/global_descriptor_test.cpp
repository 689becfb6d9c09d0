#include "isc/descriptor/global_descriptor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor.h"
#include "support/shapes.h"

namespace isc {
namespace {

TEST(ShapeDna, CentredLogarithmsOfTheNonZeroEigenvalues) {
  Eigen::VectorXd lambda(4);
  lambda << 0.0, 1.0, 2.0, 4.0;
  const std::vector<float> dna = shape_dna(lambda, 3);
  ASSERT_EQ(dna.size(), 3u);
  EXPECT_NEAR(dna[0], -std::log(2.0), 1e-6);
  EXPECT_NEAR(dna[1], 0.0, 1e-6);
  EXPECT_NEAR(dna[2], std::log(2.0), 1e-6);
  // Fewer eigenvalues than asked for: as many as there are.
  EXPECT_EQ(shape_dna(lambda, 30).size(), 3u);
}

TEST(ShapeDna, DoesNotChangeWithTheGlobalScale) {
  Eigen::VectorXd lambda(6);
  lambda << 1e-17, 0.7, 1.9, 2.2, 5.0, 8.5;
  const std::vector<float> a = shape_dna(lambda), b = shape_dna(lambda * 37.5);
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-6) << k;
}

TEST(ShapeDna, SkipsFurtherZerosAndRefusesTooFew) {
  Eigen::VectorXd lambda(5);
  lambda << 0.0, 0.0, 3.0, 3.0, 12.0;  // a second zero: a mesh in two pieces
  const std::vector<float> dna = shape_dna(lambda);
  ASSERT_EQ(dna.size(), 3u);
  EXPECT_NEAR(dna[2] - dna[0], std::log(4.0), 1e-6);
  Eigen::VectorXd short_spectrum(2);
  short_spectrum << 0.0, 1.0;
  EXPECT_THROW(shape_dna(short_spectrum), InvalidInput);
  EXPECT_THROW(shape_dna(lambda, 0), InvalidInput);
}

/// Shell harmonics the long way, from the definition in global_descriptor.h
/// and the addition theorem: the square of shell s's degree-l value is
/// Σ_p Σ_q w_ps w_qs (2l + 1) / (4π) P_l(u_p · u_q) over the quadrature
/// points p, q (no spherical harmonic evaluated).
std::vector<double> harmonics_by_addition_theorem(const TriMesh& mesh, int shells, int bands) {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  double area = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double face = 0.5 * (b - a).cross(c - a).norm();
    area += face;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d bary = Eigen::Vector3d::Constant(1.0 / 6.0);
      bary[k] = 4.0 / 6.0;
      points.push_back(bary[0] * a + bary[1] * b + bary[2] * c);
      weights.push_back(face / 3.0);
    }
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) centre += weights[i] / area * points[i];
  double rho = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) rho += weights[i] / area * (points[i] - centre).norm();
  // w[s][p]: point p's weight in shell s.
  std::vector<std::vector<double>> w(static_cast<std::size_t>(shells), std::vector<double>(points.size(), 0.0));
  std::vector<Eigen::Vector3d> u(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double r = (points[p] - centre).norm() / rho;
    u[p] = (points[p] - centre).normalized();
    const double middle = r / kHarmonicRange * shells - 0.5;  // in units of shells, from the first middle
    for (int s = 0; s < shells; ++s) {
      double share = std::max(0.0, 1.0 - std::abs(middle - s));
      if ((s == 0 && middle <= 0.0) || (s == shells - 1 && middle >= shells - 1)) share = 1.0;
      w[static_cast<std::size_t>(s)][p] = share * weights[p] / area;
    }
  }
  std::vector<double> out;
  for (int s = 0; s < shells; ++s)
    for (int l = 0; l < bands; ++l) {
      double sum = 0.0;
      for (std::size_t p = 0; p < points.size(); ++p)
        for (std::size_t q = 0; q < points.size(); ++q)
          sum += w[static_cast<std::size_t>(s)][p] * w[static_cast<std::size_t>(s)][q] * (2 * l + 1) / (4 * M_PI) *
                 std::legendre(static_cast<unsigned>(l), std::clamp(u[p].dot(u[q]), -1.0, 1.0));
      out.push_back(std::sqrt(std::max(sum, 0.0)));
    }
  return out;
}

TEST(ShellHarmonics, AgreeWithTheAdditionTheorem) {
  // Lopsided and without symmetry, so that every shell and degree has
  // something in it: a bumpy torus, squashed and shifted.
  TriMesh mesh = test::bumpy_torus(12, 6);
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    mesh.V.row(i) = mesh.V.row(i).cwiseProduct(Eigen::RowVector3d(1.3, 0.9, 2.0));
  mesh.V.rowwise() += Eigen::RowVector3d(0.4, -2.0, 1.0);
  for (const auto& [shells, bands] : {std::pair{kHarmonicShells, kHarmonicBands}, std::pair{3, 5}}) {
    const std::vector<float> h = shell_harmonics(mesh, shells, bands);
    const std::vector<double> expected = harmonics_by_addition_theorem(mesh, shells, bands);
    ASSERT_EQ(h.size(), expected.size());
    double largest = 0.0;
    for (double v : expected) largest = std::max(largest, v);
    for (std::size_t k = 0; k < h.size(); ++k)
      EXPECT_NEAR(h[k], expected[k], 1e-5 * largest) << "shell " << k / bands << ", degree " << k % bands;
  }
}

TEST(ShellHarmonics, OfAnIcosphereHaveOnlyTheDegreesItsSymmetryAllows) {
  // The icosahedron's rotations leave no function of degree 1 to 5 or 7
  // unchanged (the first invariant one beyond the constant has degree 6),
  // and they map the icosphere's quadrature points onto each other: so
  // those degrees hold nothing. Every point lies near radius ρ, 3.5 shell
  // widths out: all of the area in shells 3 and 4, and their degree-0
  // values add up to Y_00 = 1 / (2√π).
  const std::vector<float> h = shell_harmonics(test::icosphere(3));
  ASSERT_EQ(h.size(), static_cast<std::size_t>(kHarmonicShells * kHarmonicBands));
  const auto at = [&](int s, int l) { return h[static_cast<std::size_t>(s * kHarmonicBands + l)]; };
  EXPECT_NEAR(at(3, 0) + at(4, 0), 0.5 / std::sqrt(M_PI), 1e-6);
  for (int s = 0; s < kHarmonicShells; ++s)
    for (int l = 0; l < kHarmonicBands; ++l) {
      if ((s == 3 || s == 4) && (l == 0 || l == 6)) continue;
      EXPECT_LT(at(s, l), 1e-6) << "shell " << s << ", degree " << l;
    }
  EXPECT_GT(at(3, 6) + at(4, 6), 1e-5);  // the faceted sphere is no sphere
}

TEST(ShellHarmonics, DoNotChangeWhenTheMeshIsMovedTurnedScaledOrRenumbered) {
  const TriMesh mesh = test::bumpy_torus(48, 24);
  const std::vector<float> a = shell_harmonics(mesh);
  double largest = 0.0;
  for (float v : a) largest = std::max(largest, static_cast<double>(v));
  for (const TriMesh& other :
       {test::rigid_motion(mesh, 7u, 3.5), test::rigid_motion(mesh, 8u, 1e-3), test::renumber(mesh, 11u)}) {
    const std::vector<float> b = shell_harmonics(other);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-5 * largest) << k;
  }
  // Another shape is far off: the sphere, or the torus stretched.
  TriMesh stretched = mesh;
  stretched.V.col(2) *= 3.0;
  GlobalDescriptor g{{0.0f}, a};
  for (const TriMesh& other : {test::icosphere(3), stretched})
    EXPECT_GT(harmonics_distance(g, GlobalDescriptor{{0.0f}, shell_harmonics(other)}), 0.05);
}

TEST(ShellHarmonics, RefuseBadInput) {
  const TriMesh mesh = test::tetrahedron();
  EXPECT_THROW(shell_harmonics(mesh, 0, 8), InvalidInput);
  EXPECT_THROW(shell_harmonics(mesh, 8, 0), InvalidInput);
  TriMesh bad = mesh;
  bad.F(2, 1) = 4;
  EXPECT_THROW(shell_harmonics(bad, 8, 8), InvalidInput);
  TriMesh flat = mesh;
  flat.V.setZero();  // no area
  EXPECT_THROW(shell_harmonics(flat), InvalidInput);
  EXPECT_THROW(shell_harmonics(TriMesh{}), InvalidInput);
  EXPECT_NO_THROW(shell_harmonics(mesh, 1, 1));
}

TEST(GlobalDescriptor, DistancesAreZeroForEqualDescriptorsAndRefuseMismatches) {
  GlobalDescriptor a{{0.1f, -0.1f}, {0.5f, 0.5f}}, b{{0.4f, -0.5f, 0.1f}, {0.5f, 1.5f}};
  EXPECT_DOUBLE_EQ(shape_dna_distance(a, a), 0.0);
  EXPECT_NEAR(shape_dna_distance(a, b), 0.5, 1e-6);  // over the common length: (0.3, −0.4)
  EXPECT_DOUBLE_EQ(harmonics_distance(a, a), 0.0);
  EXPECT_NEAR(harmonics_distance(a, b), 1.0, 1e-7);
  GlobalDescriptor c{{0.1f}, {1.0f}};
  EXPECT_THROW(harmonics_distance(a, c), InvalidInput);
  EXPECT_THROW(harmonics_distance(a, GlobalDescriptor{}), InvalidInput);
  EXPECT_THROW(shape_dna_distance(a, GlobalDescriptor{}), InvalidInput);
}

// The unit sphere: eigenvalues l(l + 1) with multiplicity 2l + 1.
TEST(GlobalDescriptor, OfTheSphereAgreesWithItsClosedForms) {
  DescriptorOptions options;
  options.samples = 300;
  options.eigenpairs = 40;  // the profile needs 31
  const Descriptor d = describe(test::icosphere(4), options);
  const std::vector<float>& dna = d.global.shape_dna;
  ASSERT_EQ(dna.size(), static_cast<std::size_t>(kShapeDnaCount));
  // λ_2..λ_4 = 2, λ_5..λ_9 = 6, λ_10..λ_16 = 12 (within discretization error).
  for (int k = 1; k < 3; ++k) EXPECT_NEAR(dna[k], dna[0], 0.01) << k;
  EXPECT_NEAR(dna[3] - dna[0], std::log(3.0), 0.02);
  EXPECT_NEAR(dna[8] - dna[0], std::log(6.0), 0.03);
  // The shell harmonics are the mesh's own (describe() is given it as it is).
  EXPECT_EQ(d.global.harmonics, shell_harmonics(test::icosphere(4)));
}

TEST(GlobalDescriptor, DoesNotChangeWhenTheMeshIsMovedScaledOrRenumbered) {
  DescriptorOptions options;
  options.samples = 200;
  options.eigenpairs = 40;
  const TriMesh mesh = test::bumpy_torus(48, 24);
  const GlobalDescriptor a = describe(mesh, options).global;
  for (const TriMesh& other : {test::rigid_motion(mesh, 7u, 3.5), test::renumber(mesh, 11u)}) {
    const GlobalDescriptor b = describe(other, options).global;
    ASSERT_EQ(a.shape_dna.size(), b.shape_dna.size());
    EXPECT_LT(shape_dna_distance(a, b), 1e-3);
    EXPECT_LT(harmonics_distance(a, b), 1e-5);
  }
  const GlobalDescriptor sphere = describe(test::icosphere(4), options).global;
  EXPECT_GT(harmonics_distance(a, sphere), 0.05);
  EXPECT_GT(shape_dna_distance(a, sphere), 0.5);
}

}  // namespace
}  // namespace isc
