#include "isc/pipeline/describe_batch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "isc/descriptor/describe_file.h"
#include "isc/io/mesh_io.h"
#include "support/files.h"
#include "support/same_bytes.h"
#include "support/shapes.h"
#include "support/told_progress.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

using test::same_bytes;
using test::Told;

struct DescribeBatch : ::testing::Test {
  void SetUp() override {
    dir = test::fresh_test_folder("describe_batch_");
    meshes = {(dir / "torus.off").string(), (dir / "sphere.off").string(), (dir / "bumpy.off").string()};
    write_mesh(meshes[0], test::torus(24, 12, 1.0, 0.4));
    write_mesh(meshes[1], test::icosphere(2));
    write_mesh(meshes[2], test::bumpy_torus(24, 12));
    intake.vertices = 0;
    options.samples = 40;
    options.eigenpairs = 40;
    options.quantiles = 10;
    batch.no_cache = true;
  }
  std::string manifest(const std::vector<std::pair<std::string, std::string>>& rows) const {
    const std::string path = (dir / "manifest.csv").string();
    std::ofstream out(path);
    out << "file,class\n";
    for (const auto& [file, label] : rows) out << fs::path(file).filename().string() << ',' << label << '\n';
    return path;
  }
  fs::path dir;
  std::vector<std::string> meshes;
  IntakeOptions intake;
  DescriptorOptions options;
  BatchOptions batch;
};

TEST_F(DescribeBatch, ManifestGivesDescribeFilesDescriptorsLabelledInManifestOrder) {
  const std::string path = manifest({{meshes[0], "ring"}, {meshes[1], "ball"}, {meshes[2], "ring"}});
  Told told;
  batch.threads = 3;
  const LabelledSet set = describe_manifest(path, {}, intake, options, batch, told.callbacks(), 5);
  EXPECT_EQ(set.classes, (std::vector<std::string>{"ring", "ball"}));
  ASSERT_EQ(set.items.size(), 3u);
  EXPECT_EQ(set.listed, 3u);
  EXPECT_EQ(set.failed, 0u);
  EXPECT_EQ(set.truths, (std::vector<std::string>{"ring", "ball", "ring"}));
  const std::vector<int> labels = {0, 1, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    const FileDescriptor alone = describe_file(meshes[i], intake, options);
    EXPECT_TRUE(same_bytes(set.items[i].matrix, alone.descriptor.matrix)) << meshes[i];
    EXPECT_TRUE(same_bytes(set.items[i].points, matching_rows(alone.sampling_rows, 5))) << meshes[i];
    EXPECT_EQ(set.items[i].global.shape_dna, alone.descriptor.global.shape_dna);
    EXPECT_EQ(set.items[i].label, labels[i]);
    EXPECT_EQ(set.items[i].source, meshes[i]);
  }
  ASSERT_EQ(told.stages.size(), 1u);
  EXPECT_EQ(told.stages[0], (std::pair<std::string, std::size_t>{"described", 3}));
  EXPECT_EQ(told.done, (std::vector<std::size_t>{1, 2, 3})) << "counted once per mesh, in order, whatever the thread";
  EXPECT_EQ(told.totals, (std::vector<std::size_t>{3, 3, 3}));
  EXPECT_TRUE(told.errors.empty());
}

TEST_F(DescribeBatch, AFailingMeshIsCollectedAndToldNotThrown) {
  const std::string broken = (dir / "broken.off").string();
  std::ofstream(broken) << "OFF\n3 1 0\n0 0 0\n";
  Told told;
  const BatchResult r = describe_meshes({meshes[0], broken, meshes[1]}, intake, options, batch, told.callbacks());
  EXPECT_EQ(r.failed, 1u);
  ASSERT_EQ(r.descriptors.size(), 3u);
  EXPECT_TRUE(r.descriptors[0] && r.descriptors[2]);
  EXPECT_FALSE(r.descriptors[1]);
  EXPECT_EQ(r.errors[1].rfind(broken + ": ", 0), 0u) << r.errors[1];
  EXPECT_TRUE(r.errors[0].empty() && r.errors[2].empty());
  EXPECT_EQ(told.done, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(told.errors, (std::vector<std::string>{r.errors[1]}));
}

TEST_F(DescribeBatch, ThreadsAndTheCacheDoNotChangeTheDescriptors) {
  const BatchResult one = describe_meshes(meshes, intake, options, batch);
  batch.threads = 3;
  batch.no_cache = false;
  batch.cache = (dir / "cache").string();
  const BatchResult stored = describe_meshes(meshes, intake, options, batch);
  const BatchResult hit = describe_meshes(meshes, intake, options, batch);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    EXPECT_TRUE(same_bytes(*one.descriptors[i], *stored.descriptors[i])) << meshes[i];
    EXPECT_TRUE(same_bytes(*one.descriptors[i], *hit.descriptors[i])) << meshes[i];
  }
}

TEST_F(DescribeBatch, PointsTheDescriptorCannotGiveAreRefusedBeforeAnyWork) {
  Told told;
  try {
    describe_meshes(meshes, intake, options, batch, told.callbacks(), 41);
    FAIL() << "41 points of 40 samples";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "points must be between 0 and the number of samples (40)");
  }
  options.order = RowOrder::Canonical;
  EXPECT_THROW(describe_meshes(meshes, intake, options, batch, told.callbacks(), 5), ParameterError);
  EXPECT_TRUE(told.stages.empty() && told.done.empty());
}

TEST_F(DescribeBatch, EveryMeshFailedSaysWhetherItWasTheOnlyOne) {
  const std::string broken = (dir / "broken.off").string(), empty = (dir / "empty.off").string();
  std::ofstream(broken) << "OFF\n3 1 0\n0 0 0\n";
  std::ofstream(empty) << "";
  try {
    describe_manifest(manifest({{broken, "a"}}), {}, intake, options, batch);
    FAIL();
  } catch (const EveryMeshFailed& e) {
    EXPECT_TRUE(e.single);
    EXPECT_EQ(std::string(e.what()).rfind(broken + ": ", 0), 0u) << e.what();
  }
  const std::string path = manifest({{broken, "a"}, {empty, "b"}});
  try {
    describe_manifest(path, {}, intake, options, batch);
    FAIL();
  } catch (const EveryMeshFailed& e) {
    EXPECT_FALSE(e.single);
    EXPECT_EQ(std::string(e.what()), path + ": every mesh failed");
    EXPECT_EQ(e.first_error.rfind(broken + ": ", 0), 0u) << e.first_error;
  }
}

TEST_F(DescribeBatch, AClassOutsideTheGivenOnesNamesTheManifestLine) {
  const std::string path = manifest({{meshes[0], "ring"}, {meshes[1], "ball"}});
  try {
    describe_manifest(path, {"ring"}, intake, options, batch);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: class 'ball' is not in the bank");
  }
}

TEST_F(DescribeBatch, RepairsAreWarningsNamingTheMesh) {
  TriMesh doubled = test::icosphere(2);
  const Eigen::Index n = doubled.V.rows();
  doubled.V.conservativeResize(n + 1, 3);
  doubled.V.row(n) = doubled.V.row(0);  // an unused duplicate vertex
  const std::string path = (dir / "doubled.off").string();
  write_mesh(path, doubled);
  Told told;
  const BatchResult r = describe_meshes({path}, intake, options, batch, told.callbacks());
  EXPECT_EQ(r.failed, 0u);
  ASSERT_FALSE(told.warnings.empty());
  for (const std::string& w : told.warnings) EXPECT_EQ(w.rfind(path + ": ", 0), 0u) << w;
}

TEST(ThreadsPerItem, GivesLeftOverThreadsToEachItem) {
  EXPECT_EQ(threads_per_item(8, 2), 4);
  EXPECT_EQ(threads_per_item(8, 3), 2);
  EXPECT_EQ(threads_per_item(2, 10), 1);
  EXPECT_EQ(threads_per_item(4, 0), 4);
  EXPECT_EQ(threads_per_item(0, 3), 1);
}

}  // namespace
}  // namespace isc
