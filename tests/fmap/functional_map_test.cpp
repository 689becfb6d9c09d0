// The functional-map stage: the unit-area spectral shape, probe functions
// and operators, the map from probes, pointwise maps and ZoomOut; exact
// answers on a shape matched to itself, invariance under motion, scale and
// renumbering, and the orientation term telling a map from its mirror.

#include "isc/fmap/functional_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "isc/core/exceptions.h"
#include "isc/correspondence/correspondence.h"
#include "isc/correspondence/dense_map.h"
#include "isc/fmap/operators.h"
#include "isc/fmap/spectral_shape.h"
#include "isc/fmap/zoomout.h"
#include "isc/mesh/resample.h"
#include "support/shapes.h"

namespace isc {
namespace {

TriMesh flipped_faces(TriMesh mesh) {
  mesh.F.col(1).swap(mesh.F.col(2));
  return mesh;
}

DenseMatchOptions quick() {
  DenseMatchOptions o;
  o.spectral.eigenpairs = 100;
  o.fmap.probes.eigenpairs = 60;
  o.zoomout.to = 60;
  o.bases = {6, 12, 20};  // three candidates, not seven: the sanitizer run pays for each
  o.select_at = 30;
  return o;
}

TEST(FaceOrientation, IsTheJacobianOfLinearFunctionsAndFlipsWithTheFaces) {
  const TriMesh grid = test::grid(4);  // faces counter-clockwise seen from +z
  const Eigen::VectorXd x = grid.V.col(0), y = grid.V.col(1);
  const Eigen::VectorXd xy = face_orientation(grid, x, y), yx = face_orientation(grid, y, x);
  for (Eigen::Index f = 0; f < grid.F.rows(); ++f) {
    EXPECT_NEAR(xy[f], 1.0, 1e-12);
    EXPECT_NEAR(yx[f], -1.0, 1e-12);
  }
  const Eigen::VectorXd flipped = face_orientation(flipped_faces(grid), x, y);
  for (Eigen::Index f = 0; f < grid.F.rows(); ++f) EXPECT_NEAR(flipped[f], -1.0, 1e-12);
  // 2x + y against x − 3y: det [[2, 1], [1, −3]] = −7.
  const Eigen::VectorXd general = face_orientation(grid, 2.0 * x + y, x - 3.0 * y);
  for (Eigen::Index f = 0; f < grid.F.rows(); ++f) EXPECT_NEAR(general[f], -7.0, 1e-12);
  EXPECT_THROW(face_orientation(grid, x.head(3), y), InvalidInput);
}

TEST(SpectralShape, IsTheSameForAMovedScaledCopy) {
  const TriMesh egg = test::mirror_symmetric_egg();
  const SpectralShape a = spectral_shape(egg, {LaplacianKind::IntrinsicCotan, 40});
  const SpectralShape b = spectral_shape(test::rigid_motion(egg, 7, 1e3), {LaplacianKind::IntrinsicCotan, 40});
  EXPECT_NEAR(a.mass.sum(), 1.0, 1e-12);
  EXPECT_NEAR(surface_area(a.mesh), 1.0, 1e-12);
  EXPECT_NEAR(a.values[0], 0.0, 1e-8);
  for (Eigen::Index k = 1; k < 40; ++k) EXPECT_NEAR(b.values[k] / a.values[k], 1.0, 1e-8) << k;
  // M-orthonormal, the first function the constant 1.
  const Eigen::MatrixXd gram = a.basis.transpose() * a.mass.asDiagonal() * a.basis;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(40, 40)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((a.basis.col(0).array() - 1.0).abs().maxCoeff(), 1e-8);
  EXPECT_THROW(spectral_shape(egg, {LaplacianKind::IntrinsicCotan, 1}), InvalidInput);
  EXPECT_THROW(spectral_shape(egg, {LaplacianKind::IntrinsicCotan, static_cast<int>(egg.V.rows())}), InvalidInput);
}

TEST(ProbeFunctions, AreUnitNormWaveKernelColumns) {
  const SpectralShape shape = spectral_shape(test::mirror_symmetric_egg(), {LaplacianKind::IntrinsicCotan, 100});
  const Eigen::MatrixXd probes = probe_functions(shape);
  ASSERT_EQ(probes.cols(), 20);
  for (Eigen::Index c = 0; c < probes.cols(); ++c) {
    EXPECT_NEAR(probes.col(c).dot(shape.mass.asDiagonal() * probes.col(c)), 1.0, 1e-12);
    EXPECT_GT(probes.col(c).minCoeff(), 0.0);  // a weighted mean of φ²
  }
  ProbeOptions odd;
  odd.stride = 3;  // energies 0, 3, …, 99: 34 probes
  EXPECT_EQ(probe_functions(shape, odd).cols(), 34);
  odd.eigenpairs = 101;
  EXPECT_THROW(probe_functions(shape, odd), InvalidInput);
}

TEST(Operators, MultiplicationIsSymmetricAndTheConstantActsAsIdentity) {
  const SpectralShape shape = spectral_shape(test::mirror_symmetric_egg(), {LaplacianKind::IntrinsicCotan, 30});
  const Eigen::MatrixXd one = multiplication_operator(shape, Eigen::VectorXd::Ones(shape.mesh.V.rows()), 30);
  EXPECT_LT((one - Eigen::MatrixXd::Identity(30, 30)).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::MatrixXd x = multiplication_operator(shape, shape.mesh.V.col(0), 30);
  EXPECT_LT((x - x.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  // The orientation operator of a constant is zero (its gradient is).
  const Eigen::MatrixXd o = orientation_operator(shape, Eigen::VectorXd::Constant(shape.mesh.V.rows(), 2.0), 30);
  EXPECT_LT(o.cwiseAbs().maxCoeff(), 1e-12);
  // On a closed surface ∫ φ_i {f, φ_j} = −∫ φ_j {f, φ_i}: antisymmetric up to
  // the discretization, and it changes sign with the orientation.
  const Eigen::MatrixXd of = orientation_operator(shape, shape.mesh.V.col(1), 30);
  EXPECT_LT((of + of.transpose()).norm(), 0.05 * of.norm());
  SpectralShape reversed = shape;
  reversed.mesh = flipped_faces(shape.mesh);
  EXPECT_LT((orientation_operator(reversed, shape.mesh.V.col(1), 30) + of).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FunctionalMap, OfAShapeToItselfIsTheIdentity) {
  const DenseMatchOptions o = quick();
  const SpectralShape shape = spectral_shape(test::mirror_symmetric_egg(), o.spectral);
  const Eigen::MatrixXd probes = probe_functions(shape, o.fmap.probes);
  // Every term of the energy is 0 at C = I, and the minimum is unique.
  const Eigen::MatrixXd C = functional_map(shape, shape, probes, probes, o.fmap);
  ASSERT_EQ(C.rows(), 30);
  EXPECT_LT((C - Eigen::MatrixXd::Identity(30, 30)).cwiseAbs().maxCoeff(), 1e-6);
  // Its pointwise map is the identity, at distance 0, and back again.
  const PointMap map = pointwise_map(Eigen::MatrixXd::Identity(60, 60), shape, shape, 2);
  for (std::size_t i = 0; i < map.target.size(); ++i) {
    EXPECT_EQ(map.target[i], static_cast<int>(i));
    EXPECT_LT(map.distance[i], 1e-6);
  }
  EXPECT_LT((functional_map_of(map.target, shape, shape, 60) - Eigen::MatrixXd::Identity(60, 60)).cwiseAbs().maxCoeff(),
            1e-8);
  EXPECT_THROW(functional_map(shape, shape, probes, probes.leftCols(3), o.fmap), InvalidInput);
  FunctionalMapOptions big = o.fmap;
  big.basis = 101;
  EXPECT_THROW(functional_map(shape, shape, probes, probes, big), InvalidInput);
}

TEST(ZoomOut, KeepsAnExactMapAndRefusesBadSizes) {
  const DenseMatchOptions o = quick();
  const SpectralShape shape = spectral_shape(test::mirror_symmetric_egg(), o.spectral);
  const ZoomOutResult z = zoomout(Eigen::MatrixXd::Identity(10, 10), shape, shape, o.zoomout, 1);
  EXPECT_EQ(z.map.rows(), 60);
  std::size_t exact = 0;
  for (std::size_t i = 0; i < z.points.target.size(); ++i) exact += z.points.target[i] == static_cast<int>(i);
  EXPECT_EQ(exact, z.points.target.size());
  ZoomOutOptions bad = o.zoomout;
  bad.to = 101;
  EXPECT_THROW(zoomout(Eigen::MatrixXd::Identity(10, 10), shape, shape, bad), InvalidInput);
  bad = o.zoomout;
  bad.step = 0;
  EXPECT_THROW(zoomout(Eigen::MatrixXd::Identity(10, 10), shape, shape, bad), InvalidInput);
}

TEST(ZoomOut, EachStepIsTheFunctionalMapOfThePreviousStepsPointwiseMap) {
  // The egg against a moved, renumbered copy, from a 6 by 6 map that is the
  // true one with noise: ZoomOut to 18 in steps of 4 is, exactly, the
  // pointwise map of the 6 by 6 map, the 10 by 10 functional map of that,
  // its pointwise map, the 14 by 14 map of that, and so on.
  const TriMesh egg = test::mirror_symmetric_egg();
  std::vector<int> perm;  // perm[id in A] = id in B
  const TriMesh copy = test::renumber(test::rigid_motion(egg, 3, 2.0), 5, &perm);
  const SpectralShape a = spectral_shape(egg, {LaplacianKind::IntrinsicCotan, 30});
  const SpectralShape b = spectral_shape(copy, {LaplacianKind::IntrinsicCotan, 30});
  Eigen::MatrixXd initial = functional_map_of(perm, a, b, 6);
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, 0.25);
  for (Eigen::Index i = 0; i < initial.size(); ++i) initial.data()[i] += noise(rng);
  ZoomOutOptions o;
  o.to = 18;
  o.step = 4;
  const ZoomOutResult z = zoomout(initial, a, b, o, 2);

  std::vector<PointMap> steps = {pointwise_map(initial, a, b, 1)};
  Eigen::MatrixXd C = initial;
  for (int k : {10, 14, 18}) {
    C = functional_map_of(steps.back().target, a, b, k);
    steps.push_back(pointwise_map(C, a, b, 1));
  }
  EXPECT_EQ(z.map, C);
  EXPECT_EQ(z.points.target, steps.back().target);
  EXPECT_EQ(z.points.distance, steps.back().distance);
  // Each step's pointwise map is another: a ZoomOut that started every step
  // from the initial map would give the map of the first one instead.
  for (std::size_t s = 1; s < steps.size(); ++s) EXPECT_NE(steps[s].target, steps[s - 1].target) << s;
  EXPECT_NE(z.map, functional_map_of(steps.front().target, a, b, 18));
  // And it refines: the mean distance (at unit area) from each vertex's
  // image to its true partner falls at every step (measured: 0.095, 0.046,
  // 0.039, 0.032).
  std::vector<double> error;
  for (const PointMap& m : steps) {
    double sum = 0.0;
    for (std::size_t i = 0; i < perm.size(); ++i) sum += (b.mesh.V.row(m.target[i]) - b.mesh.V.row(perm[i])).norm();
    error.push_back(sum / static_cast<double>(perm.size()));
  }
  for (std::size_t s = 1; s < error.size(); ++s) EXPECT_LT(error[s], error[s - 1]) << s;
  EXPECT_LT(error.back(), 0.4 * error.front());
}

TEST(ZoomOut, ThePointwiseMapIsTheNearestEmbeddedVertex) {
  // Against a brute-force search in double precision: the vertex found is a
  // nearest one to single-precision rounding, and its distance is exact.
  const SpectralShape a = spectral_shape(test::mirror_symmetric_egg(), {LaplacianKind::IntrinsicCotan, 20});
  const SpectralShape b =
      spectral_shape(test::rigid_motion(test::mirror_symmetric_egg(), 2, 3.0), {LaplacianKind::IntrinsicCotan, 20});
  Eigen::MatrixXd C = Eigen::MatrixXd::Identity(12, 15);
  C(1, 2) = 0.5;
  C(3, 1) = -0.7;
  const PointMap map = pointwise_map(C, a, b, 2);
  const Eigen::MatrixXd embedded = b.basis.leftCols(15) * C.transpose();  // nb by 12
  for (Eigen::Index i = 0; i < a.basis.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < embedded.rows(); ++j)
      best = std::min(best, (a.basis.row(i).head(12) - embedded.row(j)).norm());
    const int t = map.target[static_cast<std::size_t>(i)];
    const double found = (a.basis.row(i).head(12) - embedded.row(t)).norm();
    EXPECT_NEAR(map.distance[static_cast<std::size_t>(i)], found, 1e-12) << i;
    EXPECT_LE(found * found, best * best + 1e-5 * (1.0 + a.basis.row(i).head(12).squaredNorm())) << i;
  }
  // The functional map of a pointwise map: Φ_Aᵀ M Φ_B(target, :), entry by entry.
  const Eigen::MatrixXd F = functional_map_of(map.target, a, b, 7);
  for (Eigen::Index r = 0; r < 7; ++r)
    for (Eigen::Index c = 0; c < 7; ++c) {
      double sum = 0.0;
      for (Eigen::Index i = 0; i < a.basis.rows(); ++i)
        sum += a.basis(i, r) * a.mass[i] * b.basis(map.target[static_cast<std::size_t>(i)], c);
      EXPECT_NEAR(F(r, c), sum, 1e-12) << r << " " << c;
    }
}

/// The share of A's vertices that `target` sends within 0.05 (of unit-area
/// length) of where `where(i)`, a vertex of A's own numbering, lies.
double share_near(const DenseShape& a, const std::vector<int>& target, const std::vector<int>& b_of_a_inverse,
                  const std::function<int(int)>& where) {
  std::size_t near = 0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    const int image = b_of_a_inverse[static_cast<std::size_t>(target[i])];  // back in A's numbering
    near += (a.spectral.mesh.V.row(image) - a.spectral.mesh.V.row(where(static_cast<int>(i)))).norm() < 0.05;
  }
  return static_cast<double>(near) / static_cast<double>(target.size());
}

TEST(DenseMatch, FindsTheTrueMapNotItsMirrorUnderMotionScaleAndRenumbering) {
  const DenseMatchOptions o = quick();
  const TriMesh egg = test::mirror_symmetric_egg();
  std::vector<int> perm;  // perm[id in A] = id in B
  const TriMesh moved = test::renumber(test::rigid_motion(egg, 11, 5.0), 4, &perm);
  std::vector<int> inverse(perm.size());
  for (std::size_t i = 0; i < perm.size(); ++i) inverse[static_cast<std::size_t>(perm[i])] = static_cast<int>(i);
  // The mirror partner of each vertex of A (x → −x), by position.
  Vertices mirrored = egg.V;
  mirrored.col(0) *= -1.0;
  const std::vector<int> mirror = nearest_vertices(mirrored, egg.V);

  const DenseShape a = dense_shape(egg, egg, o);
  const DenseShape b = dense_shape(moved, moved, o);
  const DenseMap map = dense_match(a, b, o, 2);
  ASSERT_EQ(map.target.size(), egg.V.rows());
  EXPECT_GE(share_near(a, map.target, inverse, [](int i) { return i; }), 0.95);
  const DenseMap one_thread = dense_match(a, b, o, 1);
  EXPECT_EQ(map.target, one_thread.target) << "the thread count changed the map";
  EXPECT_EQ(map.cost, one_thread.cost);

  // B with its faces turned inward: preserving orientation now means the mirror.
  const DenseShape inward = dense_shape(flipped_faces(moved), flipped_faces(moved), o);
  const DenseMap mirror_map = dense_match(a, inward, o, 2);
  EXPECT_GE(share_near(a, mirror_map.target, inverse, [&](int i) { return mirror[static_cast<std::size_t>(i)]; }),
            0.95);
}

TEST(DenseMatch, CarriesTheMapThroughTheResampledMeshesToTheInputIds) {
  const DenseMatchOptions o = quick();
  const TriMesh egg = test::mirror_symmetric_egg();  // 642 vertices
  const TriMesh moved = test::renumber(test::rigid_motion(egg, 5, 2.0), 9);
  ResampleOptions half;
  half.vertices = 320;
  const DenseShape a = dense_shape(egg, resample(egg, half), o);
  const DenseShape b = dense_shape(moved, resample(moved, half), o);
  ASSERT_EQ(a.mesh.V.rows(), 320);
  // Each input vertex's mesh vertex, and each mesh vertex's input vertex,
  // is a nearest one (checked against brute force: ties may pick either).
  for (const DenseShape* s : {&a, &b}) {
    ASSERT_EQ(s->mesh_of_input.size(), static_cast<std::size_t>(s->input.V.rows()));
    ASSERT_EQ(s->input_of_mesh.size(), static_cast<std::size_t>(s->mesh.V.rows()));
    for (Eigen::Index i = 0; i < s->input.V.rows(); ++i) {
      const int m = s->mesh_of_input[static_cast<std::size_t>(i)];
      EXPECT_DOUBLE_EQ((s->mesh.V.row(m) - s->input.V.row(i)).norm(),
                       test::nearest_distance(s->input.V.row(i), s->mesh.V));
    }
    for (Eigen::Index m = 0; m < s->mesh.V.rows(); ++m) {
      const int i = s->input_of_mesh[static_cast<std::size_t>(m)];
      EXPECT_DOUBLE_EQ((s->input.V.row(i) - s->mesh.V.row(m)).norm(),
                       test::nearest_distance(s->mesh.V.row(m), s->input.V));
    }
  }
  // The map of input ids is the resampled meshes' map, carried: input
  // vertex i of A, its mesh vertex, that vertex's image on B's mesh, and
  // the input vertex of B nearest to it; its cost that of the mesh pair.
  const DenseMap map = dense_match(a, b, o, 2);
  ASSERT_EQ(map.target.size(), static_cast<std::size_t>(egg.V.rows()));
  ASSERT_EQ(map.points.target.size(), static_cast<std::size_t>(a.mesh.V.rows()));
  for (std::size_t i = 0; i < map.target.size(); ++i) {
    const auto v = static_cast<std::size_t>(a.mesh_of_input[i]);
    const int image = map.points.target[v];
    ASSERT_GE(image, 0);
    ASSERT_LT(image, b.mesh.V.rows());
    EXPECT_EQ(map.target[i], b.input_of_mesh[static_cast<std::size_t>(image)]) << i;
    EXPECT_EQ(map.cost[i], map.points.distance[v]) << i;
  }
}

}  // namespace
}  // namespace isc
