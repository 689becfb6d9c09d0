#include "isc/correspondence/correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"

namespace isc {

Descriptor point_descriptor(const TriMesh& mesh, DescriptorOptions options, bool every_vertex, int threads) {
  if (options.order == RowOrder::ColumnSorted)
    throw InvalidInput("per-point descriptor: the sorted row order mixes points; use sampling or canonical");
  if (every_vertex) options.samples = static_cast<int>(mesh.V.rows());
  return describe(mesh, options, threads);
}

std::vector<int> nearest_vertices(const Vertices& from, const Vertices& to) {
  if (to.rows() == 0) throw InvalidInput("nearest vertices: no vertices to search");
  std::vector<int> out(static_cast<std::size_t>(from.rows()));
  for (Eigen::Index i = 0; i < from.rows(); ++i) {
    if (i % 256 == 0) check_cancelled();  // every 256 searches of all of `to`
    const Eigen::RowVector3d p = from.row(i);
    Eigen::Index best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < to.rows(); ++j) {
      const double d = (to.row(j) - p).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = j;
      }
    }
    out[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return out;
}

std::vector<double> geodesic_errors(const TriMesh& b, const GeodesicSolver& geodesics_b,
                                    const std::vector<int>& matched, const std::vector<int>& truth) {
  if (matched.size() != truth.size())
    throw InvalidInput("geodesic errors: " + std::to_string(matched.size()) + " matches but " +
                       std::to_string(truth.size()) + " true partners");
  const auto n = static_cast<int>(b.V.rows());
  if (geodesics_b.num_vertices() != static_cast<std::size_t>(n))
    throw InvalidInput("geodesic errors: the solver is not of this mesh");
  for (std::size_t i = 0; i < matched.size(); ++i)
    if (matched[i] < 0 || matched[i] >= n || truth[i] < 0 || truth[i] >= n)
      throw InvalidInput("geodesic errors: match " + std::to_string(i) + " names a vertex out of range");
  const double scale = std::sqrt(surface_area(b));
  if (!(scale > 0.0)) throw InvalidInput("geodesic errors: the mesh has no area");
  // Group the matches by source, so each distance field is solved once.
  std::map<int, std::vector<std::size_t>> by_source;
  for (std::size_t i = 0; i < matched.size(); ++i) by_source[matched[i]].push_back(i);
  std::vector<double> errors(matched.size());
  for (const auto& [source, members] : by_source) {
    const Eigen::VectorXd d = geodesics_b.distances(source);
    for (std::size_t i : members) errors[i] = d[truth[i]] / scale;
  }
  return errors;
}

std::vector<double> default_error_thresholds() {
  std::vector<double> t;
  for (int k = 0; k <= 25; ++k) t.push_back(k / 100.0);
  return t;
}

ErrorCurve error_curve(const std::vector<double>& errors, const std::vector<double>& thresholds) {
  if (errors.empty()) throw InvalidInput("error curve: no errors");
  if (thresholds.empty()) throw InvalidInput("error curve: no thresholds");
  for (std::size_t k = 0; k < thresholds.size(); ++k)
    if (!std::isfinite(thresholds[k]) || (k > 0 && !(thresholds[k] > thresholds[k - 1])))
      throw InvalidInput("error curve: thresholds must be finite and increasing");
  std::vector<double> sorted = errors;
  for (double e : sorted)
    if (!(e >= 0.0) || !std::isfinite(e)) throw InvalidInput("error curve: errors must be finite and >= 0");
  std::sort(sorted.begin(), sorted.end());
  ErrorCurve curve;
  curve.thresholds = thresholds;
  curve.count = errors.size();
  double sum = 0.0;
  for (double e : sorted) sum += e;
  curve.mean_error = sum / static_cast<double>(sorted.size());
  for (double t : thresholds) {
    const auto within = std::upper_bound(sorted.begin(), sorted.end(), t) - sorted.begin();
    curve.fraction.push_back(static_cast<double>(within) / static_cast<double>(sorted.size()));
  }
  double total = 0.0;
  for (double f : curve.fraction) total += f;
  curve.mean_fraction = total / static_cast<double>(curve.fraction.size());
  return curve;
}

std::vector<int> seeded_permutation(int n, unsigned long long seed) {
  if (n < 0) throw InvalidInput("permutation: negative size");
  std::vector<int> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = i;
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) {
    const auto j = static_cast<int>(rng() % static_cast<unsigned long long>(i + 1));
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]);
  }
  return p;
}

}  // namespace isc
