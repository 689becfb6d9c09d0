#include "isc/pipeline/bank_assembly.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace isc {
namespace {

constexpr int kRows = 20, kCols = 12;

cv::Mat pattern(std::uint64_t seed) {
  cv::Mat m(kRows, kCols, CV_32FC1);
  cv::RNG(seed).fill(m, cv::RNG::UNIFORM, 0.0f, 1.0f);
  return m;
}

/// Three rows of a manifest, classes a, b, a; the second failed.
BankMembers three_rows_one_failed() {
  const std::vector<ManifestEntry> entries = {{"m/1.off", "a", 2}, {"m/2.off", "b", 3}, {"m/3.off", "a", 4}};
  BatchResult described;
  described.descriptors = {pattern(1), std::nullopt, pattern(3)};
  described.points.resize(3);
  described.globals.resize(3);
  described.errors = {"", "m/2.off: cannot open file", ""};
  described.failed = 1;
  return bank_members(entries, described);
}

TEST(BankAssembly, MembersAreTheMeshesThatWorkedLabelledByTheManifestsClasses) {
  const BankMembers m = three_rows_one_failed();
  EXPECT_EQ(m.classes, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(m.members.size(), 2u);
  EXPECT_EQ(m.members[0].source, "m/1.off");
  EXPECT_EQ(m.members[1].source, "m/3.off");
  EXPECT_EQ(m.members[1].label, 0);
  EXPECT_EQ(m.errors, (std::vector<std::string>{"m/2.off: cannot open file"}));
  EXPECT_EQ(m.listed, 3u);
}

TEST(BankAssembly, SomeFailedMeshesGiveABankOnlyOnRequest) {
  const BankMembers m = three_rows_one_failed();
  try {
    check_bank_members("train.csv", m, false);
    FAIL();
  } catch (const SomeMeshesFailed& e) {
    EXPECT_EQ(e.failed, 1u);
    EXPECT_EQ(e.listed, 3u);
    EXPECT_EQ(e.first_error, "m/2.off: cannot open file");
    EXPECT_EQ(std::string(e.what()), "train.csv: 1 of 3 meshes failed; no bank written");
  }
  EXPECT_NO_THROW(check_bank_members("train.csv", m, true));
}

TEST(BankAssembly, NoMemberIsNoBankEvenOnRequest) {
  BankMembers m;
  m.classes = {"a"};
  m.errors = {"m/1.off: x", "m/2.off: y"};
  m.listed = 2;
  try {
    check_bank_members("train.csv", m, true);
    FAIL();
  } catch (const EveryMeshFailed& e) {
    EXPECT_FALSE(e.single);
    EXPECT_EQ(e.first_error, "m/1.off: x");
    EXPECT_EQ(std::string(e.what()), "train.csv: every mesh failed; no bank written");
  }
  m.errors.pop_back();
  m.listed = 1;
  try {
    check_bank_members("train.csv", m, true);
    FAIL();
  } catch (const EveryMeshFailed& e) {
    EXPECT_TRUE(e.single);
    EXPECT_EQ(std::string(e.what()), "m/1.off: x") << "the only mesh's own error";
  }
}

TEST(BankAssembly, AClassLeftWithoutTemplatesIsAWarning) {
  const BankMembers m = three_rows_one_failed();
  DescriptorOptions options;
  options.samples = kRows;
  std::vector<std::string> warnings;
  ProgressCallbacks callbacks;
  callbacks.on_warning = [&](const std::string& text) { warnings.push_back(text); };
  const TemplateBank bank =
      assemble_bank(m, options, 1200, {BankMode::All, ColumnNormalization::ZScore, 0}, 1, callbacks);
  EXPECT_EQ(bank.templates.size(), 2u);
  EXPECT_EQ(bank.vertices, 1200u);
  EXPECT_EQ(bank.classes, m.classes);
  EXPECT_EQ(warnings, (std::vector<std::string>{"class 'b' has no template: all its meshes failed"}));
  const TemplateBank direct =
      build_bank(m.classes, m.members, options, 1200, {BankMode::All, ColumnNormalization::ZScore, 0}, 1);
  ASSERT_EQ(direct.templates.size(), bank.templates.size());
  for (std::size_t t = 0; t < bank.templates.size(); ++t)
    EXPECT_EQ(cv::norm(direct.templates[t].matrix, bank.templates[t].matrix, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace isc
