#include "isc/descriptor/point_cost.h"

#include <algorithm>
#include <string>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"

namespace isc {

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

}  // namespace isc
