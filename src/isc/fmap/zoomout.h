#pragma once
// From a functional map to a pointwise map and back, and ZoomOut (Melzi,
// Ren, Rodolà, Sharma, Wonka, Ovsjanikov 2019): spectral upsampling that
// alternates the two while the basis grows, refining a small map from
// probes into a precise one.

#include <Eigen/Core>
#include <vector>

#include "isc/fmap/spectral_shape.h"

namespace isc {

/// A pointwise map from the vertices of A to those of B.
struct PointMap {
  std::vector<int> target;       ///< #V_A entries: the vertex of B that vertex i of A maps to
  std::vector<double> distance;  ///< #V_A entries: the spectral-embedding distance of each pair (lower: surer)
};

/// The pointwise map of the k_A by k_B functional map C (functions on B to
/// functions on A): vertex i of A goes to the vertex j of B whose embedding
/// Φ_B(j, :k_B) Cᵀ is nearest to Φ_A(i, :k_A) (Euclidean, searched in
/// single precision; ties: the lower j), with that distance in double
/// precision. Computed in fixed blocks of A's rows, on `threads` threads (0: one
/// per core); the result does not depend on the count. Throws InvalidInput
/// when C is larger than a basis.
PointMap pointwise_map(const Eigen::MatrixXd& C, const SpectralShape& a, const SpectralShape& b, int threads = 1);

/// The k by k functional map of a pointwise map: C = Φ_Aᵀ diag(mass_A)
/// Φ_B(target, :) over the first k basis functions. Throws InvalidInput for
/// a map that does not fit the shapes or k out of range.
Eigen::MatrixXd functional_map_of(const std::vector<int>& target, const SpectralShape& a, const SpectralShape& b,
                                  int k);

struct ZoomOutOptions {
  /// The last basis size; at most each shape's number of eigenpairs. The
  /// authors go to 100–200; 120 suits 2000-vertex shapes.
  int to = 120;
  /// Basis functions added per step (the authors: 1). Each step costs one
  /// nearest-neighbour search, so larger steps are faster, a little less
  /// precise.
  int step = 5;
};

struct ZoomOutResult {
  Eigen::MatrixXd map;  ///< the last functional map, options.to square
  PointMap points;      ///< its pointwise map
};

/// Refines the square functional map `initial` (size k₀): while k < to,
/// take its pointwise map and the functional map of that at k + step
/// (capped at `to`); then the pointwise map of the last. With k₀ ≥ to the
/// initial map's own pointwise map is returned. Deterministic at any thread
/// count. Throws InvalidInput for bad options or sizes.
ZoomOutResult zoomout(const Eigen::MatrixXd& initial, const SpectralShape& a, const SpectralShape& b,
                      const ZoomOutOptions& options = {}, int threads = 1);

}  // namespace isc
