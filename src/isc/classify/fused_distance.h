#pragma once
// The fused distance of two shapes: three distances, each divided by the
// local scale of the two shapes in it, summed.
//
//   channels: the matching cost (the minimum total χ² cost of a one-to-one
//             assignment of the two shapes' per-point ISC rows,
//             correspondence.h matching_cost, on the first
//             BankSettings::points farthest-point samples), the Shape-DNA
//             distance and the shell-harmonics distance
//             (global_descriptor.h);
//   scale σ:  of a shape in a channel, its distance to its k-th nearest
//             other shape of the set it is compared with (k = 7), the
//             "local scaling" of Zelnik-Manor and Perona (NIPS 2004);
//   fused:    Σ_c d_c(a, b) / √(σ_c(a) σ_c(b)).
//
// Dividing by the local scales puts the three channels on one footing
// without weights to tune, and evens out shapes that sit in dense or
// sparse parts of a channel (a shape near everything no longer is
// everybody's nearest neighbour). The matching channel sees the parts and
// their heat signatures, point by point, the two global ones the whole:
// together they tell rigid classes apart that the heat signature alone
// confuses. (Until isc-bank-3 the first channel was the template distance,
// 1 − ccoeff_normed of the descriptor images; the matching cost in its
// place takes leave-one-out on the shared SHREC set from 91.7 to 93.8%,
// docs/RESULTS.md.)

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "isc/descriptor/global_descriptor.h"

namespace isc {

constexpr int kFusedChannels = 3;  ///< matching cost, Shape-DNA, shell harmonics
/// The neighbour whose distance is a shape's local scale (Zelnik-Manor and
/// Perona's choice; leave-one-out on the shared set moves by a mesh or two
/// between 5 and 9).
constexpr int kLocalScaleNeighbour = 7;

using ChannelDistances = std::array<double, kFusedChannels>;

/// The three distances of two shapes, given their per-point rows (CV_32FC1,
/// one row per point, the same width; matching_rows of describe_file.h)
/// and their global descriptors.
ChannelDistances channel_distances(const cv::Mat& points_a, const GlobalDescriptor& global_a, const cv::Mat& points_b,
                                   const GlobalDescriptor& global_b);

/// The same with the matching cost already known: the global channels added.
ChannelDistances channel_distances(double matching_cost, const GlobalDescriptor& global_a,
                                   const GlobalDescriptor& global_b);

/// The local scale of a shape in one channel from its distances to the
/// others: the k-th smallest (the largest when there are fewer than k;
/// 0 for none).
double local_scale(std::vector<double> distances, int k = kLocalScaleNeighbour);

/// Every pair of a set of shapes in every channel, and each shape's local
/// scales among the others.
struct FusedSet {
  std::array<Eigen::MatrixXd, kFusedChannels> channels;  ///< n × n each, symmetric, 0 on the diagonal
  std::vector<ChannelDistances> scales;                  ///< per shape: local_scale of its row, itself left out

  /// The fused distance of shapes i and j (fused_distance of their channel
  /// distances and scales).
  double fused(std::size_t i, std::size_t j) const;
};

/// The FusedSet of n shapes: their per-point rows (CV_32FC1, at least one
/// row each, all of one width) and their global descriptors (none empty).
/// Each unordered pair is measured once, the earlier shape first; rows are
/// spread over `threads` threads (0: one per core) and the result does not
/// depend on the count. `progress`, when given, is called after each row
/// with (rows done, n), one call at a time. Throws InvalidInput for no
/// shapes, differing widths or an empty global descriptor.
FusedSet fused_set(const std::vector<cv::Mat>& points, const std::vector<GlobalDescriptor>& globals, int threads = 1,
                   const std::function<void(std::size_t, std::size_t)>& progress = nullptr);

/// Σ_c d_c / √(σ_a,c σ_b,c); a product of scales below 1e-300 (shapes with
/// k exact duplicates) counts as 1e-300, and a channel distance that is not
/// finite makes the sum +inf, so it is never NaN.
double fused_distance(const ChannelDistances& d, const ChannelDistances& scale_a, const ChannelDistances& scale_b);

}  // namespace isc
