#include "isc/descriptor/descriptor.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "isc/report/descriptor_png.h"
#include "isc/report/png.h"
#include "support/same_bytes.h"
#include "support/shapes.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

/// Normalized correlation coefficient of two equal-size descriptors, by
/// OpenCV's matchTemplate (what classification uses).
double ccoeff_normed(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat result;
  cv::matchTemplate(a, b, result, cv::TM_CCOEFF_NORMED);
  return result.at<float>(0, 0);
}

/// A descriptor file's text (uncompressed: not .gz).
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

using test::same_bytes;

TEST(Descriptor, ColumnQuantilesInterpolateBetweenRanks) {
  // 5 sorted rows read at 3 evenly spaced ranks: 0, 2 and 4 exactly; at 5
  // ranks the rows themselves; at 9 the midpoints between them too.
  cv::Mat sorted(5, 2, CV_32FC1);
  for (int r = 0; r < 5; ++r) {
    sorted.at<float>(r, 0) = static_cast<float>(r * r);  // 0 1 4 9 16
    sorted.at<float>(r, 1) = static_cast<float>(-10 + r);
  }
  const cv::Mat three = column_quantiles(sorted, 3);
  ASSERT_EQ(three.size(), cv::Size(2, 3));
  EXPECT_EQ(three.at<float>(0, 0), 0.0f);
  EXPECT_EQ(three.at<float>(1, 0), 4.0f);
  EXPECT_EQ(three.at<float>(2, 0), 16.0f);
  EXPECT_EQ(three.at<float>(1, 1), -8.0f);
  EXPECT_TRUE(same_bytes(column_quantiles(sorted, 5), sorted));
  const cv::Mat nine = column_quantiles(sorted, 9);
  EXPECT_EQ(nine.at<float>(1, 0), 0.5f);   // between 0 and 1
  EXPECT_EQ(nine.at<float>(7, 0), 12.5f);  // between 9 and 16
  EXPECT_EQ(nine.at<float>(8, 1), -6.0f);
  // One row: every quantile is that row.
  const cv::Mat one = column_quantiles(sorted.row(2).clone(), 4);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(one.at<float>(r, 0), 4.0f);
  EXPECT_THROW(column_quantiles(sorted, 1), InvalidInput);
}

TEST(Descriptor, DefaultShapeIs500By12AndDeterministic) {
  // 560 vertices: enough for the default 500 samples, small enough that five
  // whole describe() runs stay cheap under the sanitizers.
  const TriMesh mesh = test::bumpy_torus(28, 20);
  const Descriptor a = describe(mesh);
  EXPECT_EQ(a.matrix.rows, 500);
  EXPECT_EQ(a.matrix.cols, 12);
  EXPECT_EQ(a.matrix.type(), CV_32FC1);
  EXPECT_TRUE(cv::checkRange(a.matrix));
  EXPECT_EQ(a.samples.size(), 500u);
  const Descriptor b = describe(mesh);
  EXPECT_TRUE(same_bytes(a.matrix, b.matrix));
  EXPECT_EQ(a.samples, b.samples);
  for (int threads : {2, 3, 0}) EXPECT_TRUE(same_bytes(a.matrix, describe(mesh, {}, threads).matrix)) << threads;
}

TEST(Descriptor, InvariantUnderRigidMotionScalingAndRenumbering) {
  const TriMesh mesh = test::bumpy_torus(50, 40);
  const Descriptor reference = describe(mesh);
  const TriMesh moved = test::renumber(test::rigid_motion(mesh, 21, 3.7), 5);
  const Descriptor other = describe(moved);
  // Tolerance: the heat method's distances differ in rounding on the moved
  // copy, which can change late farthest-point choices; the rows as a whole
  // must still correlate almost perfectly.
  EXPECT_GT(ccoeff_normed(reference.matrix, other.matrix), 0.98);  // column-sorted rows
  // Rows in canonical order pair up samples by their field value, which a
  // changed late sample disturbs more: the acceptance bound of 0.95.
  DescriptorOptions canonical;
  canonical.order = RowOrder::Canonical;
  EXPECT_GT(ccoeff_normed(describe(mesh, canonical).matrix, describe(moved, canonical).matrix), 0.95);
}

/// The largest difference between two float matrices or vectors of one
/// size, relative to the largest magnitude in `a`.
double relative_difference(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_INF) / cv::norm(a, cv::NORM_INF);
}
double relative_difference(const std::vector<float>& a, const std::vector<float>& b) {
  return relative_difference(cv::Mat(a, false), cv::Mat(b, false));
}

// Issue 30: a mesh, resampled as the pipeline does, and its copies moved by
// 1e7 or scaled by 1e3 and 1e-3 have the same descriptor within round-off.
// Tolerance 1e-6 of the largest entry: the copies are resampled to the same
// faces (resample_test), their vertices within 2e-9 of the extent (the
// rounding of coordinates near 1e7) or 4e-12 (scaled); the spectrum,
// geodesics and charts carry that into the entries at 4e-9 of the largest
// (measured; the scaled copies give the same bits), where a different
// resampling changes them by tenths. This torus resampled alike in the old
// frame too (its costs are far apart); man.off, whose copy did not, is
// BankCli.DefaultBankScoresMovedAndScaledCopiesAlike.
TEST(Descriptor, ResampledMovedOrScaledCopiesHaveTheSameDescriptor) {
  const TriMesh in = test::dyadic_lumpy_torus(60, 30);  // 1800 vertices, extent about 3
  const ResampleOptions resampling{1000};
  DescriptorOptions options;
  options.samples = 200;
  options.eigenpairs = 100;
  const Descriptor base = describe(resample(in, resampling), options);
  auto expect_same = [&](const TriMesh& copy, const std::string& what) {
    const Descriptor d = describe(resample(copy, resampling), options);
    EXPECT_EQ(d.samples, base.samples) << what;
    EXPECT_LE(relative_difference(base.matrix, d.matrix), 1e-6) << what;
    EXPECT_LE(relative_difference(base.global.shape_dna, d.global.shape_dna), 1e-6) << what;
    EXPECT_LE(relative_difference(base.global.harmonics, d.global.harmonics), 1e-6) << what;
  };
  TriMesh copy = in;
  copy.V.rowwise() += Eigen::RowVector3d(1e7 + 0.375, -2.5e6, 1000.25);  // exact (a dyadic mesh)
  expect_same(copy, "moved by 1e7");
  for (const double scale : {1e3, 1e-3}) {
    copy.V = scale * in.V;
    expect_same(copy, "scaled by " + std::to_string(scale));
  }
}

TEST(Descriptor, RowOrders) {
  const TriMesh mesh = test::bumpy_torus(50, 40);
  DescriptorOptions options;
  options.samples = 200;
  options.order = RowOrder::Sampling;
  const Descriptor sampling = describe(mesh, options);
  options.order = RowOrder::Canonical;
  const Descriptor canonical = describe(mesh, options);
  options.order = RowOrder::ColumnSorted;
  const Descriptor sorted = describe(mesh, options);
  // Same rows, reordered: canonical is a permutation of the sampling order.
  std::vector<int> a = sampling.samples, b = canonical.samples;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  for (int r = 0; r < canonical.matrix.rows; ++r) {
    const auto it = std::find(sampling.samples.begin(), sampling.samples.end(), canonical.samples[r]);
    const int s = static_cast<int>(it - sampling.samples.begin());
    EXPECT_TRUE(same_bytes(canonical.matrix.row(r).clone(), sampling.matrix.row(s).clone()));
  }
  // Sorted: every column ascending, and holding the same values.
  for (int c = 0; c < sorted.matrix.cols; ++c) {
    for (int r = 1; r < sorted.matrix.rows; ++r)
      EXPECT_LE(sorted.matrix.at<float>(r - 1, c), sorted.matrix.at<float>(r, c));
    cv::Mat col;
    cv::sort(sampling.matrix.col(c).clone(), col, cv::SORT_EVERY_COLUMN | cv::SORT_ASCENDING);
    EXPECT_TRUE(same_bytes(col, sorted.matrix.col(c).clone()));
  }
}

TEST(Descriptor, EveryRowOrderComesFromTheSamplingForm) {
  const TriMesh mesh = test::torus(30, 12, 1.0, 0.4);
  DescriptorOptions options;
  options.samples = 80;
  options.eigenpairs = 60;
  for (const RowOrder order : enum_values<RowOrder>())
    for (const int quantiles : {0, 20}) {
      if (quantiles != 0 && order != RowOrder::ColumnSorted) continue;
      options.order = order;
      options.quantiles = quantiles;
      const DescriptorOptions base = sampling_form(options);
      EXPECT_EQ(base.order, order == RowOrder::ColumnSorted ? RowOrder::Sampling : order);
      EXPECT_EQ(base.quantiles, 0);
      const cv::Mat made = from_sampling_form(describe(mesh, base).matrix, options);
      EXPECT_TRUE(same_bytes(made, describe(mesh, options).matrix)) << to_string(order) << " " << quantiles;
      EXPECT_EQ(made.rows, options.rows());
    }
}

TEST(Descriptor, AnyRingsAndBinsAndAllTimesAsColumns) {
  const TriMesh mesh = test::bumpy_torus(50, 40);
  DescriptorOptions options;
  options.samples = 100;
  options.radii = {0.05, 0.1, 0.15, 0.2, 0.25};
  options.angular_bins = 16;
  EXPECT_EQ(describe(mesh, options).matrix.cols, 80);
  options.radii = {0.1, 0.2, 0.3};
  options.angular_bins = 4;
  options.field = FieldMode::AllTimes;
  options.hks = hks_options_from_string("10,20,40");
  options.laplacian = LaplacianKind::Graph;
  EXPECT_EQ(describe(mesh, options).matrix.cols, 36);
}

TEST(Descriptor, BadInputIsRefused) {
  const TriMesh small = test::icosphere(2);  // 162 vertices
  EXPECT_THROW(describe(small), InvalidInput);
  DescriptorOptions options;
  options.samples = 50;
  options.radii = {10.0, 20.0};
  options.absolute_radii = true;
  try {
    describe(small, options);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the shape"), std::string::npos) << e.what();
  }
  options.radii = {0.3, 0.2};
  EXPECT_THROW(describe(small, options), InvalidInput);
  EXPECT_THROW(from_string<RowOrder>("random"), InvalidInput);
}

TEST(DescriptorOptions, SignaturesParseAndCountTheirColumns) {
  EXPECT_EQ(signatures_from_string("hks"), std::vector<SignatureKind>{SignatureKind::Hks});
  EXPECT_EQ(signatures_from_string("wks+hks"), (std::vector<SignatureKind>{SignatureKind::Wks, SignatureKind::Hks}));
  EXPECT_EQ(parameter_text(signatures_from_string("sihks+wks+hks")), "sihks+wks+hks");
  for (const char* bad : {"", "bogus", "hks+", "+hks", "hks++wks", "HKS", "hks wks"}) {
    try {
      signatures_from_string(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("unknown signature"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("(expected hks, wks or sihks)"), std::string::npos) << e.what();
    }
  }
  try {
    signatures_from_string("hks+wks+hks");
    FAIL() << "accepted a repeated signature";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("names hks twice"), std::string::npos) << e.what();
  }

  DescriptorOptions o;
  o.hks = hks_options_from_string("log:10");
  o.signature = signatures_from_string("hks+wks+sihks");
  EXPECT_EQ(o.signature_columns(), 10 + 100 + 6);
  EXPECT_EQ(o.field_count(), 3);  // mean: one field per signature
  EXPECT_EQ(o.columns(), 3 * 4 * 3);
  o.field = FieldMode::AllTimes;
  EXPECT_EQ(o.columns(), 3 * 4 * 116);
  o.energies = 20;
  o.frequencies = 4;
  EXPECT_EQ(o.columns(), 3 * 4 * 34);
  o.field = FieldMode::Single;
  o.time_index = 33;
  EXPECT_EQ(o.columns(), 12);
  EXPECT_NO_THROW(o.validate());
  o.time_index = 34;
  EXPECT_THROW(o.validate(), InvalidInput);

  const auto refused = [](auto change, const std::string& message) {
    DescriptorOptions bad;
    change(bad);
    try {
      bad.validate();
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused([](DescriptorOptions& b) { b.signature.clear(); }, "the number of signatures must be between 1 and 3");
  refused([](DescriptorOptions& b) { b.signature = {SignatureKind::Wks, SignatureKind::Wks}; }, "names wks twice");
  refused([](DescriptorOptions& b) { b.energies = 1; }, "energies must be between 2 and 10000, not 1");
  refused([](DescriptorOptions& b) { b.frequencies = 194; }, "frequencies must be between 1 and 193, not 194");
}

TEST(DescriptorOptions, TheDefaultSignatureIsLeftOutOfTheItems) {
  DescriptorOptions o;
  const std::string plain = to_string(o);
  EXPECT_EQ(plain.find("signature"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("energies"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("frequencies"), std::string::npos) << plain;
  o.energies = 50;  // does not apply without wks
  EXPECT_EQ(to_string(o), plain);
  o.signature = signatures_from_string("hks+wks");
  const std::string both = to_string(o);
  EXPECT_NE(both.find("signature=hks+wks times=log:100 energies=50 "), std::string::npos) << both;
  o.signature = signatures_from_string("wks+hks");
  EXPECT_NE(to_string(o), both);
  o.signature = signatures_from_string("sihks");
  EXPECT_NE(to_string(o).find("signature=sihks frequencies=6 "), std::string::npos) << to_string(o);
  EXPECT_EQ(to_string(o).find("times="), std::string::npos) << to_string(o);  // no HKS, no times
}

TEST(Descriptor, FieldsOfSeveralSignatures) {
  const TriMesh mesh = test::bumpy_torus(30, 12);
  DescriptorOptions o;
  o.eigenpairs = 60;
  o.hks = hks_options_from_string("log:10");
  const Eigen::MatrixXd hks_mean = descriptor_fields(mesh, o);
  ASSERT_EQ(hks_mean.cols(), 1);
  o.field = FieldMode::AllTimes;
  const Eigen::MatrixXd hks_all = descriptor_fields(mesh, o);
  ASSERT_EQ(hks_all.cols(), 10);

  o.signature = signatures_from_string("wks");
  o.energies = 20;
  const Eigen::MatrixXd wks_all = descriptor_fields(mesh, o);
  ASSERT_EQ(wks_all.cols(), 20);
  for (Eigen::Index j = 0; j < wks_all.cols(); ++j) {  // each column scaled to [0, 1]
    EXPECT_DOUBLE_EQ(wks_all.col(j).minCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(wks_all.col(j).maxCoeff(), 1.0);
  }
  o.signature = signatures_from_string("sihks");
  const Eigen::MatrixXd sihks_all = descriptor_fields(mesh, o);
  ASSERT_EQ(sihks_all.cols(), 6);

  // Stacked in the order given, each signature's columns as on its own.
  o.signature = signatures_from_string("hks+wks+sihks");
  const Eigen::MatrixXd all = descriptor_fields(mesh, o);
  ASSERT_EQ(all.cols(), 36);
  EXPECT_EQ(all.leftCols(10), hks_all);
  EXPECT_EQ(all.middleCols(10, 20), wks_all);
  EXPECT_EQ(all.rightCols(6), sihks_all);
  o.signature = signatures_from_string("wks+hks");
  const Eigen::MatrixXd swapped = descriptor_fields(mesh, o);
  EXPECT_EQ(swapped.leftCols(20), wks_all);
  EXPECT_EQ(swapped.rightCols(10), hks_all);

  // Mean: one field per signature, its columns averaged.
  o.field = FieldMode::Mean;
  const Eigen::MatrixXd means = descriptor_fields(mesh, o);
  ASSERT_EQ(means.cols(), 2);
  EXPECT_LT((means.col(0) - wks_all.rowwise().mean()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(means.col(1), hks_mean.col(0));

  // Single: the stacked columns.
  o.field = FieldMode::Single;
  o.time_index = 22;
  EXPECT_EQ(descriptor_fields(mesh, o).col(0), hks_all.col(2));

  // The descriptor has R·A columns per field.
  o.samples = 40;
  o.field = FieldMode::Mean;
  EXPECT_EQ(describe(mesh, o).matrix.cols, 24);
}

TEST(Descriptor, SihksFieldsDoNotChangeWithScale) {
  // The HKS log preset's times follow the spectrum too, so compare the raw
  // field of explicit times, which do not.
  const TriMesh mesh = test::bumpy_torus(30, 12);
  const TriMesh big = test::rigid_motion(mesh, 4, 2.5);
  DescriptorOptions o;
  o.eigenpairs = 60;
  o.field = FieldMode::AllTimes;
  o.signature = signatures_from_string("sihks");
  const Eigen::MatrixXd a = descriptor_fields(mesh, o), b = descriptor_fields(big, o);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6);
  o.signature = signatures_from_string("hks");
  o.hks = hks_options_from_string("0.05,0.1,0.2");
  EXPECT_GT((descriptor_fields(mesh, o) - descriptor_fields(big, o)).cwiseAbs().maxCoeff(), 0.1);
}

TEST(DescriptorIo, RoundTripAndPicture) {
  const fs::path dir = fs::path(ISC_TEST_TMP_DIR) / "descriptor_io";
  fs::remove_all(dir);
  fs::create_directories(dir);
  DescriptorRecord record;
  record.options.samples = 60;
  record.options.radii = {0.12, 0.25};
  record.options.hks = hks_options_from_string("5,50");
  record.options.order = RowOrder::ColumnSorted;
  record.options.eigenpairs = 60;
  record.descriptor = describe(test::bumpy_torus(40, 25), record.options);
  record.vertices = 2000;
  record.source = "torus.off";
  const std::string path = (dir / "torus.yml.gz").string();
  write_descriptor(path, record);
  const DescriptorRecord back = read_descriptor(path);
  EXPECT_TRUE(same_bytes(back.descriptor.matrix, record.descriptor.matrix));
  EXPECT_EQ(back.descriptor.samples, record.descriptor.samples);
  EXPECT_EQ(back.options.radii, record.options.radii);
  EXPECT_EQ(back.options.hks.times, record.options.hks.times);
  EXPECT_EQ(back.options.order, RowOrder::ColumnSorted);
  EXPECT_EQ(back.source, "torus.off");
  // A second write gives the same bytes.
  const std::string again = (dir / "again.yml.gz").string();
  write_descriptor(again, record);
  std::ifstream f1(path, std::ios::binary), f2(again, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f1), {}), std::string(std::istreambuf_iterator<char>(f2), {}));

  write_descriptor_png((dir / "torus.png").string(), record.descriptor.matrix);
  const cv::Mat image = read_png((dir / "torus.png").string());
  EXPECT_EQ(image.rows, 60 * 2);
  EXPECT_EQ(image.cols, 8 * 16);

  // The default signature leaves no node behind; another is read back.
  const std::string plain = (dir / "torus.yml").string();
  write_descriptor(plain, record);
  EXPECT_EQ(slurp(plain).find("signature"), std::string::npos);
  EXPECT_EQ(slurp(plain).find("wks_energies"), std::string::npos);
  {
    DescriptorRecord wks = record;
    wks.options.signature = signatures_from_string("hks+wks");
    wks.options.energies = 12;
    wks.options.field = FieldMode::AllTimes;
    wks.descriptor = describe(test::bumpy_torus(50, 40), wks.options);
    const std::string other = (dir / "wks.yml").string();
    write_descriptor(other, wks);
    const std::string text = slurp(other);
    EXPECT_NE(text.find("\nsignature: hks+wks\n"), std::string::npos) << text.substr(0, 600);
    EXPECT_NE(text.find("wks_energies: 12"), std::string::npos);
    const DescriptorRecord read_back = read_descriptor(other);
    EXPECT_EQ(read_back.options.signature, wks.options.signature);
    EXPECT_EQ(read_back.options.energies, 12);
    EXPECT_EQ(to_string(read_back.options), to_string(wks.options));
    EXPECT_EQ(read_back.descriptor.matrix.cols, 2 * 4 * 14);
    // A misspelt signature is refused with the choices.
    std::string bad = text;
    bad.replace(bad.find("hks+wks"), 7, "hks+wk");
    std::ofstream(dir / "wk.yml") << bad;
    try {
      read_descriptor((dir / "wk.yml").string());
      FAIL() << "read a bad signature";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown signature 'wk' (expected hks, wks or sihks)"), std::string::npos)
          << e.what();
    }
  }

  // A tampered parameter is refused, not read as something else.
  {
    DescriptorRecord tampered = record;
    const std::string good = (dir / "tampered.yml").string();
    write_descriptor(good, tampered);
    std::ifstream in(good);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("hks_preset: explicit");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, std::string("hks_preset: explicit").size(), "hks_preset: bogus");
    std::ofstream(good) << text;
    EXPECT_THROW(read_descriptor(good), IoError);
  }
  std::ofstream(dir / "bad.yml") << "%YAML:1.0\nformat: something\n";
  EXPECT_THROW(read_descriptor((dir / "bad.yml").string()), IoError);
  EXPECT_THROW(read_descriptor((dir / "missing.yml.gz").string()), IoError);
}

TEST(Descriptor, ToscaPosesAreCloserWithinAClass) {
  const fs::path dir = fs::path(ISC_DATA_DIR) / "tosca-dev" / "meshes";
  const std::vector<std::string> names = {"cat0", "cat2", "horse0", "horse5", "centaur0", "centaur1"};
  for (const auto& n : names)
    if (!fs::exists(dir / (n + ".off"))) GTEST_SKIP() << "TOSCA set not found in " << dir;
  std::vector<cv::Mat> d;
  for (const auto& n : names) {
    const TriMesh mesh = resample(repair_mesh(read_mesh((dir / (n + ".off")).string())).mesh, {2000});
    d.push_back(describe(mesh).matrix);
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::size_t same = i ^ 1;  // the other pose of the same class
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (j / 2 == i / 2) continue;
      EXPECT_GT(ccoeff_normed(d[i], d[same]), ccoeff_normed(d[i], d[j])) << names[i] << " vs " << names[j];
    }
  }
}

}  // namespace
}  // namespace isc
