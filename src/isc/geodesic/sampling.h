#pragma once
// Geodesic farthest-point sampling: evenly spread sample vertices, each with
// its distance field (kept for the charts built around the samples).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "isc/geodesic/geodesic.h"

namespace isc {

struct FarthestPointOptions {
  /// Number of samples (the report uses 500). At most #V.
  int count = 500;
  /// First sample's vertex. Must be a valid vertex index; the caller picks it
  /// by an intrinsic rule (e.g. the vertex with the largest HKS) so that the
  /// samples do not depend on vertex numbering.
  int start = 0;
  /// Distance (mesh units) up to which each stored field must be whole;
  /// +infinity (the default): whole fields. With a finite `keep`, sample j's
  /// field is asked for within max(keep, the covering radius of samples
  /// 0..j−1) (GeodesicSolver::distances with a horizon), which is all the
  /// sampling itself reads: only nearer vertices can have that sample as
  /// their nearest. The samples and covering radii are those of whole
  /// fields; farther entries of `distances` may be +infinity. Only the
  /// exact method makes use of it (heat fields are always whole).
  double keep = std::numeric_limits<double>::infinity();
  /// The most exact-geodesic work (GeodesicSolver::work) the sampling may
  /// take; 0: no limit. The work so far is held to it, and once 16 samples
  /// are done, so is the work so far plus, for each of the rest, the mean of
  /// the latest 8 samples' (later fields are asked within smaller
  /// horizons), so that a mesh too costly for exact geodesics is refused
  /// within seconds rather than after minutes.
  std::uint64_t max_exact_work = kMaxExactWork;
};

struct FarthestPointSamples {
  /// Sample vertices in sampling order: vertices[0] = start, each next one
  /// the vertex farthest from all earlier ones (ties: lowest index).
  std::vector<int> vertices;
  /// #V by count: column j is the geodesic distance field from vertices[j]
  /// (see FarthestPointOptions::keep).
  Eigen::MatrixXd distances;
  /// count entries; covering_radius[j]: the largest distance of any vertex to
  /// its nearest of samples 0..j (non-increasing). For j < count - 1 this is
  /// the distance of sample j+1 to its nearest earlier sample; the last is the
  /// covering radius of the whole sample set (0 when count == #V).
  std::vector<double> covering_radius;
};

/// One distance solve per sample: each sample's field is stored and folded
/// into a running nearest-sample distance, whose argmax (ties: lowest index,
/// never an earlier sample) is the next sample. Deterministic. Throws
/// InvalidInput for count < 1, count > #V, a start out of range, a
/// negative or NaN keep, or exact geodesics that would take more than
/// max_exact_work (the message says how much and what to do instead).
FarthestPointSamples farthest_point_samples(const GeodesicSolver& geodesics, const FarthestPointOptions& options);

}  // namespace isc
