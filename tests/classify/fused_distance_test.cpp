#include "isc/classify/fused_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "isc/classify/classify.h"
#include "isc/classify/distance.h"
#include "isc/classify/retrieval.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"
#include "isc/correspondence/correspondence.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace fused_distance_test {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

constexpr int kRows = 16, kCols = 8, kPoints = 12;

/// Options that make kRows × kCols descriptors, for banks written to files.
DescriptorOptions small_options() {
  DescriptorOptions o;
  o.samples = kRows;
  o.radii = {0.1, 0.2};  // 2 rings × 4 bins × 1 field
  return o;
}

/// A bank of every member with kPoints point rows each.
BankSettings fused_settings(BankMode mode = BankMode::All) { return {mode, ColumnNormalization::ZScore, kPoints}; }

cv::Mat random_matrix(std::uint64_t seed, double sigma = 1.0, int rows = kRows) {
  cv::Mat m(rows, kCols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::NORMAL, 0.0, sigma);
  return m;
}

/// Per-point rows as ISC rows are: non-negative, here a class pattern in
/// [0, 1] plus noise.
cv::Mat random_points(std::uint64_t seed, const cv::Mat& base, double noise) {
  return cv::abs(base + random_matrix(seed, noise, kPoints));
}

GlobalDescriptor random_global(std::uint64_t seed, const GlobalDescriptor& base, double noise) {
  cv::RNG rng(seed);
  GlobalDescriptor g = base;
  for (float& v : g.shape_dna) v += static_cast<float>(rng.gaussian(noise));
  for (float& v : g.harmonics) v = std::max(0.0f, v + static_cast<float>(rng.gaussian(noise * 0.1)));
  return g;
}

/// Three classes of six: each a noisy copy of its class's descriptor, point
/// rows and global descriptor, the noise large enough that no channel alone
/// is perfect.
std::vector<LabelledDescriptor> noisy_classes(double noise) {
  std::vector<LabelledDescriptor> items;
  for (int c = 0; c < 3; ++c) {
    const cv::Mat base = random_matrix(50 + static_cast<std::uint64_t>(c));
    cv::Mat points(kPoints, kCols, CV_32FC1);
    cv::RNG(70 + static_cast<std::uint64_t>(c)).fill(points, cv::RNG::UNIFORM, 0.0, 1.0);
    GlobalDescriptor g;
    for (int k = 0; k < 10; ++k) g.shape_dna.push_back(static_cast<float>(0.3 * k + 0.2 * c * (k % 3)));
    for (int k = 0; k < 8; ++k) g.harmonics.push_back(static_cast<float>(0.1 * (1 + ((k + c) % 4))));
    g = random_global(7 + static_cast<std::uint64_t>(c), g, 0.0);
    for (int k = 0; k < 6; ++k) {
      const auto seed = static_cast<std::uint64_t>(100 * c + k);
      items.push_back({base + random_matrix(1000 + seed, noise), c, "item" + std::to_string(items.size()),
                       random_points(3000 + seed, points, noise * 0.5), random_global(2000 + seed, g, noise * 0.25)});
    }
  }
  return items;
}

TEST(FusedDistance, LocalScaleIsTheKthSmallest) {
  EXPECT_DOUBLE_EQ(local_scale({5, 1, 4, 2, 3}, 2), 2.0);
  EXPECT_DOUBLE_EQ(local_scale({5, 1, 4, 2, 3}, 9), 5.0);  // fewer than k: the largest
  EXPECT_DOUBLE_EQ(local_scale({}, 3), 0.0);
  std::vector<double> nine = {9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(local_scale(nine), static_cast<double>(kLocalScaleNeighbour));
}

TEST(FusedDistance, SumsEachChannelOverTheGeometricMeanOfTheScales) {
  const ChannelDistances d = {2.0, 3.0, 0.5}, a = {1.0, 4.0, 0.25}, b = {4.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(fused_distance(d, a, b), 2.0 / 2.0 + 3.0 / 2.0 + 0.5 / 0.5);
  // Scales of zero (duplicates) and infinite distances: never NaN.
  const ChannelDistances zero = {0, 0, 0};
  EXPECT_TRUE(std::isfinite(fused_distance(zero, zero, zero)));
  EXPECT_EQ(fused_distance(zero, zero, zero), 0.0);
  EXPECT_GT(fused_distance({1e-3, 0, 0}, {0, 1, 1}, {0, 1, 1}), 1e100);
  EXPECT_EQ(fused_distance({std::numeric_limits<double>::infinity(), 0, 0}, a, b),
            std::numeric_limits<double>::infinity());
}

TEST(FusedDistance, SetHoldsEveryPairAndEachShapesScales) {
  const auto items = noisy_classes(0.8);
  std::vector<cv::Mat> p;
  std::vector<GlobalDescriptor> g;
  for (const auto& item : items) {
    p.push_back(item.points);
    g.push_back(item.global);
  }
  const FusedSet one = fused_set(p, g, 1), three = fused_set(p, g, 3);
  for (int c = 0; c < kFusedChannels; ++c) {
    const auto& ch = one.channels[static_cast<std::size_t>(c)];
    EXPECT_EQ(ch, three.channels[static_cast<std::size_t>(c)]);
    EXPECT_EQ(ch, ch.transpose());
    EXPECT_EQ(ch.diagonal().norm(), 0.0);
  }
  EXPECT_EQ(one.scales, three.scales);
  const ChannelDistances d = channel_distances(p[2], g[2], p[11], g[11]);
  for (int c = 0; c < kFusedChannels; ++c)
    EXPECT_DOUBLE_EQ(one.channels[static_cast<std::size_t>(c)](2, 11), d[static_cast<std::size_t>(c)]);
  EXPECT_DOUBLE_EQ(d[0], matching_cost(p[2], p[11]));
  EXPECT_GT(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], shape_dna_distance(g[2], g[11]));
  EXPECT_DOUBLE_EQ(d[2], harmonics_distance(g[2], g[11]));
  // Item 5's scale in the shell-harmonics channel: its 7th nearest other item there.
  std::vector<double> row;
  for (std::size_t j = 0; j < items.size(); ++j)
    if (j != 5) row.push_back(one.channels[2](5, static_cast<Eigen::Index>(j)));
  std::sort(row.begin(), row.end());
  EXPECT_DOUBLE_EQ(one.scales[5][2], row[kLocalScaleNeighbour - 1]);

  std::vector<GlobalDescriptor> missing = g;
  missing[4] = {};
  EXPECT_THROW(fused_set(p, missing), InvalidInput);
  std::vector<cv::Mat> narrow = p;
  narrow[3] = narrow[3].colRange(0, kCols - 1).clone();
  EXPECT_THROW(fused_set(narrow, g), InvalidInput);
}

TEST(FusedDistance, BeatsEveryChannelAloneOnNoisyClasses) {
  const auto items = noisy_classes(1.6);
  std::vector<int> labels;
  for (const auto& item : items) labels.push_back(item.label);
  ScoringOptions fused, matching;
  fused.by = ScoringMethod::Fused;
  matching.by = ScoringMethod::Matching;
  const double nn_fused = evaluate_retrieval(pairwise_distances(items, fused), labels, 3).overall.first_tier;
  const double nn_matching = evaluate_retrieval(pairwise_distances(items, matching), labels, 3).overall.first_tier;
  EXPECT_GT(nn_fused, nn_matching);
}

TEST(FusedDistance, LeaveOneOutRowIsTheRetrievalNearestNeighbour) {
  const auto items = noisy_classes(1.6);
  std::vector<int> labels;
  for (const auto& item : items) labels.push_back(item.label);
  const Evaluation loo = evaluate_leave_one_out({"a", "b", "c"}, items, DescriptorOptions{}, 0, fused_settings());
  ASSERT_EQ(loo.metrics.back().name, kFusedName);
  ASSERT_EQ(loo.metrics[loo.metrics.size() - 2].name, kMatchingName);
  ScoringOptions fused;
  fused.by = ScoringMethod::Fused;
  const RetrievalEvaluation r = evaluate_retrieval(pairwise_distances(items, fused), labels, 3);
  EXPECT_DOUBLE_EQ(r.overall.nn, 1.0 - loo.metrics.back().error_rate);
  for (std::size_t i = 0; i < items.size(); ++i)
    EXPECT_EQ(labels[static_cast<std::size_t>(r.nearest[i])], loo.predictions[i].back().label) << i;
  // Without point rows there is neither a matching nor a fused row.
  BankSettings templates_only = fused_settings();
  templates_only.points = 0;
  const Evaluation plain = evaluate_leave_one_out({"a", "b", "c"}, items, DescriptorOptions{}, 0, templates_only);
  EXPECT_EQ(plain.metrics.size(), all_metrics().size());
}

TEST(FusedDistance, BankKeepsGlobalsAndScalesAndClassifiesItsMembers) {
  const auto items = noisy_classes(0.5);
  const TemplateBank bank = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings(), 2);
  ASSERT_TRUE(bank.has_global());
  ASSERT_EQ(bank.scales.size(), items.size());
  const BankFusion fusion = bank_fusion(bank.point_sets, 1);
  EXPECT_EQ(bank.scales, fusion.scales);
  EXPECT_EQ(bank.unknown_above, fusion.unknown_above);
  EXPECT_GT(bank.unknown_above, 0.0);
  EXPECT_TRUE(std::isfinite(bank.unknown_above));
  EXPECT_EQ(default_scoring(bank), ScoringMethod::Fused);
  for (const auto& t : bank.templates) EXPECT_TRUE(t.global.empty());
  for (const auto& item : items)
    EXPECT_EQ(classify_fused(bank, item.points, item.global).label, item.label) << item.source;

  const fs::path path = fs::path(ISC_TEST_TMP_DIR) / "fused_bank.yml.gz";
  write_bank(path.string(), bank);
  const TemplateBank back = read_bank(path.string());
  ASSERT_TRUE(back.has_global());
  EXPECT_EQ(back.scales, bank.scales);
  ASSERT_EQ(back.point_sets.size(), bank.point_sets.size());
  for (std::size_t t = 0; t < bank.point_sets.size(); ++t) {
    EXPECT_EQ(back.point_sets[t].global.shape_dna, bank.point_sets[t].global.shape_dna);
    EXPECT_EQ(back.point_sets[t].global.harmonics, bank.point_sets[t].global.harmonics);
  }
  const Prediction p = classify_fused(back, items[4].points, items[4].global);
  EXPECT_EQ(p.label, items[4].label);
  EXPECT_DOUBLE_EQ(p.score, classify_fused(bank, items[4].points, items[4].global).score);
  // The same at any thread count.
  EXPECT_EQ(classify_fused(bank, items[4].points, items[4].global, 3).class_scores, p.class_scores);

  // The fused distance compares the members' point sets whatever the mode:
  // a bank of mean templates fuses exactly as one of every member.
  const TemplateBank means = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings(BankMode::Mean));
  ASSERT_TRUE(means.has_global());
  EXPECT_EQ(means.templates.size(), 3u);
  EXPECT_EQ(means.scales, bank.scales);
  EXPECT_EQ(classify_fused(means, items[9].points, items[9].global).class_scores,
            classify_fused(bank, items[9].points, items[9].global).class_scores);
}

TEST(FusedDistance, AQueryOutsideTheBankScoresByHand) {
  // A query that is not a member: its three distances to each member,
  // each over √(σ_query σ_member), where the query's scale is its 7th
  // nearest member and the member's its 7th nearest other member, both per
  // channel, recomputed here from the channel distances alone.
  const auto items = noisy_classes(1.0);
  const TemplateBank bank = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings());
  ASSERT_TRUE(bank.has_global());
  const std::size_t n = items.size();
  auto distances = [](const LabelledDescriptor& x, const LabelledDescriptor& y) {
    return ChannelDistances{matching_cost(x.points, y.points), shape_dna_distance(x.global, y.global),
                            harmonics_distance(x.global, y.global)};
  };
  auto seventh = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[kLocalScaleNeighbour - 1];
  };
  std::vector<ChannelDistances> member_scale(n);
  for (std::size_t m = 0; m < n; ++m)
    for (std::size_t c = 0; c < kFusedChannels; ++c) {
      std::vector<double> others;
      for (std::size_t j = 0; j < n; ++j)
        if (j != m) others.push_back(distances(items[m], items[j])[c]);
      member_scale[m][c] = seventh(others);
      EXPECT_NEAR(bank.scales[m][c], member_scale[m][c], 1e-12 * member_scale[m][c]) << m << " " << c;
    }
  // Queries: members disturbed, each nearer one class than the others but
  // no copy of any member. Their local scales differ from the members'.
  std::vector<LabelledDescriptor> queries;
  for (std::size_t k = 0; k < n; k += 2) {
    // A new matrix: assigning the expression to a copy of items[k] would
    // write into the member's own rows, which it shares.
    const cv::Mat disturbed = cv::abs(items[k].points + random_matrix(9000 + k, 0.4, kPoints));
    queries.push_back({items[k].matrix, items[k].label, "query" + std::to_string(k), disturbed,
                       random_global(9100 + k, items[k].global, 0.3)});
  }
  std::size_t scales_differ = 0;
  for (const auto& q : queries) {
    std::vector<ChannelDistances> d;
    for (const auto& m : items) d.push_back(distances(q, m));
    ChannelDistances own{};
    for (std::size_t c = 0; c < kFusedChannels; ++c) {
      std::vector<double> column;
      for (const auto& row : d) column.push_back(row[c]);
      own[c] = seventh(column);
    }
    std::vector<double> best(bank.classes.size(), std::numeric_limits<double>::infinity());
    for (std::size_t m = 0; m < n; ++m) {
      double fused = 0.0;
      for (std::size_t c = 0; c < kFusedChannels; ++c) {
        fused += d[m][c] / std::sqrt(own[c] * member_scale[m][c]);
        scales_differ += std::abs(own[c] - member_scale[m][c]) > 0.05 * member_scale[m][c];
      }
      auto& b = best[static_cast<std::size_t>(items[m].label)];
      b = std::min(b, fused);
    }
    const int label = static_cast<int>(std::min_element(best.begin(), best.end()) - best.begin());
    const Prediction p = classify_fused(bank, q.points, q.global);
    ASSERT_EQ(p.class_scores.size(), best.size());
    for (std::size_t c = 0; c < best.size(); ++c)
      EXPECT_NEAR(p.class_scores[c], best[c], 1e-12 * best[c]) << q.source << " class " << c;
    EXPECT_EQ(p.label, label) << q.source;
    EXPECT_NEAR(p.score, best[static_cast<std::size_t>(label)], 1e-12 * p.score) << q.source;
    EXPECT_EQ(p.unknown, p.score > bank.unknown_above) << q.source;
  }
  // The scales the query and its candidates bring differ, so that it
  // matters whose is whose (most of the pairs by over 5%).
  EXPECT_GT(scales_differ, queries.size() * n * kFusedChannels / 2);
  // evaluate() scores a test set the same way.
  const Evaluation e = evaluate(bank, queries);
  ASSERT_EQ(e.metrics.back().name, kFusedName);
  for (std::size_t i = 0; i < queries.size(); ++i)
    EXPECT_EQ(e.predictions[i].back().class_scores,
              classify_fused(bank, queries[i].points, queries[i].global).class_scores)
        << queries[i].source;
}

TEST(FusedDistance, AQueryBeyondTheBanksOwnNearestDistancesIsUnknown) {
  const auto items = noisy_classes(0.5);
  const TemplateBank bank = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings());
  for (const auto& item : items) EXPECT_FALSE(classify_fused(bank, item.points, item.global).unknown) << item.source;
  // The threshold: the 95% quantile (nearest rank) of the members'
  // leave-one-out nearest distances, here the 18th of 18.
  ScoringOptions fused;
  fused.by = ScoringMethod::Fused;
  Eigen::MatrixXd d = pairwise_distances(items, fused);
  d.diagonal().setConstant(std::numeric_limits<double>::infinity());
  std::vector<double> nearest;
  for (Eigen::Index i = 0; i < d.rows(); ++i) nearest.push_back(d.row(i).minCoeff());
  std::sort(nearest.begin(), nearest.end());
  EXPECT_DOUBLE_EQ(bank.unknown_above, nearest[17]);
  std::vector<LabelledDescriptor> more = items;
  for (const auto& item : noisy_classes(0.7)) more.push_back(item);  // 36 members: the 35th
  const TemplateBank larger = build_bank({"a", "b", "c"}, more, small_options(), 0, fused_settings());
  d = pairwise_distances(more, fused);
  d.diagonal().setConstant(std::numeric_limits<double>::infinity());
  nearest.clear();
  for (Eigen::Index i = 0; i < d.rows(); ++i) nearest.push_back(d.row(i).minCoeff());
  std::sort(nearest.begin(), nearest.end());
  EXPECT_DOUBLE_EQ(larger.unknown_above, nearest[34]);
  // Another class altogether: point rows and a global descriptor of its own.
  GlobalDescriptor far = items[0].global;
  for (float& v : far.shape_dna) v = -v * 3.0f;
  std::reverse(far.harmonics.begin(), far.harmonics.end());
  cv::Mat other(kPoints, kCols, CV_32FC1, cv::Scalar(0.0f));
  other.col(0).setTo(1.0f);  // all its mass in one bin
  const Prediction p = classify_fused(bank, other, far);
  EXPECT_TRUE(p.unknown);
  EXPECT_GT(p.score, bank.unknown_above);
  // A near copy of a member: known.
  EXPECT_FALSE(
      classify_fused(bank, cv::abs(items[7].points + random_matrix(5, 0.01, kPoints)), items[7].global).unknown);
}

TEST(FusedDistance, ABankWithoutGlobalsOrPointsScoresByTemplate) {
  auto items = noisy_classes(0.5);
  // Point rows without global descriptors: matching, not fused.
  auto some_without = items;
  some_without[3].global = {};
  const TemplateBank bank = build_bank({"a", "b", "c"}, some_without, small_options(), 0, fused_settings());
  EXPECT_FALSE(bank.has_global());
  EXPECT_EQ(default_scoring(bank), ScoringMethod::Template);
  for (const auto& t : bank.point_sets) EXPECT_TRUE(t.global.empty());
  EXPECT_THROW(classify_fused(bank, items[0].points, items[0].global), InvalidInput);
  EXPECT_EQ(scoring_unavailable(bank, ScoringMethod::Matching), "");
  // Global descriptors without point rows: neither.
  BankSettings templates_only = fused_settings();
  templates_only.points = 0;
  const TemplateBank plain = build_bank({"a", "b", "c"}, items, small_options(), 0, templates_only);
  EXPECT_FALSE(plain.has_global());
  EXPECT_TRUE(plain.point_sets.empty());
  EXPECT_EQ(default_scoring(plain), ScoringMethod::Template);
  EXPECT_EQ(scoring_unavailable(plain, ScoringMethod::Fused),
            "the bank holds no per-point descriptors for by='fused' (build it with points=N)");
  EXPECT_EQ(scoring_unavailable(bank, ScoringMethod::Fused),
            "the bank holds no global descriptors for by='fused' (rebuild it)");
}

TEST(FusedDistance, ClassifyRefusesAQueryThatDoesNotFit) {
  const auto items = noisy_classes(0.5);
  const TemplateBank bank = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings());
  EXPECT_THROW(classify_fused(bank, items[0].points.colRange(0, kCols - 1).clone(), items[0].global), InvalidInput);
  GlobalDescriptor shorter = items[0].global;
  shorter.harmonics.pop_back();
  EXPECT_THROW(classify_fused(bank, items[0].points, shorter), InvalidInput);
  EXPECT_THROW(classify_fused(bank, items[0].points, GlobalDescriptor{}), InvalidInput);
}

TEST(FusedDistance, TamperedScalesAreRefused) {
  const auto items = noisy_classes(0.5);
  const TemplateBank bank = build_bank({"a", "b", "c"}, items, small_options(), 0, fused_settings());
  const fs::path path = fs::path(ISC_TEST_TMP_DIR) / "fused_bank_plain.yml";
  write_bank(path.string(), bank);
  std::string text = read_text(path);
  const std::size_t at = text.find("scales:");
  ASSERT_NE(at, std::string::npos);
  const std::size_t digit = text.find_first_of("123456789", text.find("data:", at));
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  try {
    read_bank(path.string());
    FAIL() << "a modified scale was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
}

}  // namespace fused_distance_test
}  // namespace isc
