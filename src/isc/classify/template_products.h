#pragma once
// cv::matchTemplate scores of many same-size pairs at once, from one matrix
// product: for two images of one size the single placement's score under
// every metric is a function of their inner product ⟨I, T⟩, their sums and
// their sums of squares (N values each):
//
//   sqdiff        ΣI² − 2⟨I, T⟩ + ΣT²             (at least 0)
//   ccorr         ⟨I, T⟩
//   ccoeff        ⟨I, T⟩ − ΣI·ΣT / N
//   *_normed      the same over √(ΣI² · ΣT²), for ccoeff the two centred
//                 sums of squares, with matchTemplate's own clamping:
//                 |num| < den gives num / den, |num| < 1.125 den gives ±1,
//                 anything else 0 (sqdiff_normed: 1), and a window whose
//                 centred sum of squares is within rounding of 0 has den 0.
//
// The products of all pairs are one GEMM (Eigen, in double), so one
// TemplateProducts serves all six metrics; scores are rounded to float as
// matchTemplate's are. A test checks every metric against match_score to
// 1e-5 (relative to √(ΣI² ΣT²) for the unnormalized three).
//
// match_score stays the scorer of record: this object serves the runs that
// score a set against a bank pair by pair by the million (kBatchedPairs).

#include <Eigen/Core>
#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

#include "isc/classify/matching.h"

namespace isc {

/// Pairs from which evaluate(), evaluate_leave_one_out() and
/// pairwise_distances() take their template scores from a TemplateProducts
/// instead of one match_score call (some 0.1 ms) per pair and metric:
/// 100 000, some 400
/// queries against the shipped 240-member bank, or a set of 448 against
/// itself. Below it every run scores as it always did, byte for byte;
/// above it the batched scores turn an hour into a minute (BENCHMARKS.md).
constexpr std::size_t kBatchedPairs = 100000;

class TemplateProducts {
 public:
  /// The products of every image with every template: all CV_32FC1 of one
  /// size (InvalidInput otherwise, or for an empty list). Rows of images
  /// are multiplied in fixed blocks spread over `threads` threads (0: one
  /// per core); the result does not depend on the count. Memory: one double
  /// per pair, plus both lists as doubles (one list when both arguments are
  /// the same vector: a set against itself).
  TemplateProducts(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& templates, int threads = 1);

  std::size_t images() const { return static_cast<std::size_t>(dot_.rows()); }
  std::size_t templates() const { return static_cast<std::size_t>(dot_.cols()); }

  /// match_score(images[i], templates[j], metric), to 1e-5: the metric's
  /// worst score for a pair it has no value for (as match_score: a constant
  /// template or image under ccoeff_normed, an all-zero one under
  /// sqdiff_normed or ccorr_normed), and for a score that is not finite.
  double score(std::size_t i, std::size_t j, MatchMetric metric) const;

 private:
  struct Sums {
    double sum = 0.0;      ///< Σ x
    double squares = 0.0;  ///< Σ x²
    bool constant = false;
    bool zero = false;
  };
  Eigen::MatrixXd dot_;  ///< images × templates
  std::vector<Sums> image_sums_, template_sums_;
  double count_ = 0.0;  ///< N, values per image
};

}  // namespace isc
