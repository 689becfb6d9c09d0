#pragma once
// Point-to-point correspondence between two shapes from their per-point
// ISC-HKS descriptors (the report's "more complete and exact way"): each
// point's descriptor row read as a histogram, the shape-context χ² cost
// between every pair of points (the report's equation 1), a minimum-cost
// one-to-one assignment (assignment.h), and the standard geodesic-error
// curve against known true correspondences.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/correspondence/assignment.h"
#include "isc/descriptor/descriptor.h"
#include "isc/geodesic/geodesic.h"

namespace isc {

/// The per-point descriptor of a mesh: describe() with the rows kept per
/// point. With `every_vertex` one row per vertex (samples = #V, the whole
/// mesh in farthest-point order), else options.samples rows. Row r belongs
/// to vertex samples[r] of `mesh`. Throws InvalidInput for the column-sorted
/// row order (it mixes rows of different points), and what describe() throws.
Descriptor point_descriptor(const TriMesh& mesh, DescriptorOptions options, bool every_vertex = false, int threads = 1);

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

/// For each row of `from` (#from by 3 positions) the index of the nearest
/// row of `to` (Euclidean; ties: lowest index). Used to carry vertices of a
/// resampled mesh back to the input mesh's ids and back. Throws InvalidInput
/// when `to` is empty.
std::vector<int> nearest_vertices(const Vertices& from, const Vertices& to);

/// Geodesic errors of matches on one mesh B: for each i, the geodesic
/// distance on B from `matched[i]` to `truth[i]` (both vertices of B),
/// divided by √area(B). One distance solve per distinct matched vertex.
/// Throws InvalidInput for sizes that differ or vertices out of range.
std::vector<double> geodesic_errors(const TriMesh& b, const GeodesicSolver& geodesics_b,
                                    const std::vector<int>& matched, const std::vector<int>& truth);

/// The standard cumulative geodesic-error curve (Kim et al. 2011):
/// fraction[k] = share of errors <= thresholds[k].
struct ErrorCurve {
  std::vector<double> thresholds;  ///< errors as fractions of √area, increasing
  std::vector<double> fraction;    ///< in [0, 1], non-decreasing
  /// Mean of `fraction` over the thresholds (the normalized area under the
  /// curve; 1: every match exact).
  double mean_fraction = 0.0;
  double mean_error = 0.0;  ///< mean of the errors themselves
  std::size_t count = 0;    ///< number of errors
};

/// 0, 0.01, …, 0.25: the range the curve is usually drawn over (26 values,
/// each exactly k/100).
std::vector<double> default_error_thresholds();

/// The curve of `errors` (non-negative) at `thresholds` (increasing). Throws
/// InvalidInput for no errors, a negative or non-finite error, or thresholds
/// that are empty or not increasing.
ErrorCurve error_curve(const std::vector<double>& errors,
                       const std::vector<double>& thresholds = default_error_thresholds());

/// A random permutation of 0..n−1 from `seed` (Fisher–Yates on
/// std::mt19937_64, whose output the C++ standard fixes): the same on every
/// platform. The chance level of a matching is its curve with the partners
/// shuffled by it.
std::vector<int> seeded_permutation(int n, unsigned long long seed);

}  // namespace isc
