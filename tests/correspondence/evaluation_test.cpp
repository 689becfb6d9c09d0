#include "isc/correspondence/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/correspondence/correspondence.h"
#include "isc/io/mesh_io.h"
#include "support/files.h"
#include "support/shapes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace evaluation_test {

namespace fs = std::filesystem;

DescriptorOptions point_options() {
  DescriptorOptions o;
  o.order = RowOrder::Sampling;
  return o;
}

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

TEST(SameClassPairs, EveryUnorderedPairOfALabelInRowOrder) {
  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(same_class_pairs({"cat", "dog", "cat", "dog", "cat", "wolf"}), (Pairs{{0, 2}, {0, 4}, {1, 3}, {2, 4}}));
  EXPECT_TRUE(same_class_pairs({"a", "b", "c"}).empty());
  EXPECT_TRUE(same_class_pairs({}).empty());
}

/// describe_points of `mesh` written as `name`, resampled to `vertices`
/// (0: as it is), 60 samples.
PointShape sixty_points(const TriMesh& mesh, const std::string& name, std::size_t vertices) {
  IntakeOptions intake;
  intake.vertices = vertices;
  DescriptorOptions o = point_options();
  o.samples = 60;
  o.eigenpairs = 60;
  return describe_points(test::write_test_mesh("evaluation", name, mesh), intake, o, false, 2);
}

TEST(DescribePoints, WithoutResamplingTheRowsCarryTheirOwnVertexIds) {
  const TriMesh mesh = test::torus(24, 12);
  const PointShape shape = sixty_points(mesh, "torus.off", 0);
  EXPECT_EQ(shape.path, (std::filesystem::path(ISC_TEST_TMP_DIR) / "evaluation" / "torus.off").string());
  EXPECT_EQ(shape.input.V.rows(), mesh.V.rows());
  ASSERT_EQ(shape.input_ids.size(), 60u);
  EXPECT_EQ(shape.input_ids, shape.descriptor.samples) << "a clean mesh taken as it is keeps its numbering";
}

TEST(DescribePoints, WithResamplingEachRowCarriesANearestInputVertex) {
  const TriMesh mesh = test::torus(40, 20);  // 800 vertices
  const PointShape shape = sixty_points(mesh, "torus800.off", 300);
  ASSERT_EQ(shape.mesh.V.rows(), 300);
  ASSERT_EQ(shape.input_ids.size(), 60u);
  for (std::size_t r = 0; r < shape.input_ids.size(); ++r) {
    const Eigen::RowVector3d p = shape.mesh.V.row(shape.descriptor.samples[r]);
    const int id = shape.input_ids[r];
    ASSERT_GE(id, 0);
    ASSERT_LT(id, mesh.V.rows());
    // Against brute force over the file's vertices (a tie may pick either).
    EXPECT_DOUBLE_EQ((mesh.V.row(id) - p).norm(), test::nearest_distance(p, mesh.V)) << "row " << r;
  }
}

TEST(ScorePair, AShapeMatchedToItselfScoresNearZeroAndFarBelowChance) {
  const std::string path = test::write_test_mesh("evaluation", "self.off", test::torus(30, 14, 1.0, 0.4));
  IntakeOptions intake;
  intake.vertices = 0;
  DescriptorOptions o = point_options();
  o.samples = 80;
  o.eigenpairs = 80;
  const PointShape shape = describe_points(path, intake, o, false, 2);
  const PairScore score = score_pair(shape, shape, 3);
  ASSERT_EQ(score.errors.size(), 80u);
  ASSERT_EQ(score.chance.size(), 80u);
  for (double e : score.errors) EXPECT_TRUE(e >= 0.0 && std::isfinite(e));
  // The torus has symmetries, so a point may match its mirror image; the
  // chance level shuffles the partners over the whole shape.
  EXPECT_LT(mean(score.errors), 0.5 * mean(score.chance));
  // Deterministic, seed included.
  const PairScore again = score_pair(shape, shape, 3);
  EXPECT_EQ(again.errors, score.errors);
  EXPECT_EQ(again.chance, score.chance);
  EXPECT_NE(score_pair(shape, shape, 4).chance, score.chance);
}

TEST(ScorePair, RefusesMeshesOfDifferentVertexCountsNamingBoth) {
  IntakeOptions intake;
  intake.vertices = 0;
  DescriptorOptions o = point_options();
  o.samples = 20;
  o.eigenpairs = 20;
  const std::string small = test::write_test_mesh("evaluation", "small.off", test::icosphere(2));
  const std::string large = test::write_test_mesh("evaluation", "large.off", test::icosphere(3));
  const PointShape a = describe_points(small, intake, o, false, 1), b = describe_points(large, intake, o, false, 1);
  for (const auto& [x, y] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    try {
      score_pair(*x, *y, 1);
      FAIL() << "expected InvalidInput";
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(small), std::string::npos) << what;
      EXPECT_NE(what.find(large), std::string::npos) << what;
      EXPECT_NE(what.find("share their vertex numbering"), std::string::npos) << what;
    }
  }
}

TEST(ScorePair, TwoToscaPosesMatchFarAboveChance) {
  const fs::path dir = fs::path(ISC_DATA_DIR) / "tosca-dev" / "meshes";
  if (!fs::exists(dir / "centaur0.off") || !fs::exists(dir / "centaur1.off"))
    GTEST_SKIP() << "TOSCA data not found in " << dir << " (configure with ../shared/data present)";
  const PointShape a = describe_points((dir / "centaur0.off").string(), IntakeOptions{}, point_options(), false, 2);
  const PointShape b = describe_points((dir / "centaur1.off").string(), IntakeOptions{}, point_options(), false, 2);
  const PairScore score = score_pair(a, b, 1);
  const ErrorCurve curve = error_curve(score.errors), chance = error_curve(score.chance);
  std::cout << "centaur0 -> centaur1: within 0.25 " << curve.fraction.back() << ", curve mean " << curve.mean_fraction
            << "; chance " << chance.fraction.back() << ", " << chance.mean_fraction << '\n';
  RecordProperty("within_0.25", std::to_string(curve.fraction.back()));
  RecordProperty("chance_within_0.25", std::to_string(chance.fraction.back()));
  // Measured: 0.61 within 0.25 (chance 0.18), curve mean 0.40 (chance 0.05).
  EXPECT_GT(curve.fraction.back(), 2.0 * chance.fraction.back())
      << "within 0.25: " << curve.fraction.back() << ", chance " << chance.fraction.back();
  EXPECT_GT(curve.mean_fraction, 3.0 * chance.mean_fraction);
}

}  // namespace evaluation_test
}  // namespace isc
