#include "isc/descriptor/chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor.h"
#include "support/shapes.h"

namespace isc {
namespace {

/// A flat square grid centred on the origin, with the Euclidean distance
/// from its middle vertex: the exact geodesic distance in the plane.
struct FlatChart {
  TriMesh mesh;
  int center;
  Eigen::VectorXd distance;
};

FlatChart flat(int n = 40) {
  FlatChart f;
  f.mesh = test::grid(n);
  f.mesh.V.col(0).array() -= 0.5;
  f.mesh.V.col(1).array() -= 0.5;
  f.center = (n / 2) * (n + 1) + n / 2;
  f.distance = f.mesh.V.rowwise().norm();
  return f;
}

double angle_of(const TriMesh& m, int v) {
  double a = std::atan2(m.V(v, 1), m.V(v, 0));
  return a < 0 ? a + 2 * M_PI : a;
}

TEST(PolarChart, FlatDiscHasQuadrantsInTheOrderNESW) {
  const FlatChart f = flat();
  const Eigen::VectorXd key = f.mesh.V.col(0);  // N: the border point farthest along +x
  const PolarChartBuilder builder(f.mesh);
  const std::vector<double> radii = {0.1, 0.2, 0.3};
  const PolarChart chart = builder.chart(f.center, f.distance, key, radii, 4);
  ASSERT_EQ(chart.landmarks.size(), 12u);
  // Outer landmarks N, E, S, W at angles 0, π/2, π, 3π/2 (normal +z).
  for (int a = 0; a < 4; ++a) {
    const int l = chart.landmarks[2 * 4 + a];
    EXPECT_NEAR(f.distance[l], 0.3, 0.03);
    double diff = std::abs(angle_of(f.mesh, l) - a * M_PI / 2);
    diff = std::min(diff, 2 * M_PI - diff);
    EXPECT_LT(diff, 0.1) << "landmark " << a;
  }
  // Every vertex is in the ring its distance says, and in the quadrant of
  // its landmark (away from the quadrant boundaries).
  for (int v = 0; v < f.mesh.V.rows(); ++v) {
    const double d = f.distance[v];
    if (d > 0.3) {
      EXPECT_EQ(chart.bin[v], -1);
      continue;
    }
    ASSERT_GE(chart.bin[v], 0) << v;
    const int ring = chart.bin[v] / 4, a = chart.bin[v] % 4;
    EXPECT_EQ(ring, d <= 0.1 ? 0 : d <= 0.2 ? 1 : 2);
    if (d < 0.05) continue;
    double diff = std::abs(angle_of(f.mesh, v) - a * M_PI / 2);
    diff = std::min(diff, 2 * M_PI - diff);
    if (std::abs(diff - M_PI / 4) > 0.15) {
      EXPECT_LT(diff, M_PI / 4) << "vertex " << v;
    }
  }
}

TEST(PolarChart, BinMeansAreExactAndEmptyBinsTakeTheLandmarkValue) {
  const FlatChart f = flat(30);
  const PolarChartBuilder builder(f.mesh);
  const PolarChart chart = builder.chart(f.center, f.distance, f.mesh.V.col(0), {0.15, 0.3}, 4);
  // A field equal to 7 everywhere averages to 7 in every bin.
  const Eigen::MatrixXd seven = Eigen::MatrixXd::Constant(f.mesh.V.rows(), 1, 7.0);
  EXPECT_TRUE(chart.bin_means(seven).isApproxToConstant(7.0));
  // The bin index as a field averages to itself.
  Eigen::MatrixXd index(f.mesh.V.rows(), 1);
  for (int v = 0; v < f.mesh.V.rows(); ++v) index(v, 0) = chart.bin[v];
  const Eigen::MatrixXd means = chart.bin_means(index);
  for (int b = 0; b < 8; ++b) EXPECT_DOUBLE_EQ(means(b, 0), b);
  // A ring thinner than an edge holds only the centre: its other bins are
  // empty and take the value at their landmark.
  const PolarChart thin = builder.chart(f.center, f.distance, f.mesh.V.col(0), {1e-3, 0.3}, 4);
  Eigen::MatrixXd x = f.mesh.V.col(0);
  const Eigen::MatrixXd m = thin.bin_means(x);
  for (int a = 0; a < 4; ++a) EXPECT_DOUBLE_EQ(m(a, 0), x(thin.landmarks[a], 0));
  EXPECT_TRUE(m.allFinite());
}

/// Fraction of vertices whose bins differ (under a map old → new vertex).
double bin_mismatch(const PolarChart& a, const PolarChart& b, const std::vector<int>& to_b) {
  int differ = 0;
  for (std::size_t v = 0; v < a.bin.size(); ++v) differ += a.bin[v] != b.bin[to_b[v]];
  return static_cast<double>(differ) / static_cast<double>(a.bin.size());
}

TEST(PolarChart, InvariantUnderRigidMotionAndRenumbering) {
  // A jittered grid, so that no two distances tie exactly: rounding then
  // cannot flip a choice, except for vertices on a bin boundary.
  FlatChart f = flat(30);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int v = 0; v < f.mesh.V.rows(); ++v)
    if (v != f.center) f.mesh.V.row(v) += Eigen::RowVector3d(jitter(rng), jitter(rng), 0.0);
  f.distance = (f.mesh.V.rowwise() - f.mesh.V.row(f.center)).rowwise().norm();
  const Eigen::VectorXd key = f.mesh.V.col(0) + 0.3 * f.mesh.V.col(1);
  const PolarChart a = PolarChartBuilder(f.mesh).chart(f.center, f.distance, key, {0.1, 0.25}, 6);
  const TriMesh moved = test::rigid_motion(f.mesh, 5, 2.0);
  const PolarChart b = PolarChartBuilder(moved).chart(f.center, 2.0 * f.distance, key, {0.2, 0.5}, 6);
  EXPECT_EQ(a.landmarks, b.landmarks);
  std::vector<int> identity(a.bin.size());
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_LT(bin_mismatch(a, b, identity), 0.01);

  std::vector<int> perm;
  const TriMesh renumbered = test::renumber(f.mesh, 9, &perm);
  Eigen::VectorXd d2(f.distance.size()), key2(key.size());
  for (int v = 0; v < f.distance.size(); ++v) {
    d2[perm[v]] = f.distance[v];
    key2[perm[v]] = key[v];
  }
  const PolarChart c = PolarChartBuilder(renumbered).chart(perm[f.center], d2, key2, {0.1, 0.25}, 6);
  for (std::size_t i = 0; i < a.landmarks.size(); ++i) EXPECT_EQ(c.landmarks[i], perm[a.landmarks[i]]);
  EXPECT_LT(bin_mismatch(a, c, perm), 0.01);
}

TEST(PolarChart, RefusesRadiiLargerThanTheShape) {
  const FlatChart f = flat(10);
  const PolarChartBuilder builder(f.mesh);
  try {
    builder.chart(f.center, f.distance, f.mesh.V.col(0), {0.5, 1.0}, 4);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("radii larger than the shape"), std::string::npos) << e.what();
  }
  EXPECT_THROW(builder.chart(f.center, f.distance, f.mesh.V.col(0), {0.2, 0.1}, 4), InvalidInput);
  EXPECT_THROW(builder.chart(f.center, f.distance, f.mesh.V.col(0), {0.2}, 0), InvalidInput);
  EXPECT_THROW(builder.chart(-1, f.distance, f.mesh.V.col(0), {0.2}, 4), InvalidInput);
  EXPECT_THROW(builder.chart(f.center, f.distance.head(5), f.mesh.V.col(0), {0.2}, 4), InvalidInput);
}

TEST(RingSpectra, IsTheDftModulusPerRing) {
  Eigen::MatrixXd bins(8, 1);
  bins << 1, 2, 3, 4, 1, 0, 0, 0;  // ring 0: 1 2 3 4; ring 1: an impulse
  const std::vector<float> row = ring_spectra(bins, 2, 4);
  ASSERT_EQ(row.size(), 8u);
  EXPECT_FLOAT_EQ(row[0], 10.0f);
  EXPECT_FLOAT_EQ(row[1], static_cast<float>(2 * std::sqrt(2.0)));
  EXPECT_FLOAT_EQ(row[2], 2.0f);
  EXPECT_FLOAT_EQ(row[3], static_cast<float>(2 * std::sqrt(2.0)));
  for (int k = 4; k < 8; ++k) EXPECT_FLOAT_EQ(row[k], 1.0f);
}

TEST(RingSpectra, IgnoresCyclicShiftsAndReversalOfTheLandmarks) {
  Eigen::MatrixXd bins(10, 2);
  bins.setRandom();
  const std::vector<float> reference = ring_spectra(bins, 2, 5);
  for (int shift = 1; shift < 5; ++shift) {
    Eigen::MatrixXd shifted(10, 2), reversed(10, 2);
    for (int ring = 0; ring < 2; ++ring)
      for (int a = 0; a < 5; ++a) {
        shifted.row(ring * 5 + (a + shift) % 5) = bins.row(ring * 5 + a);
        reversed.row(ring * 5 + (5 - a + shift) % 5) = bins.row(ring * 5 + a);
      }
    const std::vector<float> s = ring_spectra(shifted, 2, 5), r = ring_spectra(reversed, 2, 5);
    for (std::size_t i = 0; i < reference.size(); ++i) {
      EXPECT_NEAR(s[i], reference[i], 1e-5);
      EXPECT_NEAR(r[i], reference[i], 1e-5);
    }
  }
}

}  // namespace
}  // namespace isc
