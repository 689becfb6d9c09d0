#include "isc/pipeline/scoring.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "isc/classify/classify.h"

namespace isc {
namespace {

/// A bank of templates only, one with point sets (settings.points), or one
/// with point sets and global descriptors (the scales).
TemplateBank bank_of(bool point_sets, bool global) {
  TemplateBank bank;
  bank.options.samples = 60;
  bank.vertices = 1500;
  bank.settings.normalization = ColumnNormalization::None;
  if (point_sets) {
    bank.settings.points = 25;
    bank.point_sets.resize(2);
  } else {
    bank.settings.points = 0;
  }
  if (global) bank.scales.resize(2);
  return bank;
}

TEST(QueryScoring, TheBanksDefaultIsFusedWithGlobalDescriptorsElseTemplate) {
  const QueryScoring templates = query_scoring(bank_of(false, false), {}, {});
  EXPECT_EQ(templates.by, ScoringMethod::Template);
  EXPECT_EQ(templates.metrics, (std::vector<MatchMetric>{MatchMetric::CCoeffNormed}));
  EXPECT_EQ(templates.points, 0);
  const QueryScoring points_only = query_scoring(bank_of(true, false), {}, {});
  EXPECT_EQ(points_only.by, ScoringMethod::Template) << "no global descriptors: no fused distance";
  const QueryScoring fused = query_scoring(bank_of(true, true), {}, {});
  EXPECT_EQ(fused.by, ScoringMethod::Fused);
  EXPECT_TRUE(fused.metrics.empty());
  EXPECT_EQ(fused.points, 25) << "the bank's point rows";
  const QueryScoring matching = query_scoring(bank_of(true, false), ScoringMethod::Matching, {});
  EXPECT_EQ(matching.by, ScoringMethod::Matching);
  EXPECT_EQ(matching.points, 25);
}

TEST(QueryScoring, AMetricAloneAsksForTemplateMatching) {
  const std::vector<MatchMetric> metrics = {MatchMetric::SqDiff, MatchMetric::CCorrNormed};
  const QueryScoring s = query_scoring(bank_of(true, true), {}, metrics);
  EXPECT_EQ(s.by, ScoringMethod::Template);
  EXPECT_EQ(s.metrics, metrics);
  EXPECT_EQ(s.points, 0);
  try {
    query_scoring(bank_of(true, true), ScoringMethod::Fused, metrics);
    FAIL() << "a metric with the fused distance";
  } catch (const ScoringConflict& e) {
    EXPECT_EQ(e.kind, ScoringConflict::Kind::TemplateOnly);
    EXPECT_EQ(std::string(e.what()), "metric goes with by template");
  }
}

TEST(QueryScoring, ABankThatCannotScoreSoIsRefusedWithItsReason) {
  EXPECT_THROW(query_scoring(bank_of(false, false), ScoringMethod::Matching, {}), ScoringUnavailable);
  try {
    query_scoring(bank_of(true, false), ScoringMethod::Fused, {});
    FAIL();
  } catch (const ScoringUnavailable& e) {
    EXPECT_EQ(std::string(e.what()), scoring_unavailable(bank_of(true, false), ScoringMethod::Fused));
  }
}

ScoringOptions with_points(ScoringMethod by, int points) {
  ScoringOptions o;
  o.by = by;
  o.points = points;
  return o;
}

TEST(PairScoring, TakesTheBanksParametersForWhatIsNotGiven) {
  const TemplateBank bank = bank_of(true, true);
  DescriptorOptions asked;
  asked.samples = 10;  // not given
  IntakeOptions intake;
  intake.vertices = 300;  // not given
  const PairScoring s = pair_scoring(bank, {}, asked, with_points(ScoringMethod::Template, 7), intake);
  EXPECT_EQ(s.descriptor.samples, 60);
  EXPECT_EQ(intake.vertices, 1500u);
  EXPECT_EQ(s.scoring.by, ScoringMethod::Fused);
  EXPECT_EQ(s.scoring.normalization, ColumnNormalization::None);
  EXPECT_EQ(s.points, 25) << "the bank's";

  intake.vertices = 300;
  const PairScoring given =
      pair_scoring(bank, {"samples", "vertices", "points"}, asked, with_points(ScoringMethod::Template, 7), intake);
  EXPECT_EQ(given.descriptor.samples, 10);
  EXPECT_EQ(intake.vertices, 300u);
  EXPECT_EQ(given.points, 7);

  const PairScoring templates = pair_scoring(bank_of(false, false), {}, asked, ScoringOptions{}, intake);
  EXPECT_EQ(templates.scoring.by, ScoringMethod::Template);
  EXPECT_EQ(templates.points, 0);
  const PairScoring bank_points =
      pair_scoring(bank_of(false, false), {"by"}, asked, ScoringOptions{ScoringMethod::Matching}, intake);
  EXPECT_EQ(bank_points.points, default_bank_points(bank_points.descriptor)) << "no points in the bank: the default";
}

TEST(PairScoring, AnotherRowOrderWithoutQuantilesKeepsARowPerSample) {
  TemplateBank bank = bank_of(false, false);
  bank.options.quantiles = 20;
  DescriptorOptions asked = bank.options;
  asked.order = RowOrder::Sampling;
  IntakeOptions intake;
  EXPECT_EQ(pair_scoring(bank, {"order"}, asked, {}, intake).descriptor.quantiles, 0);
  EXPECT_EQ(pair_scoring(bank, {}, asked, {}, intake).descriptor.quantiles, 20);
}

TEST(PairScoring, RefusesWhatDoesNotGoWithTheMethod) {
  const TemplateBank bank = bank_of(true, true);
  IntakeOptions intake;
  const auto kind_of = [&](const std::vector<std::string>& given, ScoringMethod by, int points) {
    try {
      pair_scoring(bank, given, bank.options, with_points(by, points), intake);
    } catch (const ScoringConflict& e) {
      return static_cast<int>(e.kind);
    }
    return -1;
  };
  EXPECT_EQ(kind_of({"by", "metric"}, ScoringMethod::Fused, 0), static_cast<int>(ScoringConflict::Kind::TemplateOnly));
  EXPECT_EQ(kind_of({"normalization"}, ScoringMethod::Fused, 0), static_cast<int>(ScoringConflict::Kind::TemplateOnly));
  EXPECT_EQ(kind_of({"by", "points"}, ScoringMethod::Template, 5), static_cast<int>(ScoringConflict::Kind::PointsOnly));
  EXPECT_EQ(kind_of({"by", "points"}, ScoringMethod::Matching, 0), static_cast<int>(ScoringConflict::Kind::NoPoints));
  EXPECT_EQ(kind_of({"by", "points"}, ScoringMethod::Matching, 5), -1);
  EXPECT_EQ(kind_of({"metric"}, ScoringMethod::Fused, 0), -1) << "a metric alone: template matching";
}

TEST(PairScoring, AnInvalidCombinationIsAParameterError) {
  TemplateBank bank = bank_of(false, false);
  DescriptorOptions asked = bank.options;
  asked.angular_bins = 0;
  IntakeOptions intake;
  EXPECT_THROW(pair_scoring(bank, {"angular-bins"}, asked, {}, intake), ParameterError);
  EXPECT_THROW(
      pair_scoring(bank, {"by", "points"}, asked, with_points(ScoringMethod::Matching, kMaxSamples + 1), intake),
      ParameterError)
      << "points beyond the scoring table's range";
}

}  // namespace
}  // namespace isc
