#include "isc/fmap/zoomout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"

namespace isc {

namespace {

/// Rows of A searched together: one matrix product of this many rows by all
/// of B's. Fixed, so that the products (and their rounding) do not depend
/// on the thread count.
constexpr Eigen::Index kBlockRows = 256;

}  // namespace

PointMap pointwise_map(const Eigen::MatrixXd& C, const SpectralShape& a, const SpectralShape& b, int threads) {
  const Eigen::Index ka = C.rows(), kb = C.cols();
  if (ka < 1 || kb < 1 || ka > a.basis.cols() || kb > b.basis.cols())
    throw InvalidInput("pointwise map: a " + std::to_string(ka) + " by " + std::to_string(kb) +
                       " functional map for bases of " + std::to_string(a.basis.cols()) + " and " +
                       std::to_string(b.basis.cols()));
  const Eigen::Index na = a.basis.rows(), nb = b.basis.rows();
  // B's vertices embedded in A's coordinates, one column per vertex.
  const Eigen::MatrixXd embedded = C * b.basis.leftCols(kb).transpose();  // ka by nb
  // The search runs in single precision (twice the speed of the products,
  // which are nearly all of ZoomOut's time); the distance of the pair found
  // is then computed in double.
  const Eigen::MatrixXf embedded_f = embedded.cast<float>();
  const Eigen::RowVectorXf squared = embedded_f.colwise().squaredNorm();
  PointMap map;
  map.target.assign(static_cast<std::size_t>(na), 0);
  map.distance.assign(static_cast<std::size_t>(na), 0.0);
  const Eigen::Index blocks = (na + kBlockRows - 1) / kBlockRows;
  run_threads(
      threads,
      [&](int t, int T) {
        for (Eigen::Index block = t; block < blocks; block += T) {
          check_cancelled();
          const Eigen::Index first = block * kBlockRows, rows = std::min(kBlockRows, na - first);
          const Eigen::MatrixXf queries = a.basis.block(first, 0, rows, ka).cast<float>();
          // |q − e|² = |q|² + |e|² − 2 q·e; the argmin needs the last two.
          const Eigen::MatrixXf score = queries * embedded_f;  // rows by nb
          for (Eigen::Index r = 0; r < rows; ++r) {
            float best = std::numeric_limits<float>::infinity();
            Eigen::Index which = 0;
            for (Eigen::Index j = 0; j < nb; ++j) {
              const float d = squared[j] - 2.0f * score(r, j);
              if (d < best) {
                best = d;
                which = j;
              }
            }
            const auto i = static_cast<std::size_t>(first + r);
            map.target[i] = static_cast<int>(which);
            map.distance[i] = (a.basis.row(first + r).head(ka) - embedded.col(which).transpose()).norm();
          }
        }
      },
      static_cast<std::size_t>(blocks));
  return map;
}

Eigen::MatrixXd functional_map_of(const std::vector<int>& target, const SpectralShape& a, const SpectralShape& b,
                                  int k) {
  if (static_cast<Eigen::Index>(target.size()) != a.basis.rows())
    throw InvalidInput("functional map of a pointwise map: " + std::to_string(target.size()) +
                       " targets for a shape of " + std::to_string(a.basis.rows()) + " vertices");
  if (k < 1 || k > a.basis.cols() || k > b.basis.cols())
    throw InvalidInput("functional map of a pointwise map: basis size " + std::to_string(k) + " out of range");
  Eigen::MatrixXd pulled(a.basis.rows(), k);  // Φ_B(target, :k)
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] < 0 || target[i] >= b.basis.rows())
      throw InvalidInput("functional map of a pointwise map: target " + std::to_string(target[i]) + " out of range");
    pulled.row(static_cast<Eigen::Index>(i)) = b.basis.row(target[i]).head(k);
  }
  return a.basis.leftCols(k).transpose() * a.mass.asDiagonal() * pulled;
}

ZoomOutResult zoomout(const Eigen::MatrixXd& initial, const SpectralShape& a, const SpectralShape& b,
                      const ZoomOutOptions& options, int threads) {
  if (options.step < 1) throw InvalidInput("zoomout: the step must be at least 1");
  if (options.to < 1 || options.to > a.basis.cols() || options.to > b.basis.cols())
    throw InvalidInput("zoomout: basis size " + std::to_string(options.to) + " out of range (the shapes have " +
                       std::to_string(a.basis.cols()) + " and " + std::to_string(b.basis.cols()) + " basis functions)");
  if (initial.rows() != initial.cols() || initial.rows() < 1)
    throw InvalidInput("zoomout: the initial functional map must be square");
  ZoomOutResult result;
  result.map = initial;
  auto k = static_cast<int>(initial.rows());
  while (k < options.to) {
    check_cancelled();
    const PointMap points = pointwise_map(result.map, a, b, threads);
    k = std::min(options.to, k + options.step);
    result.map = functional_map_of(points.target, a, b, k);
  }
  result.points = pointwise_map(result.map, a, b, threads);
  return result;
}

}  // namespace isc
