#include "isc/classify/fused_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/point_cost.h"

namespace isc {

ChannelDistances channel_distances(const cv::Mat& points_a, const GlobalDescriptor& global_a, const cv::Mat& points_b,
                                   const GlobalDescriptor& global_b) {
  return channel_distances(matching_cost(points_a, points_b), global_a, global_b);
}

ChannelDistances channel_distances(double matching, const GlobalDescriptor& global_a,
                                   const GlobalDescriptor& global_b) {
  return {matching, shape_dna_distance(global_a, global_b), harmonics_distance(global_a, global_b)};
}

double local_scale(std::vector<double> distances, int k) {
  if (distances.empty()) return 0.0;
  const auto at = static_cast<std::size_t>(std::clamp<long long>(k, 1, static_cast<long long>(distances.size())) - 1);
  std::nth_element(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(at), distances.end());
  return distances[at];
}

FusedSet fused_set(const std::vector<cv::Mat>& points, const std::vector<GlobalDescriptor>& globals, int threads,
                   const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n = points.size();
  if (n == 0) throw InvalidInput("fused distance: no shapes");
  if (globals.size() != n) throw InvalidInput("fused distance: a global descriptor per shape is needed");
  for (std::size_t i = 0; i < n; ++i) {
    if (points[i].empty() || points[i].type() != CV_32FC1 || points[i].cols != points[0].cols)
      throw InvalidInput("fused distance: shape " + std::to_string(i) + "'s per-point rows differ in width or type");
    if (!globals[i].complete())
      throw InvalidInput("fused distance: shape " + std::to_string(i) + " has no global descriptor");
  }
  std::vector<cv::Mat> histograms;  // each shape's once, for its n − 1 matchings
  histograms.reserve(n);
  for (const auto& p : points) histograms.push_back(point_histograms(p));
  FusedSet set;
  for (auto& c : set.channels) c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  std::mutex lock;  // serializes progress calls
  std::size_t done = 0;
  parallel_for(n, threads, [&](std::size_t i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const ChannelDistances d =
          channel_distances(histogram_matching_cost(histograms[i], histograms[j]), globals[i], globals[j]);
      for (std::size_t c = 0; c < d.size(); ++c)
        set.channels[c](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = d[c];
    }
    if (!progress) return;
    std::lock_guard<std::mutex> guard(lock);
    progress(++done, n);
  });
  for (auto& c : set.channels)
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      for (Eigen::Index j = 0; j < i; ++j) c(i, j) = c(j, i);
  set.scales.resize(n);
  std::vector<double> row;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < set.channels.size(); ++c) {
      row.clear();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) row.push_back(set.channels[c](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
      set.scales[i][c] = local_scale(row);
    }
  return set;
}

double FusedSet::fused(std::size_t i, std::size_t j) const {
  ChannelDistances d{};
  for (std::size_t c = 0; c < d.size(); ++c)
    d[c] = channels[c](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return fused_distance(d, scales[i], scales[j]);
}

double fused_distance(const ChannelDistances& d, const ChannelDistances& scale_a, const ChannelDistances& scale_b) {
  double sum = 0.0;
  for (int c = 0; c < kFusedChannels; ++c) {
    const auto i = static_cast<std::size_t>(c);
    if (!std::isfinite(d[i])) return std::numeric_limits<double>::infinity();
    sum += d[i] / std::sqrt(std::max(scale_a[i] * scale_b[i], 1e-300));
  }
  return sum;
}

}  // namespace isc
