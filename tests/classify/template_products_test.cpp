// The batched template scores against cv::matchTemplate (match_score), the
// scorer of record: every metric, to 1e-5, on descriptors as describe()
// makes them, z-scored ones and the pairs a normed metric has no value for.

#include "isc/classify/template_products.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "isc/classify/classify.h"
#include "isc/classify/distance.h"
#include "isc/core/exceptions.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace template_products_test {

constexpr int kRows = 50, kCols = 120;

cv::Mat uniform(std::uint64_t seed, double lo = 0.0, double hi = 1.0) {
  cv::Mat m(kRows, kCols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, lo, hi);
  return m;
}

/// Images and templates as the runs meet them: raw descriptors in [0, 1],
/// z-scored ones, a scaled and a negated copy, near copies, and the
/// degenerate ones (constant, all zero).
std::vector<cv::Mat> descriptors(std::uint64_t seed, int count) {
  std::vector<cv::Mat> out;
  for (int i = 0; i < count; ++i) {
    const auto s = seed + static_cast<std::uint64_t>(i);
    switch (i % 7) {
      case 0:
        out.push_back(uniform(s));
        break;
      case 1:
        out.push_back(normalize_columns(uniform(s), ColumnNormalization::ZScore));
        break;
      case 2:
        out.push_back(uniform(s, -3.0, 5.0));
        break;
      case 3:
        out.push_back(out.front() * 2.5 + uniform(s, 0.0, 1e-3));
        break;
      case 4:
        out.push_back(-out[1]);
        break;
      default:
        out.push_back(normalize_columns(uniform(s), ColumnNormalization::ZScore) + uniform(s + 99, 0.0, 0.01));
    }
  }
  return out;
}

TEST(TemplateProducts, AgreesWithMatchTemplateUnderEveryMetric) {
  std::vector<cv::Mat> images = descriptors(1, 14), templates = descriptors(1000, 14);
  images.push_back(cv::Mat(kRows, kCols, CV_32FC1, cv::Scalar(0.25)));
  images.push_back(cv::Mat::zeros(kRows, kCols, CV_32FC1));
  templates.push_back(cv::Mat(kRows, kCols, CV_32FC1, cv::Scalar(-2.0)));
  templates.push_back(cv::Mat::zeros(kRows, kCols, CV_32FC1));
  images.push_back(templates[3].clone());  // identical pairs: sqdiff 0, normed ±1
  templates.push_back(images[1].clone());
  const TemplateProducts products(images, templates, 2);
  ASSERT_EQ(products.images(), images.size());
  ASSERT_EQ(products.templates(), templates.size());
  int worst = 0;
  for (MatchMetric metric : all_metrics())
    for (std::size_t i = 0; i < images.size(); ++i)
      for (std::size_t j = 0; j < templates.size(); ++j) {
        const double expected = match_score(images[i], templates[j], metric);
        const double got = products.score(i, j, metric);
        if (!std::isfinite(expected)) {
          EXPECT_EQ(got, expected) << to_string(metric) << " " << i << " " << j;
          ++worst;
          continue;
        }
        const bool normed = metric == MatchMetric::SqDiffNormed || metric == MatchMetric::CCorrNormed ||
                            metric == MatchMetric::CCoeffNormed;
        const double scale =
            normed ? 1.0 : std::sqrt(cv::norm(images[i], cv::NORM_L2SQR) * cv::norm(templates[j], cv::NORM_L2SQR));
        EXPECT_LE(std::abs(got - expected), 1e-5 * std::max(scale, 1.0))
            << to_string(metric) << " image " << i << " template " << j << ": " << got << " vs " << expected;
      }
  // The degenerate pairs were met, under the normed metrics only.
  EXPECT_GT(worst, 0);
}

TEST(TemplateProducts, TheSameAtAnyThreadCount) {
  // 150 images: three blocks of rows.
  const std::vector<cv::Mat> images = descriptors(7, 150), templates = descriptors(70, 9);
  const TemplateProducts one(images, templates, 1), two(images, templates, 2), three(images, templates, 3);
  for (std::size_t i = 0; i < images.size(); ++i)
    for (std::size_t j = 0; j < templates.size(); ++j)
      for (MatchMetric metric : all_metrics()) {
        const double s = one.score(i, j, metric);
        EXPECT_TRUE(s == two.score(i, j, metric) || (std::isnan(s) && std::isnan(two.score(i, j, metric))));
        EXPECT_TRUE(s == three.score(i, j, metric) || (std::isnan(s) && std::isnan(three.score(i, j, metric))));
      }
}

/// Options for 16 x 8 descriptors.
DescriptorOptions small_options() {
  DescriptorOptions options;
  options.samples = 16;
  options.radii = {0.1, 0.2};
  return options;
}

/// Banks and leave-one-out runs of templates alone: the batched products
/// serve the six metrics (the fused distance matches point sets instead).
const BankSettings kTemplatesOnly{BankMode::All, ColumnNormalization::ZScore, 0};

/// Three noisy classes.
std::vector<LabelledDescriptor> noisy_items(int count) {
  std::vector<LabelledDescriptor> items;
  for (int i = 0; i < count; ++i) {
    const int label = i % 3;
    cv::Mat m(16, 8, CV_32FC1);
    cv::RNG rng(static_cast<std::uint64_t>(label) + 1);
    rng.fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::Mat noise(16, 8, CV_32FC1);
    cv::RNG(static_cast<std::uint64_t>(100 + i)).fill(noise, cv::RNG::NORMAL, 0.0, 0.4);
    items.push_back({m + noise, label, "item" + std::to_string(i) + ".off"});
  }
  return items;
}

TEST(TemplateProducts, EvaluateGivesTheSameAnswersBatched) {
  const std::vector<LabelledDescriptor> items = noisy_items(36);
  const std::vector<LabelledDescriptor> members(items.begin(), items.begin() + 24),
      queries(items.begin() + 24, items.end());
  const DescriptorOptions options = small_options();
  const TemplateBank bank = build_bank({"a", "b", "c"}, members, options, 0, kTemplatesOnly);
  const Evaluation pairwise = evaluate(bank, queries, 1, std::numeric_limits<std::size_t>::max());
  const Evaluation batched = evaluate(bank, queries, 2, 0);
  ASSERT_EQ(pairwise.metrics.size(), 6u);  // the six metrics
  ASSERT_EQ(batched.metrics.size(), pairwise.metrics.size());
  int errors = 0;
  for (std::size_t m = 0; m < pairwise.metrics.size(); ++m) {
    EXPECT_EQ(batched.metrics[m].confusion, pairwise.metrics[m].confusion) << pairwise.metrics[m].name;
    errors += pairwise.metrics[m].errors;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const Prediction &a = pairwise.predictions[q][m], &b = batched.predictions[q][m];
      EXPECT_EQ(a.label, b.label) << pairwise.metrics[m].name << " query " << q;
      EXPECT_EQ(a.unknown, b.unknown);
      for (std::size_t c = 0; c < a.class_scores.size(); ++c)
        EXPECT_NEAR(a.class_scores[c], b.class_scores[c], 1e-5 * std::max(1.0, std::abs(a.class_scores[c])))
            << pairwise.metrics[m].name << " query " << q << " class " << c;
    }
  }
  // The noise makes some queries wrong under some metric: the comparison
  // covers wrong answers too.
  EXPECT_GT(errors, 0);
}

TEST(TemplateProducts, LeaveOneOutGivesTheSameAnswersBatched) {
  const std::vector<LabelledDescriptor> items = noisy_items(30);
  const std::vector<std::string> classes = {"a", "b", "c"};
  const Evaluation pairwise = evaluate_leave_one_out(classes, items, small_options(), 0, kTemplatesOnly, 1,
                                                     std::numeric_limits<std::size_t>::max());
  const Evaluation batched = evaluate_leave_one_out(classes, items, small_options(), 0, kTemplatesOnly, 2, 0);
  ASSERT_EQ(pairwise.metrics.size(), 6u);
  for (std::size_t m = 0; m < pairwise.metrics.size(); ++m) {
    EXPECT_EQ(batched.metrics[m].confusion, pairwise.metrics[m].confusion) << pairwise.metrics[m].name;
    for (std::size_t i = 0; i < items.size(); ++i)
      EXPECT_NEAR(batched.predictions[i][m].score, pairwise.predictions[i][m].score,
                  1e-5 * std::max(1.0, std::abs(pairwise.predictions[i][m].score)))
          << pairwise.metrics[m].name << " item " << i;
  }
}

TEST(TemplateProducts, PairwiseDistancesAreTheSameBatched) {
  const std::vector<LabelledDescriptor> items = noisy_items(30);
  std::vector<ScoringOptions> scorings;
  for (MatchMetric metric : all_metrics()) scorings.push_back({ScoringMethod::Template, metric});
  for (const ScoringOptions& scoring : scorings) {
    const Eigen::MatrixXd pairwise =
        pairwise_distances(items, scoring, 1, nullptr, std::numeric_limits<std::size_t>::max());
    const Eigen::MatrixXd batched = pairwise_distances(items, scoring, 2, nullptr, 0);
    for (Eigen::Index i = 0; i < pairwise.rows(); ++i)
      for (Eigen::Index j = 0; j < pairwise.cols(); ++j)
        EXPECT_NEAR(batched(i, j), pairwise(i, j), 1e-5 * std::max(1.0, std::abs(pairwise(i, j))))
            << to_string(scoring.metric) << " " << i << " " << j;
  }
}

TEST(TemplateProducts, RefusesMixedSizesAndEmptyLists) {
  const std::vector<cv::Mat> images = descriptors(3, 2);
  EXPECT_THROW(TemplateProducts({}, images), InvalidInput);
  EXPECT_THROW(TemplateProducts(images, {}), InvalidInput);
  EXPECT_THROW(TemplateProducts(images, {cv::Mat::zeros(kRows, kCols - 1, CV_32FC1)}), InvalidInput);
  EXPECT_THROW(TemplateProducts(images, {cv::Mat::zeros(kRows, kCols, CV_64FC1)}), InvalidInput);
}

}  // namespace template_products_test
}  // namespace isc
