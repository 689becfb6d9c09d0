#include "isc/correspondence/correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"

namespace isc {

Descriptor point_descriptor(const TriMesh& mesh, DescriptorOptions options, bool every_vertex, int threads) {
  if (options.order == RowOrder::ColumnSorted)
    throw InvalidInput("per-point descriptor: the sorted row order mixes points; use sampling or canonical");
  if (every_vertex) options.samples = static_cast<int>(mesh.V.rows());
  return describe(mesh, options, threads);
}

cv::Mat point_histograms(const cv::Mat& descriptor) {
  if (descriptor.empty() || descriptor.type() != CV_32FC1)
    throw InvalidInput("histograms: expected a non-empty CV_32FC1 descriptor");
  if (!cv::checkRange(descriptor)) throw InvalidInput("histograms: the descriptor has a non-finite entry");
  cv::Mat out(descriptor.rows, descriptor.cols, CV_64FC1);
  for (int r = 0; r < descriptor.rows; ++r) {
    const float* in = descriptor.ptr<float>(r);
    double* h = out.ptr<double>(r);
    double sum = 0.0;
    for (int c = 0; c < descriptor.cols; ++c) sum += h[c] = std::max(0.0, static_cast<double>(in[c]));
    if (sum > 0.0)
      for (int c = 0; c < descriptor.cols; ++c) h[c] /= sum;
  }
  return out;
}

double chi2_cost(const double* g, const double* h, int k) {
  double total = 0.0;
  for (int i = 0; i < k; ++i) {
    const double s = g[i] + h[i];
    if (s != 0.0) {
      const double d = g[i] - h[i];
      total += d * d / s;
    }
  }
  return 0.5 * total;
}

namespace {

void check_descriptors(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.type() != CV_32FC1 || b.type() != CV_32FC1)
    throw InvalidInput("matching: expected two non-empty CV_32FC1 descriptors");
  if (a.cols != b.cols)
    throw InvalidInput("matching: descriptors of " + std::to_string(a.cols) + " and " + std::to_string(b.cols) +
                       " columns (described with different parameters?)");
}

}  // namespace

CostMatrix chi2_costs(const cv::Mat& ha, const cv::Mat& hb, int threads) {
  if (ha.type() != CV_64FC1 || hb.type() != CV_64FC1 || ha.cols != hb.cols)
    throw InvalidInput("chi2 costs: expected two CV_64FC1 histogram matrices with the same columns");
  CostMatrix costs(ha.rows, hb.rows);
  // B bin by bin (bin k of every row of B together), so that one row of A
  // is compared with every row of B at once: the rows of B are the vector
  // lanes, and each pair's sum still runs over the bins in order, as
  // chi2_cost sums, to the same bits. The division runs on every lane,
  // by 1 where g + h = 0, and that lane's term is then multiplied by 0.
  const int bins = ha.cols, nb = hb.rows;
  std::vector<double> by_bin(static_cast<std::size_t>(bins) * static_cast<std::size_t>(nb));
  for (int j = 0; j < nb; ++j) {
    const double* h = hb.ptr<double>(j);
    for (int k = 0; k < bins; ++k) by_bin[static_cast<std::size_t>(k) * nb + static_cast<std::size_t>(j)] = h[k];
  }
  run_threads(
      threads,
      [&](int first, int step) {
        std::vector<double> sum(static_cast<std::size_t>(nb));
        for (int i = first; i < ha.rows; i += step) {
          check_cancelled();
          const double* g = ha.ptr<double>(i);
          std::fill(sum.begin(), sum.end(), 0.0);
          for (int k = 0; k < bins; ++k) {
            const double gk = g[k];
            const double* __restrict h = by_bin.data() + static_cast<std::size_t>(k) * nb;
            double* __restrict out = sum.data();
            for (int j = 0; j < nb; ++j) {
              const double s = gk + h[j], d = gk - h[j];
              const auto empty = static_cast<double>(s == 0.0);  // 1 for two empty bins, without a branch
              out[j] += d * d / (s + empty) * (1.0 - empty);
            }
          }
          for (int j = 0; j < nb; ++j) costs(i, j) = 0.5 * sum[static_cast<std::size_t>(j)];
        }
      },
      static_cast<std::size_t>(ha.rows));
  return costs;
}

PointMatching match_points(const cv::Mat& a, const cv::Mat& b, int threads) {
  check_descriptors(a, b);
  const bool flip = a.rows > b.rows;
  const cv::Mat ha = point_histograms(flip ? b : a), hb = point_histograms(flip ? a : b);
  const CostMatrix costs = chi2_costs(ha, hb, threads);
  const Assignment assignment = min_cost_assignment(costs);
  PointMatching result;
  result.matches.reserve(assignment.column.size());
  for (int i = 0; i < static_cast<int>(assignment.column.size()); ++i) {
    const int j = assignment.column[static_cast<std::size_t>(i)];
    PointMatch m;
    m.a = flip ? j : i;
    m.b = flip ? i : j;
    m.cost = costs(i, j);
    result.matches.push_back(m);
  }
  result.total_cost = assignment.cost;
  std::sort(result.matches.begin(), result.matches.end(), [](const PointMatch& x, const PointMatch& y) {
    if (x.cost != y.cost) return x.cost < y.cost;
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return result;
}

double matching_cost(const cv::Mat& a, const cv::Mat& b, int threads) {
  check_descriptors(a, b);
  return histogram_matching_cost(point_histograms(a), point_histograms(b), threads);
}

double histogram_matching_cost(const cv::Mat& ha, const cv::Mat& hb, int threads) {
  // The smaller side's rows are assigned, as match_points assigns them.
  const bool flip = ha.rows > hb.rows;
  return min_cost_assignment(chi2_costs(flip ? hb : ha, flip ? ha : hb, threads)).cost;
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
