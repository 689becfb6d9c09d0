#pragma once
// Comparing two descriptor images with OpenCV's template matching: the six
// cv::matchTemplate metrics and the per-column normalization applied to both
// images before they are compared.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "isc/core/enum_table.h"

namespace isc {

/// cv::TemplateMatchModes under OpenCV's names. The report compares five:
/// sqdiff, sqdiff_normed, ccorr, ccoeff_normed, ccorr_normed (not ccoeff).
enum class MatchMetric { SqDiff, SqDiffNormed, CCorr, CCorrNormed, CCoeff, CCoeffNormed };
template <>
struct EnumTable<MatchMetric> {
  static constexpr const char* what = "metric";
  static constexpr EnumEntry<MatchMetric> entries[] = {
      {MatchMetric::SqDiff, "sqdiff", ""}, {MatchMetric::SqDiffNormed, "sqdiff_normed", ""},
      {MatchMetric::CCorr, "ccorr", ""},   {MatchMetric::CCorrNormed, "ccorr_normed", ""},
      {MatchMetric::CCoeff, "ccoeff", ""}, {MatchMetric::CCoeffNormed, "ccoeff_normed", ""},
  };
};

/// All six, in OpenCV's order (TM_SQDIFF = 0 … TM_CCOEFF_NORMED = 5).
const std::vector<MatchMetric>& all_metrics();
/// True for sqdiff and sqdiff_normed: a lower score is a better match.
bool lower_is_better(MatchMetric metric);
/// The score no match can be worse than: +inf for sqdiff*, −inf otherwise.
double worst_score(MatchMetric metric);
/// True when `a` is a strictly better score than `b` under the metric.
bool better_score(MatchMetric metric, double a, double b);

/// cv::matchTemplate of `templ` over `image` (both CV_32FC1, the template no
/// larger than the image in either direction), and the best score over all
/// placements; for images of the same size that is the single score. A
/// placement a normed metric has no value for (a constant template or window
/// under ccoeff_normed, an all-zero one under sqdiff_normed or ccorr_normed,
/// or a score that is not finite) scores the worst possible value (+inf for
/// sqdiff*, −inf otherwise), so it never wins. Throws InvalidInput for empty, non-float or oversized inputs.
double match_score(const cv::Mat& image, const cv::Mat& templ, MatchMetric metric);

/// What is done to each descriptor column before matching.
enum class ColumnNormalization {
  /// Compared as computed.
  None,
  /// Each column shifted to mean 0 and scaled to standard deviation 1 over
  /// the rows (a constant column becomes 0): every bin weighs alike, whatever
  /// the magnitude of its harmonic.
  ZScore,
};
template <>
struct EnumTable<ColumnNormalization> {
  static constexpr const char* what = "column normalization";
  static constexpr EnumEntry<ColumnNormalization> entries[] = {
      {ColumnNormalization::None, "none", ""},
      {ColumnNormalization::ZScore, "zscore", "mean 0, deviation 1"},
  };
};

/// The descriptor with the normalization applied (a new CV_32FC1 matrix).
cv::Mat normalize_columns(const cv::Mat& descriptor, ColumnNormalization normalization);

}  // namespace isc
