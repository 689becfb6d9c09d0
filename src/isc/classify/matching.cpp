#include "isc/classify/matching.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "isc/core/exceptions.h"

namespace isc {

const std::vector<MatchMetric>& all_metrics() {
  static const std::vector<MatchMetric> metrics = enum_values<MatchMetric>();
  return metrics;
}

bool lower_is_better(MatchMetric metric) {
  return metric == MatchMetric::SqDiff || metric == MatchMetric::SqDiffNormed;
}

double worst_score(MatchMetric metric) {
  return lower_is_better(metric) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
}

bool better_score(MatchMetric metric, double a, double b) { return lower_is_better(metric) ? a < b : a > b; }

namespace {

int opencv_method(MatchMetric metric) {
  switch (metric) {
    case MatchMetric::SqDiff:
      return cv::TM_SQDIFF;
    case MatchMetric::SqDiffNormed:
      return cv::TM_SQDIFF_NORMED;
    case MatchMetric::CCorr:
      return cv::TM_CCORR;
    case MatchMetric::CCorrNormed:
      return cv::TM_CCORR_NORMED;
    case MatchMetric::CCoeff:
      return cv::TM_CCOEFF;
    case MatchMetric::CCoeffNormed:
      return cv::TM_CCOEFF_NORMED;
  }
  throw InvalidInput("unknown metric");
}

/// True when a normed metric has no value for this block: a constant one
/// under ccoeff_normed, an all-zero one under sqdiff_normed and ccorr_normed.
/// OpenCV returns a number regardless (1 everywhere for a constant template
/// under TM_CCOEFF_NORMED, 0 or 1 otherwise), never NaN.
bool degenerate(const cv::Mat& block, MatchMetric metric) {
  switch (metric) {
    case MatchMetric::CCoeffNormed: {
      double lo = 0.0, hi = 0.0;
      cv::minMaxLoc(block, &lo, &hi);
      return lo == hi;
    }
    case MatchMetric::SqDiffNormed:
    case MatchMetric::CCorrNormed:
      return cv::countNonZero(block) == 0;
    default:
      return false;
  }
}

}  // namespace

double match_score(const cv::Mat& image, const cv::Mat& templ, MatchMetric metric) {
  if (image.empty() || templ.empty()) throw InvalidInput("match: empty descriptor");
  if (image.type() != CV_32FC1 || templ.type() != CV_32FC1) throw InvalidInput("match: descriptors must be CV_32FC1");
  if (templ.rows > image.rows || templ.cols > image.cols)
    throw InvalidInput("match: the template (" + std::to_string(templ.rows) + "x" + std::to_string(templ.cols) +
                       ") is larger than the descriptor (" + std::to_string(image.rows) + "x" +
                       std::to_string(image.cols) + ")");
  const double worst = worst_score(metric);
  if (degenerate(templ, metric)) return worst;
  cv::Mat result;
  cv::matchTemplate(image, templ, result, opencv_method(metric));
  double best = worst;
  for (int r = 0; r < result.rows; ++r)
    for (int c = 0; c < result.cols; ++c) {
      const double s = result.at<float>(r, c);
      if (std::isfinite(s) && better_score(metric, s, best) &&
          !degenerate(image(cv::Rect(c, r, templ.cols, templ.rows)), metric))
        best = s;
    }
  return best;
}

cv::Mat normalize_columns(const cv::Mat& descriptor, ColumnNormalization normalization) {
  if (descriptor.type() != CV_32FC1) throw InvalidInput("normalize: descriptors must be CV_32FC1");
  cv::Mat out = descriptor.clone();
  if (normalization == ColumnNormalization::None || out.rows == 0) return out;
  for (int c = 0; c < out.cols; ++c) {
    // Two passes in double: the same bytes on every run.
    double mean = 0.0;
    for (int r = 0; r < out.rows; ++r) mean += out.at<float>(r, c);
    mean /= out.rows;
    double var = 0.0;
    for (int r = 0; r < out.rows; ++r) {
      const double d = out.at<float>(r, c) - mean;
      var += d * d;
    }
    const double sd = std::sqrt(var / out.rows);
    // A column that does not vary (relative to its size) carries nothing.
    const bool flat = !(sd > 1e-6 * std::max(1.0, std::abs(mean)));
    for (int r = 0; r < out.rows; ++r)
      out.at<float>(r, c) = flat ? 0.0f : static_cast<float>((out.at<float>(r, c) - mean) / sd);
  }
  return out;
}

}  // namespace isc
