#pragma once
// Point-to-point correspondence between two shapes from their per-point
// ISC-HKS descriptors (the report's "more complete and exact way"): the
// per-point descriptor of a mesh, matched by the χ² point cost and a
// minimum-cost one-to-one assignment (descriptor/point_cost.h), and the
// standard geodesic-error curve against known true correspondences.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "isc/core/mesh.h"
#include "isc/descriptor/descriptor.h"
#include "isc/descriptor/point_cost.h"
#include "isc/geodesic/geodesic.h"

namespace isc {

/// The per-point descriptor of a mesh: describe() with the rows kept per
/// point. With `every_vertex` one row per vertex (samples = #V, the whole
/// mesh in farthest-point order), else options.samples rows. Row r belongs
/// to vertex samples[r] of `mesh`. Throws InvalidInput for the column-sorted
/// row order (it mixes rows of different points), and what describe() throws.
Descriptor point_descriptor(const TriMesh& mesh, DescriptorOptions options, bool every_vertex = false, int threads = 1);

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
