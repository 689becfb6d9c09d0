// The parameter tables (isc/core/parameter.h) of every option family: each
// names a member once, its ranges hold its default, names are unique where
// a command binds several tables, and each struct's validate() holds the
// checks between its parameters.

#include "isc/core/parameter.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "isc/classify/distance.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"
#include "isc/correspondence/dense_map.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/mesh/resample.h"
#include "isc/spectral/mesh_hks.h"

namespace isc {
namespace {

/// The names of Options' table, in order, and checks of each entry: it
/// reaches a member, a ranged one holds its default.
template <typename Options>
std::vector<std::string> names_of() {
  std::vector<std::string> names;
  const Options defaults{};
  visit_parameters<Options>([&](const auto& p) {
    names.emplace_back(p.name);
    EXPECT_TRUE((p.member != nullptr) != (p.field != nullptr)) << p.name;
    const auto& value = value_of(defaults, p);
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (p.has_range()) {
        EXPECT_GE(static_cast<double>(value), static_cast<double>(p.min)) << p.name;
        EXPECT_LE(static_cast<double>(value), static_cast<double>(p.max)) << p.name;
      }
    }
  });
  return names;
}

TEST(Parameter, ValueOfReachesMembersAndNestedFields) {
  DenseMatchOptions o;
  int visited = 0;
  for_each_dense_match_parameter([&](const auto& p) {
    using T = std::decay_t<decltype(value_of(o, p))>;
    if constexpr (std::is_same_v<T, int>) {
      value_of(o, p) = 100 + visited;
      ++visited;
    }
  });
  EXPECT_EQ(visited, 3);
  EXPECT_EQ(o.select_at, 100);
  EXPECT_EQ(o.zoomout.to, 101);
  EXPECT_EQ(o.zoomout.step, 102);
}

TEST(Parameter, TheTablesNameEachParameterOnceAndHoldTheirDefaults) {
  const std::vector<std::string> intake = names_of<IntakeOptions>();
  const std::vector<std::string> descriptor = names_of<DescriptorOptions>();
  const std::vector<std::string> spectral = names_of<MeshSpectrumOptions>();
  const std::vector<std::string> dense = names_of<DenseMatchOptions>();
  const std::vector<std::string> bank = names_of<BankSettings>();
  EXPECT_EQ(intake, (std::vector<std::string>{"vertices", "strict", "max-input-vertices"}));
  EXPECT_EQ(spectral, (std::vector<std::string>{"laplacian", "eigenpairs", "solver"}));
  EXPECT_EQ(dense,
            (std::vector<std::string>{"basis", "select-at", "zoomout-to", "zoomout-step", "orientation-weight"}));
  const std::vector<std::string> scoring = names_of<ScoringOptions>();
  EXPECT_EQ(bank, (std::vector<std::string>{"mode", "normalization", "points"}));
  EXPECT_EQ(scoring, (std::vector<std::string>{"by", "metric", "normalization", "points"}));
  EXPECT_EQ(descriptor.size(), 15u);
  // Tables one command binds together (match: intake, dense match and
  // descriptor; build-bank: intake, bank settings and descriptor;
  // classify and evaluate-retrieval: intake, descriptor and scoring) share
  // no name.
  for (const auto& together : {std::vector<std::vector<std::string>>{intake, dense, descriptor},
                               std::vector<std::vector<std::string>>{intake, bank, descriptor},
                               std::vector<std::vector<std::string>>{intake, descriptor, scoring},
                               std::vector<std::vector<std::string>>{intake, spectral}}) {
    std::set<std::string> seen;
    for (const auto& table : together)
      for (const std::string& name : table) EXPECT_TRUE(seen.insert(name).second) << name;
  }
}

TEST(Parameter, TheResamplingTargetHasOneDefault) {
  EXPECT_EQ(IntakeOptions{}.vertices, ResampleOptions{}.vertices);
  EXPECT_EQ(TemplateBank{}.vertices, ResampleOptions{}.vertices);
}

TEST(Parameter, DenseMatchValidateChecksEachRangeAndTheSizesAgainstEachOther) {
  EXPECT_NO_THROW(DenseMatchOptions{}.validate());
  const auto says = [](const DenseMatchOptions& o, const std::string& message) {
    try {
      o.validate();
      ADD_FAILURE() << "accepted, expected: " << message;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  DenseMatchOptions o;
  o.select_at = 130;
  says(o, "select-at 130 is beyond zoomout-to 120");
  o = {};
  o.bases = {6, 50};
  says(o, "basis 50 is beyond select-at 40 (every candidate is refined to that size before they are compared)");
  o = {};
  o.bases = {};
  says(o, "basis: no basis size given");
  o = {};
  o.zoomout.to = 1001;
  says(o, "zoomout-to 1001 is not in [2, 1000]");
  o = {};
  o.zoomout.step = 0;
  says(o, "zoomout-step 0 is not in [1, 1000]");
  o = {};
  o.fmap.orientation_weight = -0.5;
  says(o, "orientation-weight -0.5 is not in [0, 1000000]");
  o = {};
  o.bases = {1};
  says(o, "basis 1 is not in [2, 1000]");
}

TEST(Parameter, SpectralValidateChecksTheEigenpairsUnlessAutomatic) {
  MeshSpectrumOptions o;
  EXPECT_NO_THROW(o.validate());
  o.spectrum.k = 0;
  EXPECT_THROW(o.validate(), InvalidInput);
  o.auto_eigenpairs = true;
  EXPECT_NO_THROW(o.validate());
  o = {};
  o.spectrum.k = kMaxEigenpairs + 1;
  EXPECT_THROW(o.validate(), InvalidInput);
}

TEST(Parameter, ScoringValidateChecksThePointsRange) {
  ScoringOptions o;
  EXPECT_NO_THROW(o.validate());
  o.points = kMaxSamples;
  EXPECT_NO_THROW(o.validate());
  o.points = kMaxSamples + 1;
  try {
    o.validate();
    ADD_FAILURE() << "accepted points beyond kMaxSamples";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "points 1000001 is not in [0, 1000000]");
  }
  o.points = -1;
  EXPECT_THROW(o.validate(), InvalidInput);
  // The range is the bank's points', declared there once.
  long long bank_min = 1, bank_max = 0, min = 1, max = 0;
  for_each_bank_parameter([&](const auto& p) {
    if (std::string(p.name) == "points") bank_min = p.min, bank_max = p.max;
  });
  for_each_scoring_parameter([&](const auto& p) {
    if (std::string(p.name) == "points") min = p.min, max = p.max;
  });
  EXPECT_EQ(min, bank_min);
  EXPECT_EQ(max, bank_max);
  EXPECT_LE(bank_min, bank_max);
}

TEST(Parameter, TheScoringMetricTakesAllForEveryMetric) {
  ScoringOptions o;
  EXPECT_EQ(o.metrics(), std::vector<MatchMetric>{MatchMetric::CCoeffNormed});
  o.metric = MatchMetric::SqDiff;
  EXPECT_EQ(o.metrics(), std::vector<MatchMetric>{MatchMetric::SqDiff});
  o.every_metric = true;
  EXPECT_EQ(o.metrics(), all_metrics());
  int words = 0;
  for_each_scoring_parameter([&](const auto& p) {
    if (p.automatic == nullptr) return;
    ++words;
    EXPECT_STREQ(p.name, "metric");
    EXPECT_STREQ(p.automatic_word, "all");
  });
  EXPECT_EQ(words, 1);
}

TEST(Parameter, TheBankPointsDefaultIsResolvedFromTheDescriptorOptions) {
  DescriptorOptions descriptor;
  EXPECT_EQ(with_default_points({}, false, descriptor).points, BankSettings{}.points);
  descriptor.samples = 12;
  EXPECT_EQ(with_default_points({}, false, descriptor).points, 12);
  BankSettings given;
  given.points = 7;
  EXPECT_EQ(with_default_points(given, true, descriptor).points, 7);
  EXPECT_EQ(to_string(DenseMatchOptions{}),
            "basis=6,8,10,12,15,20,30 select-at=40 probes=wks:100/5 zoomout-to=120 zoomout-step=5 "
            "orientation-weight=1");
}

}  // namespace
}  // namespace isc
