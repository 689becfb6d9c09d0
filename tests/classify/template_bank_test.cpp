#include "isc/classify/template_bank.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "isc/classify/classify.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/storage.h"
#include "support/files.h"
#include "support/refusals.h"
#include "support/same_bytes.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace template_bank_test {

namespace fs = std::filesystem;

constexpr int kRows = 50, kCols = 12;

using test::same_bytes;

/// The class's base pattern: uniform in [0, 1], a seed per class, so any two
/// classes are unrelated.
cv::Mat pattern(int cls) {
  cv::Mat m(kRows, kCols, CV_32FC1);
  cv::RNG rng(1000 + static_cast<std::uint64_t>(cls));
  rng.fill(m, cv::RNG::UNIFORM, 0.0f, 1.0f);
  return m;
}

cv::Mat noisy(const cv::Mat& base, std::uint64_t seed, double sigma) {
  cv::Mat noise(base.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  return base + noise;
}

/// `per_class` members of each of `classes` well separated classes, in
/// interleaved order (class 0, 1, 2, 0, 1, 2, ...).
std::vector<LabelledDescriptor> members(int classes, int per_class, std::uint64_t seed, double sigma = 0.05) {
  std::vector<LabelledDescriptor> out;
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < classes; ++c)
      out.push_back({noisy(pattern(c), seed + static_cast<std::uint64_t>(100 * c + i), sigma), c,
                     "c" + std::to_string(c) + "_" + std::to_string(i) + ".off"});
  return out;
}

const std::vector<std::string> kClasses = {"cat", "horse", "centaur"};

DescriptorOptions options_for_50_rows() {
  DescriptorOptions o;
  o.samples = kRows;  // read_bank checks the rows against it
  return o;
}

TemplateBank bank_of(BankMode mode, const std::vector<LabelledDescriptor>& items,
                     ColumnNormalization normalization = ColumnNormalization::ZScore) {
  return build_bank(kClasses, items, options_for_50_rows(), 2000, {mode, normalization, 0});
}

const std::vector<BankMode> kModes = {BankMode::Exemplar, BankMode::Mean, BankMode::All};

TEST(TemplateBank, ModeNamesRoundTrip) {
  for (auto mode : kModes) EXPECT_EQ(from_string<BankMode>(to_string(mode)), mode);
  EXPECT_EQ(to_string(BankMode::Exemplar), "exemplar");
  EXPECT_THROW(from_string<BankMode>("median"), InvalidInput);
}

TEST(TemplateBank, ClassifiesItsOwnMembersUnderEveryMetricAndMode) {
  const auto items = members(3, 4, 1);
  for (auto mode : kModes) {
    const TemplateBank bank = bank_of(mode, items);
    EXPECT_EQ(bank.templates.size(), mode == BankMode::All ? items.size() : 3u) << to_string(mode);
    for (const auto& item : items) {
      const auto all = classify_all(bank, item.matrix);
      ASSERT_EQ(all.size(), all_metrics().size());
      for (std::size_t m = 0; m < all_metrics().size(); ++m) {
        const MatchMetric metric = all_metrics()[m];
        const Prediction p = classify(bank, item.matrix, metric);
        EXPECT_EQ(p.label, item.label) << to_string(mode) << " " << to_string(metric) << " " << item.source;
        ASSERT_EQ(p.class_scores.size(), 3u);
        EXPECT_EQ(p.score, p.class_scores[static_cast<std::size_t>(p.label)]);
        for (double s : p.class_scores) EXPECT_FALSE(better_score(metric, s, p.score));
        EXPECT_EQ(all[m].label, p.label);
        EXPECT_EQ(all[m].score, p.score);
        EXPECT_EQ(all[m].class_scores, p.class_scores);
      }
    }
  }
}

TEST(TemplateBank, MeanTemplateIsTheMeanOfTheNormalizedMembers) {
  const auto items = members(3, 5, 2);
  for (auto normalization : {ColumnNormalization::ZScore, ColumnNormalization::None}) {
    const TemplateBank bank = bank_of(BankMode::Mean, items, normalization);
    ASSERT_EQ(bank.templates.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      const Template& t = bank.templates[static_cast<std::size_t>(c)];
      EXPECT_EQ(t.label, c);
      EXPECT_EQ(t.source, "mean of 5 meshes");
      cv::Mat sum = cv::Mat::zeros(kRows, kCols, CV_64FC1), term;
      for (const auto& item : items)
        if (item.label == c) {
          normalize_columns(item.matrix, normalization).convertTo(term, CV_64FC1);
          sum += term;
        }
      cv::Mat actual;
      t.matrix.convertTo(actual, CV_64FC1);
      EXPECT_EQ(t.matrix.type(), CV_32FC1);
      EXPECT_LT(cv::norm(actual, sum / 5.0, cv::NORM_INF), 1e-6) << to_string(normalization) << " class " << c;
    }
  }
  // The normalization matters: a zscore mean differs from the raw mean.
  EXPECT_GT(cv::norm(bank_of(BankMode::Mean, items).templates[0].matrix,
                     bank_of(BankMode::Mean, items, ColumnNormalization::None).templates[0].matrix, cv::NORM_INF),
            0.5);
}

TEST(TemplateBank, ExemplarIsTheMedoid) {
  // Five points on a line b + t·d, in shuffled order: the medoid is t = 2.
  const cv::Mat b = pattern(0), d = pattern(1) - 0.5;
  const std::vector<double> ts = {3, 0, 4, 2, 1};
  std::vector<LabelledDescriptor> line;
  for (double t : ts) line.push_back({b + t * d, 0, "t" + std::to_string(static_cast<int>(t))});
  line.push_back({pattern(2), 1, "other"});  // a class of one: its only member
  const TemplateBank bank = bank_of(BankMode::Exemplar, line, ColumnNormalization::None);
  ASSERT_EQ(bank.templates.size(), 2u);
  EXPECT_EQ(bank.templates[0].source, "t2");
  EXPECT_TRUE(same_bytes(bank.templates[0].matrix, line[3].matrix));
  EXPECT_EQ(bank.templates[1].source, "other");

  // After zscore: the member with the smallest summed distance to the
  // others' normalized descriptors, found by brute force.
  const auto items = members(3, 5, 3, 0.2);
  const TemplateBank z = bank_of(BankMode::Exemplar, items);
  ASSERT_EQ(z.templates.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    std::vector<const LabelledDescriptor*> group;
    for (const auto& item : items)
      if (item.label == c) group.push_back(&item);
    std::size_t best = 0;
    double best_sum = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < group.size(); ++i) {
      double sum = 0.0;
      for (const auto* other : group)
        sum += cv::norm(normalize_columns(group[i]->matrix, ColumnNormalization::ZScore),
                        normalize_columns(other->matrix, ColumnNormalization::ZScore), cv::NORM_L2);
      if (sum < best_sum) best_sum = sum, best = i;
    }
    const Template& t = z.templates[static_cast<std::size_t>(c)];
    EXPECT_EQ(t.source, group[best]->source);
    EXPECT_TRUE(same_bytes(t.matrix, normalize_columns(group[best]->matrix, ColumnNormalization::ZScore)));
  }

  // Two members are each other's medoid: the first in input order wins.
  const std::vector<LabelledDescriptor> two = {{pattern(4), 0, "first"}, {pattern(5), 0, "second"}};
  EXPECT_EQ(bank_of(BankMode::Exemplar, two).templates.at(0).source, "first");
}

TEST(TemplateBank, AllModeKeepsEveryMemberGroupedByClass) {
  const auto items = members(3, 3, 4);  // interleaved classes
  const TemplateBank bank = bank_of(BankMode::All, items);
  ASSERT_EQ(bank.templates.size(), items.size());
  std::size_t k = 0;
  for (int c = 0; c < 3; ++c)
    for (const auto& item : items) {
      if (item.label != c) continue;
      const Template& t = bank.templates[k++];
      EXPECT_EQ(t.label, c);
      EXPECT_EQ(t.source, item.source);
      EXPECT_TRUE(same_bytes(t.matrix, normalize_columns(item.matrix, ColumnNormalization::ZScore))) << item.source;
    }
  // Each member is its own best template: sqdiff 0 for its class.
  for (const auto& item : items)
    EXPECT_NEAR(classify(bank, item.matrix, MatchMetric::SqDiff).score, 0.0, 1e-3) << item.source;
}

TEST(TemplateBank, AClassWithoutMembersIsNeverPredicted) {
  auto items = members(3, 3, 5);
  items.erase(std::remove_if(items.begin(), items.end(), [](const auto& i) { return i.label == 1; }), items.end());
  for (auto mode : kModes) {
    const TemplateBank bank = bank_of(mode, items);
    EXPECT_EQ(bank.classes, kClasses);
    for (const auto& t : bank.templates) EXPECT_NE(t.label, 1);
    // Even a member of the missing class is given another label.
    for (auto metric : all_metrics()) {
      const Prediction p = classify(bank, noisy(pattern(1), 77, 0.05), metric);
      EXPECT_NE(p.label, 1) << to_string(mode) << " " << to_string(metric);
      EXPECT_EQ(p.class_scores[1], lower_is_better(metric) ? std::numeric_limits<double>::infinity()
                                                           : -std::numeric_limits<double>::infinity());
    }
  }
}

TEST(TemplateBank, QueriesAreNormalizedLikeTheTemplates) {
  const auto items = members(3, 4, 6);
  const TemplateBank bank = bank_of(BankMode::Mean, items);
  // An increasing affine map of every column changes nothing after zscore.
  const cv::Mat query = noisy(pattern(2), 99, 0.05);
  const cv::Mat mapped = query * 7.0 + 3.0;
  for (auto metric : all_metrics()) {
    const Prediction a = classify(bank, query, metric), b = classify(bank, mapped, metric);
    EXPECT_EQ(a.label, 2) << to_string(metric);
    EXPECT_EQ(b.label, 2) << to_string(metric);
    EXPECT_NEAR(a.score, b.score, 1e-3 * std::max(1.0, std::abs(a.score))) << to_string(metric);
  }
}

TEST(TemplateBank, BuildRefusesBadMembers) {
  const auto items = members(3, 2, 7);
  const auto opts = options_for_50_rows();
  EXPECT_THROW(build_bank(kClasses, {}, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
  EXPECT_THROW(build_bank({}, items, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
  auto bad = items;
  bad[3].label = 3;
  EXPECT_THROW(build_bank(kClasses, bad, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
  bad = items;
  bad[2].label = -1;
  EXPECT_THROW(build_bank(kClasses, bad, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
  bad = items;
  bad[4].matrix = bad[4].matrix.rowRange(0, 49).clone();
  EXPECT_THROW(build_bank(kClasses, bad, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
  bad = items;
  bad[1].matrix.convertTo(bad[1].matrix, CV_64FC1);
  EXPECT_THROW(build_bank(kClasses, bad, opts, 0, BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}),
               InvalidInput);
}

TEST(TemplateBank, ClassifyRefusesADescriptorOfAnotherShape) {
  const TemplateBank bank = bank_of(BankMode::Mean, members(3, 2, 8));
  const cv::Mat good = pattern(0);
  try {
    classify(bank, good.colRange(0, 11).clone(), MatchMetric::CCoeffNormed);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("50x11"), std::string::npos) << e.what();
  }
  EXPECT_THROW(classify(bank, good.rowRange(0, 49).clone(), MatchMetric::SqDiff), InvalidInput);
  cv::Mat bigger;
  cv::vconcat(good, good, bigger);  // a larger image would slide: still refused
  EXPECT_THROW(classify(bank, bigger, MatchMetric::SqDiff), InvalidInput);
  cv::Mat doubles;
  good.convertTo(doubles, CV_64FC1);
  EXPECT_THROW(classify(bank, doubles, MatchMetric::SqDiff), InvalidInput);
  EXPECT_THROW(classify_all(bank, doubles), InvalidInput);
  TemplateBank empty = bank;
  empty.templates.clear();
  EXPECT_THROW(classify(empty, good, MatchMetric::SqDiff), InvalidInput);
}

// ---- files ----------------------------------------------------------------

class BankFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(ISC_TEST_TMP_DIR) / (std::string("bank_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static TemplateBank sample_bank() {
    DescriptorOptions o = options_for_50_rows();
    o.laplacian = LaplacianKind::Graph;
    o.eigenpairs = 77;
    o.hks = hks_options_from_string("0.1,2.5,1e3");
    o.field = FieldMode::Single;
    o.time_index = 1;
    o.geodesic = GeodesicMethod::Exact;
    o.radii = {0.1, 0.2, 0.3000000000000001};
    o.absolute_radii = true;
    o.order = RowOrder::Canonical;
    return build_bank(kClasses, members(3, 2, 9), o, 1234, {BankMode::All, ColumnNormalization::ZScore, 0});
  }

  static std::string read_text(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static void write_text(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

  /// read_bank(p) throws IoError whose message names p (and contains `part`).
  static void expect_refused(const std::string& p, const std::string& part = "") {
    test::expect_refused([&] { read_bank(p); }, p, part);
  }

  fs::path dir_;
};

TEST_F(BankFile, RoundTripIsExact) {
  const TemplateBank bank = sample_bank();
  for (const std::string name : {"bank.yml", "bank.yml.gz"}) {
    write_bank(path(name), bank);
    const TemplateBank back = read_bank(path(name));
    EXPECT_EQ(back.classes, bank.classes) << name;
    EXPECT_EQ(back.vertices, 1234u);
    EXPECT_EQ(back.settings.mode, BankMode::All);
    EXPECT_EQ(back.settings.normalization, ColumnNormalization::ZScore);
    EXPECT_EQ(to_string(back.options), to_string(bank.options));
    EXPECT_EQ(back.options.radii, bank.options.radii);  // bit for bit
    EXPECT_EQ(back.options.hks.times, bank.options.hks.times);
    EXPECT_EQ(back.options.laplacian, LaplacianKind::Graph);
    EXPECT_EQ(back.options.geodesic, GeodesicMethod::Exact);
    EXPECT_TRUE(back.options.absolute_radii);
    EXPECT_EQ(back.options.order, RowOrder::Canonical);
    ASSERT_EQ(back.templates.size(), bank.templates.size());
    for (std::size_t i = 0; i < bank.templates.size(); ++i) {
      EXPECT_EQ(back.templates[i].label, bank.templates[i].label);
      EXPECT_EQ(back.templates[i].source, bank.templates[i].source);
      EXPECT_TRUE(same_bytes(back.templates[i].matrix, bank.templates[i].matrix)) << name << " template " << i;
    }
  }
  // Same bank, same bytes.
  write_bank(path("again.yml"), bank);
  EXPECT_EQ(read_text(path("again.yml")), read_text(path("bank.yml")));
  // Other settings survive too.
  TemplateBank mean = build_bank(kClasses, members(3, 2, 10), options_for_50_rows(), 0,
                                 {BankMode::Exemplar, ColumnNormalization::None, 0});
  write_bank(path("exemplar.yml.gz"), mean);
  const TemplateBank back = read_bank(path("exemplar.yml.gz"));
  EXPECT_EQ(back.settings.mode, BankMode::Exemplar);
  EXPECT_EQ(back.settings.normalization, ColumnNormalization::None);
  EXPECT_EQ(back.vertices, 0u);
}

TEST_F(BankFile, AFullDiskIsAnErrorAndLeavesNothing) {
  // OpenCV's own writer ignored failed writes: on a full disk a truncated
  // bank was renamed into place and build-bank said "wrote". A 4 KiB tmpfs
  // stands in for the full disk.
  const fs::path full = dir_ / "full";
  const test::SmallTmpfs tmpfs(full);
  if (!tmpfs.mounted()) GTEST_SKIP() << tmpfs.why_not();
  const TemplateBank bank = sample_bank();
  write_bank(path("big.yml"), bank);
  ASSERT_GT(fs::file_size(path("big.yml")), 8192u);
  for (const std::string name : {"bank.yml", "bank.yml.gz"}) {
    const std::string target = (full / name).string();
    try {
      write_bank(target, bank);
      if (name == "bank.yml.gz" && fs::file_size(target) < 4096) continue;  // small enough to fit
      ADD_FAILURE() << "no exception for " << target;
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), target + ": cannot write file (No space left on device)");
    }
    EXPECT_TRUE(fs::is_empty(full)) << name;
  }
}

TEST_F(BankFile, TruncatedFilesAreRefused) {
  const TemplateBank bank = sample_bank();
  for (const std::string name : {"bank.yml", "bank.yml.gz"}) {
    write_bank(path(name), bank);
    const std::string full = read_text(path(name));
    for (double fraction : {0.0, 0.1, 0.5, 0.9, 0.999}) {
      const std::string cut = path("cut_" + std::to_string(static_cast<int>(fraction * 1000)) + "_" + name);
      write_text(cut, full.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(full.size()))));
      expect_refused(cut);
    }
  }
}

TEST_F(BankFile, OneChangedNumberIsRefused) {
  write_bank(path("bank.yml"), sample_bank());
  const std::string text = read_text(path("bank.yml"));
  ASSERT_NO_THROW(read_bank(path("bank.yml")));
  // One digit of the third template's matrix.
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) at = text.find("data: [", at + 1);
  ASSERT_NE(at, std::string::npos);
  at = text.find_first_of("0123456789", at + 7);
  std::string tampered = text;
  tampered[at] = tampered[at] == '9' ? '8' : static_cast<char>(tampered[at] + 1);
  write_text(path("tampered.yml"), tampered);
  expect_refused(path("tampered.yml"), "checksum");

  // A parameter: the resampling target.
  const auto v = text.find("vertices: 1234");
  ASSERT_NE(v, std::string::npos);
  tampered = text;
  tampered.replace(v, 14, "vertices: 1235");
  write_text(path("vertices.yml"), tampered);
  expect_refused(path("vertices.yml"), "checksum");

  // A template's source.
  const auto src = text.find("c2_1.off");
  ASSERT_NE(src, std::string::npos);
  tampered = text;
  tampered.replace(src, 8, "c2_7.off");
  write_text(path("source.yml"), tampered);
  expect_refused(path("source.yml"), "checksum");

  // A class name.
  const auto c = text.find("horse");
  ASSERT_NE(c, std::string::npos);
  tampered = text;
  tampered.replace(c, 5, "house");
  write_text(path("class.yml"), tampered);
  expect_refused(path("class.yml"), "checksum");
}

TEST_F(BankFile, MissingAndForeignFilesAreRefused) {
  expect_refused(path("absent.yml.gz"));
  write_text(path("text.yml"), "just some words, not a bank\n");
  expect_refused(path("text.yml"));
  write_text(path("binary.yml.gz"), std::string("\x01\x02\x00\xff garbage", 12));
  expect_refused(path("binary.yml.gz"));
  write_text(path("other.yml"), "%YAML:1.0\n---\nformat: isc-bank-4\n");
  expect_refused(path("other.yml"), "not an isc template bank");
  // A descriptor file is not a bank.
  DescriptorRecord record;
  record.options = options_for_50_rows();
  record.descriptor.matrix = pattern(0);
  record.descriptor.samples.assign(kRows, 0);
  write_descriptor(path("descriptor.yml.gz"), record);
  expect_refused(path("descriptor.yml.gz"), "not an isc template bank");
}

TEST_F(BankFile, BanksOfOlderFormatsAreRefusedWithWhatToDo) {
  // Formats 1 and b1 hold D2 histograms, 2 and b2 scales of a fused
  // distance over the templates: read as they are, they would be scored
  // wrongly.
  const std::string why =
      "a bank of an older isc format, whose fused distance this isc does not compute: rebuild it with isc build-bank";
  for (const std::string version : {"1", "2"}) {
    const std::string text = "%YAML:1.0\n---\nformat: isc-bank-" + version + "\nvertices: 200\n";
    write_text(path("old.yml"), text);
    expect_refused(path("old.yml"), why);
    gzFile out = gzopen(path("old.yml.gz").c_str(), "wb");
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    gzclose(out);
    expect_refused(path("old.yml.gz"), why);
    write_text(path("old.iscbank"), "isc-bank-b" + version + "\n" + std::string(40, '\0'));
    expect_refused(path("old.iscbank"), why);
  }
}

// ---- evaluation -----------------------------------------------------------

void expect_consistent(const Evaluation& e, const std::vector<LabelledDescriptor>& items) {
  ASSERT_EQ(e.n, static_cast<int>(items.size()));
  ASSERT_EQ(e.metrics.size(), all_metrics().size());
  ASSERT_EQ(e.predictions.size(), items.size());
  std::vector<int> counts(e.classes.size(), 0);
  for (const auto& item : items) ++counts[static_cast<std::size_t>(item.label)];
  for (std::size_t m = 0; m < e.metrics.size(); ++m) {
    const MetricResult& r = e.metrics[m];
    EXPECT_EQ(r.metric, all_metrics()[m]);
    ASSERT_EQ(r.confusion.size(), e.classes.size());
    int diagonal = 0;
    for (std::size_t i = 0; i < r.confusion.size(); ++i) {
      int row = 0;
      for (int x : r.confusion[i]) row += x;
      EXPECT_EQ(row, counts[i]) << to_string(r.metric) << " class " << i;
      diagonal += r.confusion[i][i];
    }
    EXPECT_EQ(r.errors, e.n - diagonal);
    EXPECT_DOUBLE_EQ(r.error_rate, static_cast<double>(r.errors) / e.n);
    // The confusion matrix is the tally of the predictions.
    std::vector<std::vector<int>> tally(e.classes.size(), std::vector<int>(e.classes.size(), 0));
    for (std::size_t i = 0; i < items.size(); ++i)
      ++tally[static_cast<std::size_t>(items[i].label)][static_cast<std::size_t>(e.predictions[i][m].label)];
    EXPECT_EQ(tally, r.confusion) << to_string(r.metric);
  }
}

void expect_identical(const Evaluation& a, const Evaluation& b) {
  ASSERT_EQ(a.n, b.n);
  for (std::size_t m = 0; m < a.metrics.size(); ++m) {
    EXPECT_EQ(a.metrics[m].confusion, b.metrics[m].confusion);
    EXPECT_EQ(a.metrics[m].errors, b.metrics[m].errors);
  }
  for (std::size_t i = 0; i < a.predictions.size(); ++i)
    for (std::size_t m = 0; m < a.predictions[i].size(); ++m) {
      EXPECT_EQ(a.predictions[i][m].label, b.predictions[i][m].label);
      EXPECT_EQ(a.predictions[i][m].score, b.predictions[i][m].score);
      EXPECT_EQ(a.predictions[i][m].class_scores, b.predictions[i][m].class_scores);
    }
}

TEST(Evaluate, ConfusionCountsTheMislabelledItems) {
  const TemplateBank bank = bank_of(BankMode::Mean, members(3, 4, 11));
  auto test = members(3, 3, 500);
  // Two deliberate labelling errors: a class-0 shape labelled centaur, a
  // class-1 shape labelled cat.
  test.push_back({noisy(pattern(0), 901, 0.05), 2, "wrong0.off"});
  test.push_back({noisy(pattern(1), 902, 0.05), 0, "wrong1.off"});
  const Evaluation e = evaluate(bank, test);
  EXPECT_EQ(e.classes, kClasses);
  expect_consistent(e, test);
  for (const auto& r : e.metrics) {
    EXPECT_EQ(r.errors, 2) << to_string(r.metric);
    EXPECT_DOUBLE_EQ(r.error_rate, 2.0 / 11.0) << to_string(r.metric);
    EXPECT_EQ(r.confusion[2][0], 1) << to_string(r.metric);
    EXPECT_EQ(r.confusion[0][1], 1) << to_string(r.metric);
    EXPECT_EQ(r.confusion[1][1], 3) << to_string(r.metric);
  }
  expect_identical(e, evaluate(bank, test));
  auto bad = test;
  bad[0].label = 5;
  EXPECT_THROW(evaluate(bank, bad), InvalidInput);
  EXPECT_EQ(evaluate(bank, {}).n, 0);
}

TEST(Evaluate, LeaveOneOutCountsExactlyTheMislabelledItem) {
  auto items = members(3, 4, 21, 0.02);
  // A class-0 shape (noisier than the rest) labelled horse, in the middle.
  const std::size_t wrong = 5;
  items.insert(items.begin() + static_cast<std::ptrdiff_t>(wrong), {noisy(pattern(0), 999, 0.3), 1, "wrong.off"});
  for (auto mode : kModes) {
    const BankSettings settings{mode, ColumnNormalization::ZScore, 0};
    const Evaluation e = evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, settings);
    expect_consistent(e, items);
    for (std::size_t m = 0; m < e.metrics.size(); ++m) {
      const MetricResult& r = e.metrics[m];
      EXPECT_EQ(r.errors, 1) << to_string(mode) << " " << to_string(r.metric);
      EXPECT_EQ(r.confusion[1][0], 1) << to_string(mode) << " " << to_string(r.metric);
      EXPECT_EQ(e.predictions[wrong][m].label, 0) << to_string(mode) << " " << to_string(r.metric);
    }
    expect_identical(e, evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, settings));
    expect_identical(e, evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, settings, 3));

    // Each prediction is that of a bank built without the item.
    for (std::size_t i = 0; i < items.size(); i += 4) {
      std::vector<LabelledDescriptor> rest = items;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      const TemplateBank bank = build_bank(kClasses, rest, options_for_50_rows(), 2000, settings);
      const auto expected = classify_all(bank, items[i].matrix);
      for (std::size_t m = 0; m < expected.size(); ++m) {
        EXPECT_EQ(e.predictions[i][m].label, expected[m].label) << to_string(mode) << " item " << i;
        EXPECT_NEAR(e.predictions[i][m].score, expected[m].score, 1e-6 * std::max(1.0, std::abs(expected[m].score)))
            << to_string(mode) << " item " << i;
      }
    }
  }
  EXPECT_THROW(evaluate_leave_one_out(kClasses, {items[0]}, options_for_50_rows(), 2000, {}), InvalidInput);
}

// ---- classification by matching cost ------------------------------------------

/// 12 non-negative point rows of `cols` bins of class `cls` (a pattern per
/// class plus noise), in an order shuffled by `seed`: matching does not
/// depend on it. A bank file needs them as wide as its descriptors (kCols).
cv::Mat point_rows(int cls, std::uint64_t seed, int cols = 8) {
  cv::Mat base(12, cols, CV_32FC1), noise(12, cols, CV_32FC1);
  cv::RNG pattern_rng(2000 + static_cast<std::uint64_t>(cls)), noise_rng(seed);
  pattern_rng.fill(base, cv::RNG::UNIFORM, 0.0f, 1.0f);
  noise_rng.fill(noise, cv::RNG::UNIFORM, 0.0f, 0.05f);
  const cv::Mat rows = base + noise;
  std::vector<int> order(12);
  for (int i = 0; i < 12; ++i) order[static_cast<std::size_t>(i)] = i;
  cv::randShuffle(order, 1.0, &noise_rng);
  cv::Mat out(12, cols, CV_32FC1);
  for (int i = 0; i < 12; ++i) rows.row(order[static_cast<std::size_t>(i)]).copyTo(out.row(i));
  return out;
}

std::vector<LabelledDescriptor> with_points(std::vector<LabelledDescriptor> items, std::uint64_t seed, int cols = 8) {
  for (std::size_t i = 0; i < items.size(); ++i) items[i].points = point_rows(items[i].label, seed + i, cols);
  return items;
}

TEST(MatchingClassify, PicksTheClassOfTheCheapestPointSet) {
  const auto items = with_points(members(3, 3, 7), 50);
  const TemplateBank bank =
      build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::Mean, ColumnNormalization::ZScore, 12});
  ASSERT_EQ(bank.point_sets.size(), items.size());  // every member, whatever the mode
  EXPECT_EQ(bank.templates.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    const cv::Mat query = point_rows(c, 990 + static_cast<std::uint64_t>(c));
    const Prediction p = classify_by_matching(bank, query);
    EXPECT_EQ(p.label, c);
    for (int other = 0; other < 3; ++other) {
      if (other != c) {
        EXPECT_LT(p.class_scores[static_cast<std::size_t>(c)], p.class_scores[static_cast<std::size_t>(other)]);
      }
    }
    const Prediction threaded = classify_by_matching(bank, query, 3);
    EXPECT_EQ(threaded.label, p.label);
    EXPECT_EQ(threaded.class_scores, p.class_scores);
  }
  // A member's own points, in another order, cost exactly nothing.
  cv::Mat reversed;
  cv::flip(items[4].points, reversed, 0);
  const Prediction own = classify_by_matching(bank, reversed);
  EXPECT_EQ(own.label, items[4].label);
  EXPECT_EQ(own.score, 0.0);

  EXPECT_THROW(classify_by_matching(bank, point_rows(0, 1).colRange(0, 7).clone()), InvalidInput);
  const TemplateBank without = build_bank(kClasses, items, options_for_50_rows(), 2000,
                                          BankSettings{BankMode::All, ColumnNormalization::ZScore, 0});
  EXPECT_TRUE(without.point_sets.empty());
  EXPECT_THROW(classify_by_matching(without, point_rows(0, 1)), InvalidInput);
  auto missing = items;
  missing[2].points = cv::Mat();
  EXPECT_THROW(
      build_bank(kClasses, missing, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 12}),
      InvalidInput);
  EXPECT_THROW(
      build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 11}),
      InvalidInput);
}

TEST(ClassifyQuery, GivesWhatEachMethodGivesUnderItsName) {
  const auto items = with_points(members(3, 3, 7), 50);
  const TemplateBank bank =
      build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 12});
  const cv::Mat query = noisy(pattern(1), 4242, 0.05), points = point_rows(1, 991);
  const std::vector<MatchMetric> metrics = {MatchMetric::SqDiff, MatchMetric::CCoeffNormed};
  const auto by_template = classify_query(bank, ScoringMethod::Template, metrics, query, points, {});
  ASSERT_EQ(by_template.size(), 2u);
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    EXPECT_EQ(by_template[i].first, to_string(metrics[i]));
    const Prediction p = classify(bank, query, metrics[i]);
    EXPECT_EQ(by_template[i].second.label, p.label);
    EXPECT_EQ(by_template[i].second.class_scores, p.class_scores);
  }
  const auto by_matching = classify_query(bank, ScoringMethod::Matching, {}, query, points, {}, 2);
  ASSERT_EQ(by_matching.size(), 1u);
  EXPECT_EQ(by_matching[0].first, kMatchingName);
  EXPECT_EQ(by_matching[0].second.class_scores, classify_by_matching(bank, points).class_scores);
  EXPECT_EQ(by_matching[0].second.label, 1);

  // The members have no global descriptors: no fused scoring, and it says why.
  EXPECT_EQ(scoring_unavailable(bank, ScoringMethod::Fused),
            "the bank holds no global descriptors for by='fused' (rebuild it)");
  EXPECT_EQ(scoring_unavailable(bank, ScoringMethod::Matching), "");
  EXPECT_THROW(classify_query(bank, ScoringMethod::Fused, {}, query, points, {}), InvalidInput);
  EXPECT_THROW(classify_query(bank, ScoringMethod::Template, {}, query, points, {}), InvalidInput);
  const TemplateBank without = build_bank(kClasses, items, options_for_50_rows(), 2000,
                                          BankSettings{BankMode::All, ColumnNormalization::ZScore, 0});
  EXPECT_EQ(scoring_unavailable(without, ScoringMethod::Matching),
            "the bank holds no per-point descriptors for by='matching' (build it with points=N)");
}

TEST_F(BankFile, FilesThatInflateBeyondTheLimitAreRefusedBeforeParsing) {
  // isc's header, then 4 MiB of blank lines: a few kB of gzip.
  const std::string header = "%YAML:1.0\n---\nformat: isc-bank-3\n", what = "an isc template bank";
  const std::string gz = path("bomb.yml.gz");
  gzFile out = gzopen(gz.c_str(), "wb9");
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(gzwrite(out, header.data(), static_cast<unsigned>(header.size())), static_cast<int>(header.size()));
  const std::string block = std::string((1 << 16) - 1, ' ') + "\n";
  for (int i = 0; i < 64; ++i) ASSERT_EQ(gzwrite(out, block.data(), static_cast<unsigned>(block.size())), 1 << 16);
  gzclose(out);
  ASSERT_LT(fs::file_size(gz), 64u * 1024u);
  const std::uint64_t inflated = header.size() + (std::uint64_t{4} << 20);
  EXPECT_NO_THROW(check_storage(gz, header, what, inflated));
  try {
    check_storage(gz, header, what, inflated - 1);
    ADD_FAILURE() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(gz + ": decompresses to more than", 0), 0u) << e.what();
  }
  // Plain files count as they are; a sound bank is far below the default limit.
  write_text(path("plain.yml"), header + std::string(1000, ' '));
  EXPECT_THROW(check_storage(path("plain.yml"), header, what, header.size() + 999), IoError);
  EXPECT_NO_THROW(check_storage(path("plain.yml"), header, what, header.size() + 1000));
  write_bank(path("bank.yml.gz"), sample_bank());
  EXPECT_NO_THROW(read_bank(path("bank.yml.gz")));
}

TEST_F(BankFile, OnlyTextThatBeginsWithTheHeaderReachesTheParser) {
  const std::string header = "%YAML:1.0\n---\nformat: isc-bank-3\n", what = "an isc template bank";
  for (const std::string& text :
       std::vector<std::string>{std::string(), header.substr(0, header.size() - 1),
                                "%YAML:1.0\n---\nformat: isc-bank-4\n", "%YAML:1.0\n---\nformat: isc-descriptor-1\n"}) {
    write_text(path("head.yml"), text);
    try {
      check_storage(path("head.yml"), header, what);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()), path("head.yml") + ": not an isc template bank");
    }
  }
  // A gzip stream is inflated only when the name says .gz, as FileStorage does.
  const std::string gz = path("bank.yml.gz");
  write_bank(gz, sample_bank());
  fs::copy_file(gz, path("zipped.yml"));
  EXPECT_NO_THROW(check_storage(gz, header, what));
  EXPECT_THROW(check_storage(path("zipped.yml"), header, what), IoError);
  EXPECT_THROW(check_storage(path("absent.yml"), header, what), IoError);
}

TEST_F(BankFile, AGzipBankIsReadByItsContentWhateverItsName) {
  // A gzipped YAML bank renamed (bank.yml.gz copied to bank.yml, or to a
  // name without an extension) was refused as "not an isc template bank":
  // the name decided, where binary banks are told by their first bytes.
  const TemplateBank bank = sample_bank();
  write_bank(path("bank.yml.gz"), bank);
  const std::string zipped = read_text(path("bank.yml.gz"));
  ASSERT_EQ(zipped.substr(0, 2), "\x1f\x8b");
  for (const std::string name : {"zipped.yml", "zipped.iscbank", "zipped"}) {
    SCOPED_TRACE(name);
    write_text(path(name), zipped);
    TemplateBank back;
    ASSERT_NO_THROW(back = read_bank(path(name)));
    EXPECT_EQ(back.classes, bank.classes);
    EXPECT_EQ(to_string(back.options), to_string(bank.options));
    ASSERT_EQ(back.templates.size(), bank.templates.size());
    for (std::size_t i = 0; i < bank.templates.size(); ++i) {
      EXPECT_EQ(back.templates[i].source, bank.templates[i].source);
      EXPECT_TRUE(same_bytes(back.templates[i].matrix, bank.templates[i].matrix)) << i;
    }
  }
  // And checked as a .gz is: cut, tampered, foreign, nested, of an older format.
  write_text(path("cut.yml"), zipped.substr(0, zipped.size() / 2));
  expect_refused(path("cut.yml"), "damaged or truncated gzip stream (unexpected end of file)");
  const auto gzip_to = [&](const std::string& name, const std::string& text) {
    gzFile out = gzopen(path(name).c_str(), "wb");
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(gzwrite(out, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    gzclose(out);
  };
  write_bank(path("plain.yml"), bank);
  std::string tampered = read_text(path("plain.yml"));
  const auto v = tampered.find("vertices: 1234");
  ASSERT_NE(v, std::string::npos);
  tampered.replace(v, 14, "vertices: 1235");
  gzip_to("tampered.yml", tampered);
  expect_refused(path("tampered.yml"), "checksum mismatch");
  gzip_to("words.yml", "just some words, not a bank\n");
  expect_refused(path("words.yml"), "not an isc template bank");
  const std::string header = "%YAML:1.0\n---\nformat: isc-bank-3\n";
  gzip_to("deep.yml", header + "x: " + std::string(20000, '[') + "\n");
  expect_refused(path("deep.yml"), "not an isc template bank (nested more than 64 deep)");
  gzip_to("old.yml", "%YAML:1.0\n---\nformat: isc-bank-2\nvertices: 200\n");
  expect_refused(path("old.yml"), "a bank of an older isc format");
}

TEST_F(BankFile, DeeplyNestedTextIsRefusedBeforeTheParser) {
  // OpenCV 4.6's YAML parser recurses per level: 100 000 or 50 000 brackets
  // overflow its stack (SIGSEGV; 30 000 did not, on an 8 MiB stack). 20 000
  // make a small file, far past the limit (the crash itself is kept in
  // tests/fuzz/regressions/fuzz_bank/deep-nesting.yml, run by the CLI test).
  const std::string header = "%YAML:1.0\n---\nformat: isc-bank-3\n", what = "an isc template bank";
  const auto nested = [](std::size_t n, char open, char close) {
    return "x: " + std::string(n, open) + std::string(n, close) + "\n";
  };
  const std::string deep = header + "vertices: 200\n" + nested(20000, '[', ']');
  write_text(path("deep.yml"), deep);
  expect_refused(path("deep.yml"), "not an isc template bank (nested more than 64 deep)");
  gzFile out = gzopen(path("deep.yml.gz").c_str(), "wb");
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(gzwrite(out, deep.data(), static_cast<unsigned>(deep.size())), static_cast<int>(deep.size()));
  gzclose(out);
  expect_refused(path("deep.yml.gz"), "nested more than 64 deep");
  const auto verdict = [&](const std::string& body) -> std::string {
    write_text(path("t.yml"), header + body);
    try {
      check_storage(path("t.yml"), header, what);
      return "accepted";
    } catch (const IoError& e) {
      return e.what();
    }
  };
  const std::string refused = path("t.yml") + ": not an isc template bank (nested more than 64 deep)";
  EXPECT_EQ(verdict(nested(kMaxStorageNesting, '[', ']')), "accepted");
  EXPECT_EQ(verdict(nested(kMaxStorageNesting + 1, '[', ']')), refused);
  EXPECT_EQ(verdict(nested(kMaxStorageNesting + 1, '{', '}')), refused);
  EXPECT_EQ(verdict("x: [ {\n  a: [[" + std::string(kMaxStorageNesting, '[')), refused);  // across lines
  // Closed levels do not add up; brackets in quoted strings are text.
  std::string many;
  for (int i = 0; i < 1000; ++i) many += nested(10, '[', ']');
  EXPECT_EQ(verdict(many), "accepted");
  EXPECT_EQ(verdict("x: \"" + std::string(1000, '[') + "\"\ny: '" + std::string(1000, '{') + "''[['\n"), "accepted");
  EXPECT_EQ(verdict("x: \"a\\\"" + std::string(1000, '[') + "\"\n"), "accepted");  // an escaped quote
  // A quote ends at the line's end (the parser reads by lines): it hides nothing after.
  EXPECT_EQ(verdict("x: \"open\n" + nested(kMaxStorageNesting + 1, '[', ']')), refused);
  // Block nesting: indentation, and one-line "- - - x" sequences.
  const std::string indented = path("t.yml") + ": not an isc template bank (indented more than 256 columns deep)";
  EXPECT_EQ(verdict("x:\n" + std::string(kMaxStorageIndent, ' ') + "y: 1\n"), "accepted");
  EXPECT_EQ(verdict("x:\n" + std::string(kMaxStorageIndent + 1, ' ') + "y: 1\n"), indented);
  std::string dashes;
  for (std::uint64_t i = 0; i < kMaxStorageIndent; ++i) dashes += "- ";
  EXPECT_EQ(verdict("x:\n" + dashes + "1\n"), indented);
  EXPECT_EQ(verdict("x:\n" + std::string(100000, ' ') + "\n"), "accepted");  // blanks nest nothing
  // One line of a MiB or more (a gzip bomb of blanks); many short ones are fine.
  EXPECT_EQ(verdict("x: 1" + std::string(kMaxStorageLine, ' ') + "\n"),
            path("t.yml") + ": not an isc template bank (a line longer than 1048576 bytes)");
  std::string lines;
  for (int i = 0; i < 64; ++i) lines += "x: 1" + std::string(kMaxStorageLine / 64, ' ') + "\n";
  EXPECT_EQ(verdict(lines), "accepted");
  // Inside brackets indentation is layout only (OpenCV indents long lists).
  EXPECT_EQ(verdict("x: [ 1,\n" + std::string(1000, ' ') + "2 ]\n"), "accepted");
  // Banks as isc writes them pass, plain and gzip.
  write_bank(path("bank.yml"), sample_bank());
  write_bank(path("bank.yml.gz"), sample_bank());
  EXPECT_NO_THROW(read_bank(path("bank.yml")));
  EXPECT_NO_THROW(read_bank(path("bank.yml.gz")));
}

TEST_F(BankFile, ForgedOptionsAndShapesAreRefusedNamingTheBank) {
  // write_bank writes whatever it is given with a sound checksum: what a
  // forger with tools/forge.py makes. read_bank holds the options to the
  // command line's ranges and the matrices to the shape the options imply.
  const auto forged = [&](const std::string& part, auto&& edit) {
    TemplateBank bank = build_bank(kClasses, members(3, 2, 12), options_for_50_rows(), 2000,
                                   BankSettings{BankMode::All, ColumnNormalization::ZScore, 0});
    edit(bank);
    write_bank(path("forged.yml"), bank);
    SCOPED_TRACE(part);
    expect_refused(path("forged.yml"), part);
  };
  forged("'vertices' is 2147483647", [](TemplateBank& b) { b.vertices = 2147483647; });
  forged("'vertices' is 3", [](TemplateBank& b) { b.vertices = 3; });
  forged("50 samples on meshes of 20 vertices", [](TemplateBank& b) { b.vertices = 20; });
  forged("eigenpairs", [](TemplateBank& b) { b.options.eigenpairs = 2147483647; });
  forged("angular bins", [](TemplateBank& b) { b.options.angular_bins = 100000000; });
  for (const int count : {0, -5, 2000000000})
    forged("HKS times (log:N)", [&](TemplateBank& b) { b.options.hks.count = count; });
  forged("number of HKS times", [](TemplateBank& b) { b.options.hks = HksOptions{HksPreset::Explicit, 100, {}}; });
  for (const double t : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN()})
    forged("HKS times must be positive", [&](TemplateBank& b) {
      b.options.hks = HksOptions{HksPreset::Explicit, 100, {t}};
    });
  forged("energies", [](TemplateBank& b) {
    b.options.signature = signatures_from_string("wks");
    b.options.energies = 2000000000;
  });
  forged("frequencies", [](TemplateBank& b) {
    b.options.signature = signatures_from_string("hks+sihks");
    b.options.frequencies = 0;
  });
  forged("time index 1000", [](TemplateBank& b) {
    b.options.field = FieldMode::Single;
    b.options.time_index = 1000;
  });
  forged("samples", [](TemplateBank& b) {
    b.vertices = 0;
    b.options.samples = 2000000000;
    b.options.quantiles = 50;
  });
  forged("radii", [](TemplateBank& b) { b.options.radii = {1e300, 1e301, 1e302}; });
  forged("number of radii", [](TemplateBank& b) { b.options.radii.assign(1000, 0.0); });
  // Valid options that do not make the templates' 50 x 12.
  forged("the bank's options make 50 x 15", [](TemplateBank& b) { b.options.angular_bins = 5; });
  forged("the bank's options make 50 x 4", [](TemplateBank& b) { b.options.radii = {0.5}; });
  forged("the bank's options make 50 x 48", [](TemplateBank& b) {
    b.options.field = FieldMode::AllTimes;
    b.options.hks = hks_options_from_string("log:4");
  });
  forged("the bank's options make 50 x 24", [](TemplateBank& b) {  // a mean field per signature
    b.options.signature = signatures_from_string("hks+wks");
  });
  forged("the bank's options make 50 x 72", [](TemplateBank& b) {
    b.options.field = FieldMode::AllTimes;
    b.options.signature = signatures_from_string("sihks");
  });
  forged("the bank's options make 40 x 12", [](TemplateBank& b) {
    b.options.order = RowOrder::ColumnSorted;
    b.options.quantiles = 40;
  });
  forged("non-finite",
         [](TemplateBank& b) { b.templates[1].matrix.at<float>(2, 2) = std::numeric_limits<float>::infinity(); });
  // Point sets as wide as the options make, and no more points than samples.
  const auto items = with_points(members(3, 2, 13), 71, kCols);
  TemplateBank points =
      build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 12});
  points.options.samples = 10;
  points.options.quantiles = 0;
  write_bank(path("points.yml"), points);
  expect_refused(path("points.yml"), "'points' is 12, more than the 10 samples");
  points = build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 12});
  points.point_sets[2].matrix = points.point_sets[2].matrix.colRange(0, 8).clone();
  write_bank(path("points.yml"), points);
  expect_refused(path("points.yml"), "a point set is 12 x 8");
}

TEST_F(BankFile, PointSetsRoundTripAndAreChecksummed) {
  const auto items = with_points(members(3, 2, 11), 70, kCols);
  const TemplateBank bank =
      build_bank(kClasses, items, options_for_50_rows(), 2000, {BankMode::All, ColumnNormalization::ZScore, 12});
  write_bank(path("points.yml"), bank);
  const TemplateBank back = read_bank(path("points.yml"));
  EXPECT_EQ(back.settings.points, 12);
  ASSERT_EQ(back.point_sets.size(), bank.point_sets.size());
  for (std::size_t i = 0; i < bank.point_sets.size(); ++i) {
    EXPECT_EQ(back.point_sets[i].label, bank.point_sets[i].label);
    EXPECT_EQ(back.point_sets[i].source, bank.point_sets[i].source);
    EXPECT_TRUE(same_bytes(back.point_sets[i].matrix, bank.point_sets[i].matrix)) << i;
  }
  // A bank without point sets writes no such nodes (older banks read alike).
  write_bank(path("plain.yml"), build_bank(kClasses, items, options_for_50_rows(), 2000,
                                           BankSettings{BankMode::All, ColumnNormalization::ZScore, 0}));
  EXPECT_EQ(read_text(path("plain.yml")).find("point"), std::string::npos);
  EXPECT_EQ(read_bank(path("plain.yml")).settings.points, 0);
  // One changed number among the point rows is refused.
  std::string text = read_text(path("points.yml"));
  const std::size_t sets = text.find("point_sets:");
  ASSERT_NE(sets, std::string::npos);
  const std::size_t digit = text.find_first_of("123456789", text.find("data:", sets) + 5);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  write_text(path("edited.yml"), text);
  expect_refused(path("edited.yml"), "checksum");
}

TEST(Evaluate, LeaveOneOutByMatchingIsASeventhRow) {
  auto items = with_points(members(3, 3, 21), 90);
  // One item whose points look like another class's: only the matching row errs on it.
  items[5].points = point_rows((items[5].label + 1) % 3, 777);
  for (auto mode : {BankMode::All, BankMode::Mean}) {
    const BankSettings settings{mode, ColumnNormalization::ZScore, 12};
    const Evaluation e = evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, settings);
    ASSERT_EQ(e.metrics.size(), all_metrics().size() + 1);
    EXPECT_EQ(e.metrics.back().name, kMatchingName);
    EXPECT_EQ(e.metrics.back().errors, 1) << to_string(mode);
    EXPECT_EQ(e.predictions[5].back().label, (items[5].label + 1) % 3);
    for (std::size_t m = 0; m < all_metrics().size(); ++m) {
      EXPECT_EQ(e.metrics[m].name, to_string(all_metrics()[m]));
      EXPECT_EQ(e.metrics[m].errors, 0) << to_string(mode) << " " << e.metrics[m].name;
    }
    // The same template-matching rows as without points.
    const Evaluation plain =
        evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, {mode, ColumnNormalization::ZScore, 0});
    ASSERT_EQ(plain.metrics.size(), all_metrics().size());
    for (std::size_t i = 0; i < items.size(); ++i)
      for (std::size_t m = 0; m < all_metrics().size(); ++m)
        EXPECT_EQ(plain.predictions[i][m].score, e.predictions[i][m].score);
    // Each matching prediction is that of a bank of the other items.
    for (std::size_t i = 0; i < items.size(); ++i) {
      auto rest = items;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      const Prediction expected =
          classify_by_matching(build_bank(kClasses, rest, options_for_50_rows(), 2000, settings), items[i].points);
      EXPECT_EQ(e.predictions[i].back().label, expected.label) << i;
      EXPECT_NEAR(e.predictions[i].back().score, expected.score, 1e-9) << i;
    }
    expect_identical(e, evaluate_leave_one_out(kClasses, items, options_for_50_rows(), 2000, settings, 3));
  }
  auto missing = items;
  missing[0].points = cv::Mat();
  EXPECT_THROW(evaluate_leave_one_out(kClasses, missing, options_for_50_rows(), 2000,
                                      {BankMode::All, ColumnNormalization::ZScore, 12}),
               InvalidInput);
  // A bank with point sets adds the row to a test-set evaluation too.
  const TemplateBank bank = build_bank(kClasses, with_points(members(3, 2, 31), 300), options_for_50_rows(), 2000,
                                       {BankMode::All, ColumnNormalization::ZScore, 12});
  const Evaluation test = evaluate(bank, items);
  ASSERT_EQ(test.metrics.size(), all_metrics().size() + 1);
  EXPECT_EQ(test.metrics.back().errors, 1);
  EXPECT_THROW(evaluate(bank, missing), InvalidInput);
}

}  // namespace template_bank_test
}  // namespace isc
