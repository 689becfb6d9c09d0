#include "isc/pipeline/match_evaluation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "isc/io/mesh_io.h"
#include "support/files.h"
#include "support/shapes.h"
#include "support/told_progress.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

using test::Told;

struct MatchEvaluationTest : ::testing::Test {
  void SetUp() override {
    dir = test::fresh_test_folder("match_evaluation_");
    // Two poses of one numbering (a rigid motion), and a mesh alone in its class.
    write_mesh((dir / "a.off").string(), test::bumpy_torus(24, 12));
    write_mesh((dir / "b.off").string(), test::rigid_motion(test::bumpy_torus(24, 12), 3));
    write_mesh((dir / "c.off").string(), test::icosphere(2));
    std::ofstream(dir / "broken.off") << "OFF\n3 1 0\n0 0 0\n";
    intake.vertices = 0;
    descriptor.order = RowOrder::Sampling;
    descriptor.samples = 30;
    descriptor.eigenpairs = 40;
    run.threads = 2;
  }
  std::string manifest(const std::string& rows) const {
    const std::string path = (dir / "pairs.csv").string();
    std::ofstream(path) << "file,class\n" << rows;
    return path;
  }
  fs::path dir;
  IntakeOptions intake;
  DescriptorOptions descriptor;
  MatchEvaluationOptions run;
};

TEST_F(MatchEvaluationTest, ScoresEverySameClassPairAndDescribesOnlyTheMeshesPairsUse) {
  Told told;
  const MatchEvaluation e = evaluate_point_matches(manifest("a.off,ring\nc.off,ball\nb.off,ring\n"), intake, descriptor,
                                                   false, run, told.callbacks());
  ASSERT_EQ(e.entries.size(), 3u);
  ASSERT_EQ(e.pairs.size(), 1u);
  EXPECT_EQ(e.pairs[0].a, 0u);
  EXPECT_EQ(e.pairs[0].b, 2u);
  EXPECT_TRUE(e.pairs[0].error.empty()) << e.pairs[0].error;
  EXPECT_EQ(e.pairs[0].score.errors.size(), 30u) << "a match per sample";
  EXPECT_EQ(e.pairs[0].score.chance.size(), 30u);
  EXPECT_EQ(e.curve.count, 30u);
  EXPECT_EQ(e.chance.count, 30u);
  EXPECT_EQ(e.failed_pairs, 0u);
  EXPECT_EQ(told.stages, (std::vector<std::pair<std::string, std::size_t>>{{"described", 2}, {"matched pairs:", 1}}))
      << "c.off, alone in its class, is not described";
  EXPECT_EQ(told.done.size(), 3u);

  // The result does not depend on the threads.
  run.threads = 1;
  const MatchEvaluation one =
      evaluate_point_matches(manifest("a.off,ring\nc.off,ball\nb.off,ring\n"), intake, descriptor, false, run);
  EXPECT_EQ(one.pairs[0].score.errors, e.pairs[0].score.errors);
  EXPECT_EQ(one.pairs[0].score.chance, e.pairs[0].score.chance);
}

TEST_F(MatchEvaluationTest, AFailedMeshSkipsItsPairsAndIsToldOnce) {
  Told told;
  const std::string broken = (dir / "broken.off").string();
  const MatchEvaluation e = evaluate_point_matches(manifest("a.off,ring\nbroken.off,ring\nb.off,ring\n"), intake,
                                                   descriptor, false, run, told.callbacks());
  ASSERT_EQ(e.pairs.size(), 3u);
  EXPECT_EQ(e.pairs[0].error, "skipped: " + broken + " failed");
  EXPECT_EQ(e.pairs[1].error, "");
  EXPECT_EQ(e.pairs[2].error, "skipped: " + broken + " failed");
  EXPECT_EQ(e.failed_pairs, 2u);
  ASSERT_EQ(told.errors.size(), 1u) << "the mesh's failure, not its skipped pairs";
  EXPECT_EQ(told.errors[0].rfind(broken + ": ", 0), 0u) << told.errors[0];
}

TEST_F(MatchEvaluationTest, NoPairOrNoWorkingPairIsAnError) {
  const std::string lonely = manifest("a.off,ring\nc.off,ball\n");
  try {
    evaluate_point_matches(lonely, intake, descriptor, false, run);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), lonely + ": no two meshes share a class, so nothing to match");
  }
  const std::string failing = manifest("a.off,ring\nbroken.off,ring\n");
  try {
    evaluate_point_matches(failing, intake, descriptor, false, run);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), failing + ": every pair failed");
  }
}

TEST_F(MatchEvaluationTest, DenseMapsScoreEveryInputVertexOrTheSamplesAsked) {
  DenseMatchOptions dense;
  dense.spectral.eigenpairs = 30;
  dense.bases = {6};
  dense.select_at = 10;
  dense.zoomout.to = 20;
  Told told;
  run.error_samples = 50;
  const MatchEvaluation e =
      evaluate_dense_matches(manifest("a.off,ring\nb.off,ring\n"), intake, dense, run, told.callbacks());
  ASSERT_EQ(e.pairs.size(), 1u);
  EXPECT_TRUE(e.pairs[0].error.empty()) << e.pairs[0].error;
  EXPECT_EQ(e.pairs[0].score.errors.size(), 50u);
  EXPECT_EQ(told.stages, (std::vector<std::pair<std::string, std::size_t>>{{"described", 2}, {"matched pairs:", 1}}));
}

}  // namespace
}  // namespace isc
