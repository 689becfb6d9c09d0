#include "isc/geodesic/sampling.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "isc/core/cancel.h"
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
  if (!(options.keep >= 0.0))
    throw InvalidInput("sampling: keep distance " + std::to_string(options.keep) + " is not a non-negative distance");

  // Exact work after each sample. Later fields are asked within smaller
  // horizons, so the latest samples' work is a fair guess of each of the
  // rest's; a window of several smooths one costly field.
  constexpr std::size_t kWindow = 8;
  const std::uint64_t work_before = geodesics.work();
  std::vector<std::uint64_t> work_after;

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
    check_cancelled();  // a solve per sample
    out.vertices.push_back(next);
    taken[static_cast<std::size_t>(next)] = true;
    out.distances.col(j) = geodesics.distances(
        next, j == 0 ? std::numeric_limits<double>::infinity() : std::max(options.keep, out.covering_radius.back()));
    if (options.max_exact_work > 0) {
      const auto finished = static_cast<std::size_t>(j + 1);
      const std::uint64_t done = geodesics.work() - work_before;
      work_after.push_back(done);
      // The mean of the latest kWindow samples' work, for each of the rest.
      const std::uint64_t recent = (done - work_after[finished - std::min(finished, kWindow + 1)]) / kWindow;
      const std::uint64_t projected = done + recent * (static_cast<std::uint64_t>(options.count) - finished);
      if (done > options.max_exact_work || (finished > 2 * kWindow && projected > options.max_exact_work)) {
        char text[240];
        std::snprintf(text, sizeof text,
                      "%d samples would unfold about %.0f million triangles on this mesh (%.1f million for the first "
                      "%zu), past the limit of %.0f million (about a second per million)",
                      options.count, std::max(projected, done) / 1e6, done / 1e6, finished,
                      options.max_exact_work / 1e6);
        throw InvalidInput(std::string("sampling: exact geodesics from ") + text +
                           ": use the heat method (geodesic='heat'), or fewer samples");
      }
    }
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
