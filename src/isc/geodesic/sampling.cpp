#include "isc/geodesic/sampling.h"

#include <algorithm>
#include <string>

#include "isc/core/exceptions.h"

namespace isc {

FarthestPointSamples farthest_point_samples(const GeodesicSolver& geodesics, const FarthestPointOptions& options) {
  const auto n = static_cast<Eigen::Index>(geodesics.num_vertices());
  if (options.count < 1 || options.count > n)
    throw InvalidInput("sampling: sample count " + std::to_string(options.count) + " out of range [1, " +
                       std::to_string(n) + "] (the mesh's vertex count)");
  if (options.start < 0 || options.start >= n)
    throw InvalidInput("sampling: start vertex " + std::to_string(options.start) + " out of range [0, " +
                       std::to_string(n) + ")");

  FarthestPointSamples out;
  out.vertices.reserve(static_cast<std::size_t>(options.count));
  out.covering_radius.reserve(static_cast<std::size_t>(options.count));
  out.distances.resize(n, options.count);

  // nearest[v]: distance from v to the closest sample so far. Each sample's
  // field is computed once, stored, and folded in here, so the loop costs one
  // solve per sample. `taken` keeps samples distinct even if an approximate
  // field were 0 away from its source.
  Eigen::VectorXd nearest;
  std::vector<bool> taken(static_cast<std::size_t>(n), false);
  int next = options.start;
  for (Eigen::Index j = 0; j < options.count; ++j) {
    out.vertices.push_back(next);
    taken[static_cast<std::size_t>(next)] = true;
    out.distances.col(j) = geodesics.distances(next);
    if (j == 0)
      nearest = out.distances.col(0);
    else
      nearest = nearest.cwiseMin(out.distances.col(j));

    // Farthest untaken vertex; strict '>' keeps the lowest index on ties.
    double radius = 0.0;
    int farthest = -1;
    double farthest_distance = -1.0;
    for (Eigen::Index v = 0; v < n; ++v) {
      radius = std::max(radius, nearest[v]);
      if (!taken[static_cast<std::size_t>(v)] && nearest[v] > farthest_distance) {
        farthest_distance = nearest[v];
        farthest = static_cast<int>(v);
      }
    }
    out.covering_radius.push_back(radius);
    next = farthest;
  }
  return out;
}

}  // namespace isc
