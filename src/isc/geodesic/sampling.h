#pragma once
// Geodesic farthest-point sampling: evenly spread sample vertices, each with
// its distance field (kept for the charts built around the samples).

#include <Eigen/Core>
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
};

struct FarthestPointSamples {
  /// Sample vertices in sampling order: vertices[0] = start, each next one
  /// the vertex farthest from all earlier ones (ties: lowest index).
  std::vector<int> vertices;
  /// #V by count: column j is the geodesic distance field from vertices[j].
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
/// InvalidInput for count < 1, count > #V or a start out of range.
FarthestPointSamples farthest_point_samples(const GeodesicSolver& geodesics, const FarthestPointOptions& options);

}  // namespace isc
