#include "isc/classify/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "isc/core/exceptions.h"

namespace isc {
// Named, not anonymous: the stage's test files are compiled as one unity
// source (tests/CMakeLists.txt), and other files define some of these names.
namespace matching_test {

cv::Mat random_matrix(int rows, int cols, std::uint64_t seed, float lo = 0.0f, float hi = 1.0f) {
  cv::Mat m(rows, cols, CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, lo, hi);
  return m;
}

cv::Mat from_values(int rows, int cols, std::vector<float> values) {
  return cv::Mat(rows, cols, CV_32FC1, values.data()).clone();
}

/// The metric's value for one placement, from its textbook formula in double
/// (OpenCV's documentation of TemplateMatchModes): the oracle.
double naive_score(const cv::Mat& window, const cv::Mat& templ, MatchMetric metric) {
  const int n = templ.rows * templ.cols;
  double mw = 0, mt = 0;
  for (int r = 0; r < templ.rows; ++r)
    for (int c = 0; c < templ.cols; ++c) {
      mw += window.at<float>(r, c);
      mt += templ.at<float>(r, c);
    }
  mw /= n;
  mt /= n;
  double sq = 0, ww = 0, tt = 0, wt = 0, cww = 0, ctt = 0, cwt = 0;
  for (int r = 0; r < templ.rows; ++r)
    for (int c = 0; c < templ.cols; ++c) {
      const double w = window.at<float>(r, c), t = templ.at<float>(r, c);
      sq += (w - t) * (w - t);
      ww += w * w;
      tt += t * t;
      wt += w * t;
      cww += (w - mw) * (w - mw);
      ctt += (t - mt) * (t - mt);
      cwt += (w - mw) * (t - mt);
    }
  switch (metric) {
    case MatchMetric::SqDiff:
      return sq;
    // OpenCV clamps this one at 1 (an unrelated pair scores 1, not ≈ 1.4).
    case MatchMetric::SqDiffNormed:
      return std::min(1.0, sq / std::sqrt(ww * tt));
    case MatchMetric::CCorr:
      return wt;
    case MatchMetric::CCorrNormed:
      return wt / std::sqrt(ww * tt);
    case MatchMetric::CCoeff:
      return cwt;
    case MatchMetric::CCoeffNormed:
      return cwt / std::sqrt(cww * ctt);
  }
  return 0;
}

/// Best naive score over every placement of the template.
double naive_best(const cv::Mat& image, const cv::Mat& templ, MatchMetric metric) {
  double best =
      lower_is_better(metric) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int r = 0; r + templ.rows <= image.rows; ++r)
    for (int c = 0; c + templ.cols <= image.cols; ++c) {
      const double s = naive_score(image(cv::Rect(c, r, templ.cols, templ.rows)), templ, metric);
      if (better_score(metric, s, best)) best = s;
    }
  return best;
}

double tolerance(double value) { return 1e-4 * std::max(1.0, std::abs(value)); }

TEST(Matching, ClosedFormsOnATinyPair) {
  // a = [1 2 3; 4 5 6], b = [1 3 3; 4 4 7]
  const cv::Mat a = from_values(2, 3, {1, 2, 3, 4, 5, 6});
  const cv::Mat b = from_values(2, 3, {1, 3, 3, 4, 4, 7});
  // Σ(a−b)² = 0+1+0+0+1+1 = 3; Σab = 1+6+9+16+20+42 = 94; Σa² = 91,
  // Σb² = 100; means 3.5 and 11/3.
  const double norms = std::sqrt(91.0 * 100.0);
  EXPECT_NEAR(match_score(a, b, MatchMetric::SqDiff), 3.0, 1e-4);
  EXPECT_NEAR(match_score(a, b, MatchMetric::SqDiffNormed), 3.0 / norms, 1e-6);
  EXPECT_NEAR(match_score(a, b, MatchMetric::CCorr), 94.0, 1e-4);
  EXPECT_NEAR(match_score(a, b, MatchMetric::CCorrNormed), 94.0 / norms, 1e-6);
  // Σ(a−ā)(b−b̄) = Σab − n·ā·b̄ = 94 − 6·3.5·11/3 = 17.
  EXPECT_NEAR(match_score(a, b, MatchMetric::CCoeff), 17.0, 1e-4);
  // Pearson: 17 / sqrt(Σ(a−ā)² · Σ(b−b̄)²) = 17 / sqrt(17.5 · (100 − 6·121/9)).
  EXPECT_NEAR(match_score(a, b, MatchMetric::CCoeffNormed), 17.0 / std::sqrt(17.5 * (100.0 - 6.0 * 121.0 / 9.0)), 1e-6);
  // A negatively correlated pair: c = [2 0 1; 3 3 -1], Σ(a−c)² = 63, Σac = 26,
  // Σc² = 24, Σ(a−ā)(c−c̄) = 26 − 6·3.5·4/3 = −2.
  const cv::Mat c = from_values(2, 3, {2, 0, 1, 3, 3, -1});
  EXPECT_NEAR(match_score(a, c, MatchMetric::SqDiff), 63.0, 1e-4);
  EXPECT_NEAR(match_score(a, c, MatchMetric::CCoeff), -2.0, 1e-4);
  EXPECT_NEAR(match_score(a, c, MatchMetric::CCoeffNormed), -2.0 / std::sqrt(17.5 * (24.0 - 6.0 * 16.0 / 9.0)), 1e-6);
  // OpenCV clamps TM_SQDIFF_NORMED at 1 (its formula gives 63/√(91·24) ≈ 1.35).
  EXPECT_EQ(match_score(a, c, MatchMetric::SqDiffNormed), 1.0);
}

TEST(Matching, EveryMetricEqualsItsFormulaOnRandomPairs) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const cv::Mat a = random_matrix(50, 12, seed, -1.0f, 2.0f);
    // Unrelated for odd seeds, correlated for even ones (sqdiff_normed < 1).
    cv::Mat b = random_matrix(50, 12, 100 + seed, -1.0f, 2.0f);
    if (seed % 2 == 0) b = a + 0.3 * b;
    for (auto metric : all_metrics()) {
      const double expected = naive_score(a, b, metric);
      EXPECT_NEAR(match_score(a, b, metric), expected, tolerance(expected)) << to_string(metric) << " seed " << seed;
    }
    // Pearson correlation of all entries is symmetric and in [−1, 1].
    const double r = match_score(a, b, MatchMetric::CCoeffNormed);
    EXPECT_NEAR(r, match_score(b, a, MatchMetric::CCoeffNormed), 1e-5);
    EXPECT_LE(std::abs(r), 1.0 + 1e-6);
  }
}

TEST(Matching, IdenticalImagesScorePerfectly) {
  const cv::Mat a = random_matrix(50, 12, 7);
  EXPECT_NEAR(match_score(a, a, MatchMetric::SqDiff), 0.0, 1e-3);
  EXPECT_NEAR(match_score(a, a, MatchMetric::SqDiffNormed), 0.0, 1e-5);
  EXPECT_NEAR(match_score(a, a, MatchMetric::CCorrNormed), 1.0, 1e-5);
  EXPECT_NEAR(match_score(a, a, MatchMetric::CCoeffNormed), 1.0, 1e-5);
  // Positive scaling changes sqdiff but no normed correlation.
  const cv::Mat b = a * 3.0;
  EXPECT_GT(match_score(a, b, MatchMetric::SqDiff), 1.0);
  EXPECT_NEAR(match_score(a, b, MatchMetric::CCorrNormed), 1.0, 1e-5);
  EXPECT_NEAR(match_score(a, b + 5.0, MatchMetric::CCoeffNormed), 1.0, 1e-5);
}

TEST(Matching, Direction) {
  for (auto metric : all_metrics()) {
    const bool lower = metric == MatchMetric::SqDiff || metric == MatchMetric::SqDiffNormed;
    EXPECT_EQ(lower_is_better(metric), lower) << to_string(metric);
    EXPECT_EQ(better_score(metric, 0.25, 0.5), lower) << to_string(metric);
    EXPECT_EQ(better_score(metric, 0.5, 0.25), !lower) << to_string(metric);
    EXPECT_FALSE(better_score(metric, 0.5, 0.5)) << to_string(metric);  // strict
  }
  // An identical image beats an unrelated one under every metric's own direction.
  const cv::Mat a = random_matrix(50, 12, 3), b = random_matrix(50, 12, 4);
  for (auto metric : all_metrics())
    EXPECT_TRUE(better_score(metric, match_score(a, a, metric), match_score(a, b, metric))) << to_string(metric);
}

TEST(Matching, SmallerTemplateSlidesToTheExactSubImage) {
  const cv::Mat image = random_matrix(50, 12, 11);
  // Smaller in rows only, then in both directions.
  for (const cv::Rect where : {cv::Rect(0, 17, 12, 10), cv::Rect(4, 23, 5, 9), cv::Rect(7, 41, 5, 9)}) {
    const cv::Mat templ = image(where).clone();
    EXPECT_NEAR(match_score(image, templ, MatchMetric::SqDiff), 0.0, 1e-4) << where;
    EXPECT_NEAR(match_score(image, templ, MatchMetric::SqDiffNormed), 0.0, 1e-5) << where;
    EXPECT_NEAR(match_score(image, templ, MatchMetric::CCoeffNormed), 1.0, 1e-5) << where;
    EXPECT_NEAR(match_score(image, templ, MatchMetric::CCorrNormed), 1.0, 1e-5) << where;
    // The unplaced score (the top-left placement) is far from perfect.
    EXPECT_GT(naive_score(image(cv::Rect(0, 0, templ.cols, templ.rows)), templ, MatchMetric::SqDiff), 1.0);
  }
  // Against a naive sliding reference for every metric.
  const cv::Mat templ = random_matrix(20, 9, 12);
  for (auto metric : all_metrics()) {
    const double expected = naive_best(image, templ, metric);
    EXPECT_NEAR(match_score(image, templ, metric), expected, tolerance(expected)) << to_string(metric);
  }
}

TEST(Matching, NamesRoundTrip) {
  const std::vector<std::string> names = {"sqdiff",       "sqdiff_normed", "ccorr",
                                          "ccorr_normed", "ccoeff",        "ccoeff_normed"};
  ASSERT_EQ(all_metrics().size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(to_string(all_metrics()[i]), names[i]);
    EXPECT_EQ(from_string<MatchMetric>(names[i]), all_metrics()[i]);
  }
  EXPECT_EQ(all_metrics().front(), MatchMetric::SqDiff);  // OpenCV's order
  EXPECT_EQ(all_metrics().back(), MatchMetric::CCoeffNormed);
  try {
    from_string<MatchMetric>("SQDIFF");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'SQDIFF'"), std::string::npos) << what;
    for (const auto& n : names) EXPECT_NE(what.find(n), std::string::npos) << n << " not in: " << what;
  }
  EXPECT_THROW(from_string<MatchMetric>(""), InvalidInput);

  for (auto n : {ColumnNormalization::None, ColumnNormalization::ZScore})
    EXPECT_EQ(from_string<ColumnNormalization>(to_string(n)), n);
  EXPECT_EQ(to_string(ColumnNormalization::ZScore), "zscore");
  EXPECT_THROW(from_string<ColumnNormalization>("minmax"), InvalidInput);
}

TEST(Matching, RefusesBadInputs) {
  const cv::Mat image = random_matrix(50, 12, 1);
  EXPECT_THROW(match_score(image, random_matrix(51, 12, 2), MatchMetric::SqDiff), InvalidInput);
  EXPECT_THROW(match_score(image, random_matrix(50, 13, 2), MatchMetric::CCoeffNormed), InvalidInput);
  try {
    match_score(image, random_matrix(60, 4, 2), MatchMetric::CCorr);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("60x4"), std::string::npos) << e.what();
  }
  cv::Mat doubles;
  image.convertTo(doubles, CV_64FC1);
  EXPECT_THROW(match_score(doubles, doubles, MatchMetric::SqDiff), InvalidInput);
  EXPECT_THROW(match_score(image, doubles, MatchMetric::SqDiff), InvalidInput);
  EXPECT_THROW(match_score(cv::Mat(), image, MatchMetric::SqDiff), InvalidInput);
  EXPECT_THROW(match_score(image, cv::Mat(), MatchMetric::SqDiff), InvalidInput);
}

TEST(Matching, ConstantImagesNeverWinUnderNormedMetrics) {
  const double inf = std::numeric_limits<double>::infinity();
  const cv::Mat varied = random_matrix(50, 12, 5);
  const cv::Mat constant(50, 12, CV_32FC1, cv::Scalar(3.0f));
  const cv::Mat zeros = cv::Mat::zeros(50, 12, CV_32FC1);
  // A constant image or template has no correlation coefficient: the worst
  // value, so that it loses against any real score.
  EXPECT_EQ(match_score(constant, varied, MatchMetric::CCoeffNormed), -inf);
  EXPECT_EQ(match_score(varied, constant, MatchMetric::CCoeffNormed), -inf);
  EXPECT_EQ(match_score(constant, constant, MatchMetric::CCoeffNormed), -inf);
  // An all-zero one (what zscore makes of a constant descriptor) has no norm.
  for (auto metric : {MatchMetric::SqDiffNormed, MatchMetric::CCorrNormed, MatchMetric::CCoeffNormed}) {
    const double worst = lower_is_better(metric) ? inf : -inf;
    EXPECT_EQ(match_score(zeros, varied, metric), worst) << to_string(metric);
    EXPECT_EQ(match_score(varied, zeros, metric), worst) << to_string(metric);
    EXPECT_TRUE(
        better_score(metric, match_score(varied, random_matrix(50, 12, 6), metric), match_score(varied, zeros, metric)))
        << to_string(metric);
  }
  // Sliding: a constant stretch of the image is skipped, the varied rest is not.
  cv::Mat image = random_matrix(50, 12, 8);
  image.rowRange(0, 20).setTo(2.0f);
  const cv::Mat templ = image.rowRange(25, 40).clone();
  EXPECT_NEAR(match_score(image, templ, MatchMetric::CCoeffNormed), 1.0, 1e-5);
  const cv::Mat flat = image.rowRange(0, 15).clone();
  EXPECT_EQ(match_score(image, flat, MatchMetric::CCoeffNormed), -inf);
  // Unnormed metrics are defined on constant images.
  EXPECT_NEAR(match_score(constant, constant, MatchMetric::SqDiff), 0.0, 1e-4);
  EXPECT_NEAR(match_score(constant, constant, MatchMetric::CCorr), 9.0 * 600, 1e-1);
}

void expect_standardized(const cv::Mat& z, const cv::Mat& original) {
  ASSERT_EQ(z.type(), CV_32FC1);
  ASSERT_EQ(z.size(), original.size());
  for (int c = 0; c < z.cols; ++c) {
    double mean = 0, var = 0;
    for (int r = 0; r < z.rows; ++r) mean += z.at<float>(r, c);
    mean /= z.rows;
    for (int r = 0; r < z.rows; ++r) var += (z.at<float>(r, c) - mean) * (z.at<float>(r, c) - mean);
    EXPECT_NEAR(mean, 0.0, 1e-5) << "column " << c;
    EXPECT_NEAR(std::sqrt(var / z.rows), 1.0, 1e-5) << "column " << c;
  }
}

TEST(Matching, ZScoreColumnsHaveMeanZeroAndUnitDeviation) {
  cv::Mat m = random_matrix(50, 12, 21, -3.0f, 7.0f);
  for (int c = 0; c < m.cols; ++c) {
    cv::Mat column = m.col(c);
    column *= std::pow(10.0, c % 4 - 2);  // magnitudes 0.01 … 10
  }
  const cv::Mat z = normalize_columns(m, ColumnNormalization::ZScore);
  expect_standardized(z, m);
  // Each column is an increasing affine image of the original: same order.
  for (int c = 0; c < m.cols; ++c)
    for (int r = 1; r < m.rows; ++r)
      EXPECT_EQ(m.at<float>(r, c) > m.at<float>(0, c), z.at<float>(r, c) > z.at<float>(0, c));

  // A constant column (at any level) becomes all zeros; the others are unaffected.
  cv::Mat with_flat = m.clone();
  with_flat.col(3).setTo(5.0f);
  with_flat.col(7).setTo(0.0f);
  const cv::Mat zf = normalize_columns(with_flat, ColumnNormalization::ZScore);
  EXPECT_EQ(cv::countNonZero(zf.col(3)), 0);
  EXPECT_EQ(cv::countNonZero(zf.col(7)), 0);
  EXPECT_EQ(cv::norm(zf.col(0), z.col(0), cv::NORM_INF), 0.0);

  // None: an unchanged copy, not a view.
  const cv::Mat same = normalize_columns(m, ColumnNormalization::None);
  EXPECT_EQ(cv::norm(same, m, cv::NORM_INF), 0.0);
  EXPECT_NE(same.data, m.data);
  cv::Mat doubles;
  m.convertTo(doubles, CV_64FC1);
  EXPECT_THROW(normalize_columns(doubles, ColumnNormalization::ZScore), InvalidInput);
}

TEST(Matching, ZScoreIsInvariantToIncreasingAffineMapsPerColumn) {
  const cv::Mat m = random_matrix(50, 12, 31);
  const cv::Mat z = normalize_columns(m, ColumnNormalization::ZScore);
  cv::RNG rng(32);
  cv::Mat mapped = m.clone();
  for (int c = 0; c < m.cols; ++c) {
    const double a = rng.uniform(0.2, 5.0), b = rng.uniform(-10.0, 10.0);
    mapped.col(c) = m.col(c) * a + b;
  }
  ASSERT_GT(cv::norm(mapped, m, cv::NORM_INF), 0.1);
  const cv::Mat zm = normalize_columns(mapped, ColumnNormalization::ZScore);
  EXPECT_LT(cv::norm(zm, z, cv::NORM_INF), 1e-4);
  // So every metric compares the mapped descriptor with another exactly as
  // the original.
  const cv::Mat other = normalize_columns(random_matrix(50, 12, 33), ColumnNormalization::ZScore);
  for (auto metric : all_metrics()) {
    const double s = match_score(z, other, metric);
    EXPECT_NEAR(match_score(zm, other, metric), s, tolerance(s) * 10) << to_string(metric);
  }
  // A decreasing map flips the column: not invariant.
  cv::Mat flipped = m.clone();
  flipped.col(0) = m.col(0) * -2.0 + 1.0;
  EXPECT_GT(cv::norm(normalize_columns(flipped, ColumnNormalization::ZScore), z, cv::NORM_INF), 0.5);
}

}  // namespace matching_test
}  // namespace isc
