// Minimum-cost assignment of n × n χ² costs (the `isc match` step after the
// descriptors), median wall time over --repeat runs. See BENCHMARKS.md.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "isc/correspondence/assignment.h"
#include "isc/correspondence/correspondence.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class F>
double seconds(const F& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"assignment_bench: min-cost assignment of n x n costs"};
  int n = 500, repeat = 7, cols = 12;
  app.add_option("-n", n, "Points on each side")->capture_default_str();
  app.add_option("--cols", cols, "Histogram bins (descriptor columns)")->capture_default_str();
  app.add_option("--repeat", repeat, "Runs; the median is reported")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  // Random histograms (a fixed seed) standing in for two shapes' ISC-HKS rows.
  cv::Mat a(n, cols, CV_32FC1), b(n, cols, CV_32FC1);
  cv::RNG rng(1);
  rng.fill(a, cv::RNG::UNIFORM, 0.0, 1.0);
  rng.fill(b, cv::RNG::UNIFORM, 0.0, 1.0);
  const cv::Mat ha = isc::point_histograms(a), hb = isc::point_histograms(b);
  isc::CostMatrix chi2;
  std::vector<double> t_costs, t_assign, t_uniform;
  double total = 0.0;
  // Uniform random costs in [0, 1): the usual benchmark of assignment solvers.
  isc::CostMatrix uniform(n, n);
  std::mt19937 gen(2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) uniform(i, j) = static_cast<double>(gen()) / 4294967296.0;
  for (int r = 0; r < repeat; ++r) {
    t_costs.push_back(seconds([&] { chi2 = isc::chi2_costs(ha, hb, 1); }));
    t_assign.push_back(seconds([&] { total = isc::min_cost_assignment(chi2).cost; }));
    t_uniform.push_back(seconds([&] { isc::min_cost_assignment(uniform); }));
  }
  std::printf("chi2 costs %d x %d x %d: median %.4f s\n", n, n, cols, median(t_costs));
  std::printf("assignment of chi2 costs %d x %d: median %.4f s (total cost %.6f)\n", n, n, median(t_assign), total);
  std::printf("assignment of uniform costs %d x %d: median %.4f s\n", n, n, median(t_uniform));
  return 0;
}
