#pragma once
// The χ² point cost between two shapes' per-point descriptors (the report's
// equation 1): each point's descriptor row read as a histogram, the
// shape-context χ² cost between every pair of points, and the minimum total
// cost of a one-to-one assignment (assignment.h), a dissimilarity of the two
// shapes. Shared by classification and correspondence.

#include <opencv2/core.hpp>
#include <vector>

#include "isc/descriptor/assignment.h"

namespace isc {

/// Each row of a CV_32FC1 descriptor as a histogram, as equation 1 needs:
/// negative entries are set to 0 (ISC-HKS entries are |DFT| magnitudes and
/// never negative), then the row is divided by its sum, so that it sums to 1.
/// An all-zero row stays all zero (it has no mass to spread). Returns CV_64FC1
/// of the same size. Throws InvalidInput for an empty, non-CV_32FC1 or
/// non-finite matrix.
cv::Mat point_histograms(const cv::Mat& descriptor);

/// The χ² cost of two histograms of k bins: ½ Σ_k (g_k − h_k)² / (g_k + h_k),
/// terms with g_k + h_k = 0 skipped (they are 0/0: two empty bins agree).
/// For non-negative histograms summing to 1 it lies in [0, 1]: 0 exactly when
/// g = h, 1 exactly when no bin has mass in both.
double chi2_cost(const double* g, const double* h, int k);

/// The n_a by n_b matrix C_ij = chi2_cost(row i of a, row j of b) of two
/// CV_64FC1 histogram matrices with the same number of columns (from
/// point_histograms). Rows are filled on `threads` threads (0: one per
/// core); the result does not depend on the count. Throws InvalidInput for
/// mismatched or non-CV_64FC1 inputs.
CostMatrix chi2_costs(const cv::Mat& histograms_a, const cv::Mat& histograms_b, int threads = 1);

struct PointMatch {
  int a = 0;          ///< row of descriptor A (a point of A)
  int b = 0;          ///< row of descriptor B (its partner)
  double cost = 0.0;  ///< C_ab, the χ² cost of the pair
};

struct PointMatching {
  /// min(n_a, n_b) one-to-one pairs, cheapest first (ties: lower a, then lower b).
  std::vector<PointMatch> matches;
  /// Σ of the pairs' costs: the minimum total χ² cost of a one-to-one
  /// assignment between the two point sets.
  double total_cost = 0.0;
};

/// Matches the rows of two per-point descriptors (CV_32FC1, same number of
/// columns): point_histograms, chi2_costs, min_cost_assignment. When A has
/// more rows than B, B's rows are assigned to A's (every row of B is
/// matched); otherwise every row of A is. Deterministic. Throws InvalidInput
/// for mismatched, empty or non-finite descriptors.
PointMatching match_points(const cv::Mat& descriptor_a, const cv::Mat& descriptor_b, int threads = 1);

/// The minimum total χ² cost of a one-to-one assignment between the rows of
/// two per-point descriptors: match_points(a, b).total_cost, a dissimilarity
/// of two shapes (lower: more alike). Symmetric in a and b up to rounding.
double matching_cost(const cv::Mat& descriptor_a, const cv::Mat& descriptor_b, int threads = 1);

/// matching_cost from the two descriptors' point_histograms (CV_64FC1, the
/// same columns), to the same bits: for comparing each of many shapes with
/// many others, each shape's histograms computed once. Throws InvalidInput
/// for mismatched or non-CV_64FC1 inputs.
double histogram_matching_cost(const cv::Mat& histograms_a, const cv::Mat& histograms_b, int threads = 1);

}  // namespace isc
