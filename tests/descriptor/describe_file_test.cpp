#include "isc/descriptor/describe_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"
#include "isc/io/mesh_io.h"
#include "support/files.h"
#include "support/same_bytes.h"
#include "support/shapes.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

using test::same_bytes;

struct DescribeFile : ::testing::Test {
  void SetUp() override {
    dir = test::fresh_test_folder("describe_file_");
    mesh = (dir / "torus.off").string();
    write_mesh(mesh, test::torus(24, 12, 1.0, 0.4));
    intake.vertices = 0;
    options.samples = 60;
    options.eigenpairs = 60;
    options.quantiles = 12;
  }
  fs::path dir;
  std::string mesh;
  IntakeOptions intake;
  DescriptorOptions options;  // column-sorted, 12 quantiles
};

TEST_F(DescribeFile, IsIntakeThenDescribeAndTheCacheGivesTheSameBytes) {
  const Descriptor expected = describe(intake_mesh(mesh, intake), options);
  const FileDescriptor plain = describe_file(mesh, intake, options);
  EXPECT_FALSE(plain.from_cache);
  EXPECT_TRUE(same_bytes(plain.descriptor.matrix, expected.matrix));
  EXPECT_EQ(plain.descriptor.samples, expected.samples);
  EXPECT_EQ(plain.sampling_rows.rows, 60) << "the sampling form keeps a row per sample";

  const DescriptorCache cache((dir / "cache").string());
  const FileDescriptor stored = describe_file(mesh, intake, options, &cache, 2);
  EXPECT_FALSE(stored.from_cache);
  const FileDescriptor hit = describe_file(mesh, intake, options, &cache, 1);
  EXPECT_TRUE(hit.from_cache);
  EXPECT_TRUE(same_bytes(hit.descriptor.matrix, expected.matrix));
  EXPECT_TRUE(same_bytes(hit.sampling_rows, plain.sampling_rows));
  EXPECT_EQ(hit.descriptor.samples, expected.samples);

  // Both row orders and every quantile count share the one entry.
  DescriptorOptions sampling = options;
  sampling.order = RowOrder::Sampling;
  sampling.quantiles = 0;
  const FileDescriptor other = describe_file(mesh, intake, sampling, &cache);
  EXPECT_TRUE(other.from_cache);
  EXPECT_TRUE(same_bytes(other.descriptor.matrix, plain.sampling_rows));
  // Stricter intake settings are another key: never served from a looser run.
  IntakeOptions strict = intake;
  strict.strict = true;
  EXPECT_FALSE(describe_file(mesh, strict, options, &cache).from_cache);
  EXPECT_EQ(intake_key_text(intake), "strict=0 max-input-vertices=10000000");
}

TEST_F(DescribeFile, OfAMeshInMemoryIsThatOfItsFile) {
  const FileDescriptor from_file = describe_file(mesh, intake, options);
  const FileDescriptor from_memory = describe_mesh(read_mesh(mesh), intake, options, 2);
  EXPECT_TRUE(same_bytes(from_memory.descriptor.matrix, from_file.descriptor.matrix));
  EXPECT_TRUE(same_bytes(from_memory.sampling_rows, from_file.sampling_rows));
  EXPECT_EQ(from_memory.descriptor.samples, from_file.descriptor.samples);
  EXPECT_EQ(from_memory.descriptor.global.shape_dna, from_file.descriptor.global.shape_dna);
  EXPECT_EQ(from_memory.descriptor.global.harmonics, from_file.descriptor.global.harmonics);
  EXPECT_EQ(from_memory.sampling_rows.rows, options.samples) << "the sampling form keeps a row per sample";
  EXPECT_EQ(from_memory.descriptor.matrix.rows, options.quantiles);
}

TEST(PointRows, AreAFarthestPointSamplingInTheSamplingAndSortedOrdersOnly) {
  DescriptorOptions o;  // sorted, 500 samples
  EXPECT_EQ(point_rows_unavailable(o, 0), "");
  EXPECT_EQ(point_rows_unavailable(o, 100), "");
  EXPECT_EQ(point_rows_unavailable(o, 500), "");
  EXPECT_EQ(point_rows_unavailable(o, 501), "points must be between 0 and the number of samples (500)");
  EXPECT_EQ(point_rows_unavailable(o, -1), "points must be between 0 and the number of samples (500)");
  o.order = RowOrder::Sampling;
  EXPECT_EQ(point_rows_unavailable(o, 100), "");
  o.order = RowOrder::Canonical;
  EXPECT_EQ(point_rows_unavailable(o, 0), "");
  EXPECT_EQ(point_rows_unavailable(o, 100),
            "points needs the sampling or sorted row order (the canonical order reorders the samples)");
}

/// x rounded to the nearest IEEE half, ties to even, worked out in double:
/// the spacing of halves is 2^(e − 10) for x in [2^e, 2^(e+1)), e ≥ −14,
/// and 2^−24 below 2^−14 (subnormals).
double nearest_half(double x) {
  if (x == 0.0) return x;
  const int e = std::max(static_cast<int>(std::floor(std::log2(std::abs(x)))), -14);
  const double spacing = std::ldexp(1.0, e - 10);
  return std::nearbyint(x / spacing) * spacing;
}

TEST(MatchingRows, AreTheFirstRowsEachValueRoundedToTheNearestHalf) {
  cv::Mat rows(40, 7, CV_32FC1);
  cv::RNG rng(7);
  for (int r = 0; r < rows.rows; ++r)
    for (int c = 0; c < rows.cols; ++c) rows.at<float>(r, c) = static_cast<float>(std::exp(rng.uniform(-16.0, 1.5)));
  // Exact halves stay; 1 + 2⁻¹¹ is a tie between 1 and 1 + 2⁻¹⁰ and goes
  // to the even one, 1; 1 + 3·2⁻¹² goes up; a subnormal half and zero.
  const float given[] = {1.0f, 1.0f + 0x1p-11f, 1.0f + 0x3p-12f, 0.1f, 3.999f, 1e-6f, 0.0f};
  for (int c = 0; c < 7; ++c) rows.at<float>(0, c) = given[c];
  const float expected[] = {
      1.0f, 1.0f, 1.0f + 0x1p-10f, 0.0999755859375f, 3.998046875f, static_cast<float>(nearest_half(1e-6)), 0.0f};

  const cv::Mat kept = matching_rows(rows, 30);
  ASSERT_EQ(kept.type(), CV_32FC1);
  ASSERT_EQ(kept.rows, 30);
  ASSERT_EQ(kept.cols, 7);
  for (int c = 0; c < 7; ++c) EXPECT_EQ(kept.at<float>(0, c), expected[c]) << "column " << c;
  for (int r = 0; r < kept.rows; ++r)
    for (int c = 0; c < kept.cols; ++c) {
      const double x = rows.at<float>(r, c), y = kept.at<float>(r, c);
      EXPECT_EQ(y, nearest_half(x)) << r << ", " << c;
      if (x >= 0x1p-14) {
        EXPECT_LE(std::abs(y - x), 0x1p-11 * x);
      }
    }
  EXPECT_TRUE(matching_rows(rows, 0).empty());
  EXPECT_EQ(matching_rows(rows, 40).rows, 40);
  EXPECT_THROW(matching_rows(rows, 41), InvalidInput);
  EXPECT_THROW(matching_rows(rows, -1), InvalidInput);
}

TEST_F(DescribeFile, AHitPassesOnTheRepairsOfTheRunThatMadeTheEntry) {
  // Two components and a duplicated vertex: the intake repairs both.
  TriMesh needy = test::two_spheres();
  needy.V.conservativeResize(needy.V.rows() + 1, 3);
  needy.V.row(needy.V.rows() - 1) = needy.V.row(needy.F(0, 0));
  needy.F(0, 0) = static_cast<int>(needy.V.rows() - 1);
  const std::string path = (dir / "two.off").string();
  write_mesh(path, needy);
  const DescriptorCache cache((dir / "cache").string());
  std::vector<std::string> cold, warm, uncached;
  const auto into = [](std::vector<std::string>& notes) {
    return [&notes](const std::string& note) { notes.push_back(note); };
  };
  const FileDescriptor miss = describe_file(path, intake, options, &cache, 1, into(cold));
  const FileDescriptor hit = describe_file(path, intake, options, &cache, 1, into(warm));
  describe_file(path, intake, options, nullptr, 1, into(uncached));
  EXPECT_FALSE(miss.from_cache);
  EXPECT_TRUE(hit.from_cache);
  ASSERT_EQ(cold.size(), 2u) << "a merge and a component dropped";
  EXPECT_EQ(warm, cold);
  EXPECT_EQ(uncached, cold);
  EXPECT_TRUE(same_bytes(hit.descriptor.matrix, miss.descriptor.matrix));
}

TEST_F(DescribeFile, AStoreThatFailsIsReportedAndTheResultStillGiven) {
  const fs::path blocker = dir / "not-a-folder";
  std::ofstream(blocker) << "a file where the cache folder should be";
  const DescriptorCache cache((blocker / "cache").string());
  std::vector<std::string> failures;
  const FileDescriptor d =
      describe_file(mesh, intake, options, &cache, 1, {}, [&](const std::string& why) { failures.push_back(why); });
  EXPECT_FALSE(d.from_cache);
  EXPECT_EQ(d.descriptor.matrix.rows, 12);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].find("not-a-folder"), std::string::npos) << failures[0];
}

TEST_F(DescribeFile, ErrorsNameTheFile) {
  const std::string missing = (dir / "missing.off").string();
  try {
    describe_file(missing, intake, options);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
  DescriptorOptions too_many = options;
  too_many.samples = 100000;
  too_many.quantiles = 0;
  try {
    describe_file(mesh, intake, too_many);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind(mesh + ": ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace isc
