// All-pairs scoring for large banks (issue 16, part 4): a bank of N
// synthetic members (the shipped bank's 50 × 120 descriptors, z-scored, 30
// point rows and global descriptors; 20 classes) built and then evaluated
// against Q queries, as `isc compare-metrics --bank B --test T` does.
// First by template under every metric: the batched path (TemplateProducts,
// the default from kBatchedPairs pairs on) and, on a few queries, the
// pair-by-pair path (one matchTemplate call per pair and metric),
// extrapolated to Q. Then with point sets, by matching and the fused
// distance, whose bank needs every pair of members matched (N²/2
// assignments) and each query every member (N). See BENCHMARKS.md.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "isc/classify/classify.h"
#include "isc/classify/fused_distance.h"
#include "isc/classify/template_bank.h"

namespace {

template <class F>
double seconds(const F& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

constexpr int kRows = 50, kCols = 120, kClasses = 20, kPoints = 30;

/// Item i: its class's pattern plus noise, point rows likewise (non-negative,
/// as ISC rows are), and a global descriptor near its class's.
isc::LabelledDescriptor item(int i, std::uint64_t seed) {
  const int label = i % kClasses;
  cv::Mat m(kRows, kCols, CV_32FC1), noise(kRows, kCols, CV_32FC1);
  cv::RNG(static_cast<std::uint64_t>(label) + 1).fill(m, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::RNG(seed + static_cast<std::uint64_t>(i)).fill(noise, cv::RNG::NORMAL, 0.0, 0.5);
  isc::LabelledDescriptor d{m + noise, label, "synthetic" + std::to_string(i)};
  d.points = cv::abs(m.rowRange(0, kPoints) + noise.rowRange(0, kPoints));
  cv::RNG g(seed * 7 + static_cast<std::uint64_t>(i));
  for (int k = 0; k < 30; ++k) d.global.shape_dna.push_back(static_cast<float>(0.1 * label + g.gaussian(0.5)));
  for (int k = 0; k < 64; ++k) d.global.harmonics.push_back(static_cast<float>(g.uniform(0.0, 0.06)));
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bank_scale_bench: building and evaluating banks of N synthetic members against Q queries"};
  std::vector<int> sizes = {1000, 2000, 5000, 10000}, fused_sizes = {500, 1000, 2000};
  int queries = 1000, threads = 2, sampled = 8;
  app.add_option("--sizes", sizes, "Bank sizes N by template")->delimiter(',')->capture_default_str();
  app.add_option("--fused-sizes", fused_sizes, "Bank sizes N with point sets (matching and fused)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--queries", queries, "Queries Q")->capture_default_str();
  app.add_option("--threads", threads, "Threads")->capture_default_str();
  app.add_option("--sampled", sampled, "Queries timed pair by pair (extrapolated to Q)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  isc::DescriptorOptions options;
  options.hks = isc::hks_options_from_string("log:10");
  options.field = isc::FieldMode::AllTimes;  // 3 rings x 4 bins x 10 fields = 120 columns
  std::vector<std::string> classes;
  for (int c = 0; c < kClasses; ++c) classes.push_back("class" + std::to_string(c));
  std::vector<isc::LabelledDescriptor> test;
  for (int q = 0; q < queries; ++q) test.push_back(item(q, 1u << 20));
  const std::vector<isc::LabelledDescriptor> few(test.begin(), test.begin() + std::min(sampled, queries));

  std::printf("Q = %d queries, %d threads; pair by pair: %d queries timed, extrapolated to Q\n", queries, threads,
              static_cast<int>(few.size()));
  std::printf(
      "By template:\n| N | build (batched) | evaluate, batched | evaluate, pair by pair | ccoeff_normed errors on the "
      "sampled queries, batched / pair by pair |\n|---|---|---|---|---|\n");
  // A bank of n synthetic members built with `settings`, and its build time.
  const auto timed_bank = [&](int n, const isc::BankSettings& settings, isc::TemplateBank& bank) {
    std::vector<isc::LabelledDescriptor> members;
    for (int i = 0; i < n; ++i) members.push_back(item(i, 1));
    return seconds([&] { bank = isc::build_bank(classes, members, options, 2000, settings, threads); });
  };
  const isc::BankSettings templates_only{isc::BankMode::All, isc::ColumnNormalization::ZScore, 0};
  for (int n : sizes) {
    isc::TemplateBank bank;
    const double build = timed_bank(n, templates_only, bank);
    isc::Evaluation batched, sample, sample_batched;
    const double fast = seconds([&] { batched = isc::evaluate(bank, test, threads, 0); });
    const double slow =
        seconds([&] { sample = isc::evaluate(bank, few, threads, std::numeric_limits<std::size_t>::max()); });
    sample_batched = isc::evaluate(bank, few, threads, 0);
    const auto ccoeff_normed = static_cast<std::size_t>(isc::MatchMetric::CCoeffNormed);
    std::printf("| %d | %.1f s | %.1f s | %.0f s | %d / %d |\n", n, build, fast,
                slow * queries / static_cast<double>(few.size()), sample_batched.metrics[ccoeff_normed].errors,
                sample.metrics[ccoeff_normed].errors);
    std::fflush(stdout);
  }
  std::printf(
      "With %d point rows per member (matching and fused; the templates batched):\n| N | build (N^2/2 "
      "matchings) | evaluate (N Q matchings) | per matching, from the build |\n|---|---|---|---|\n",
      kPoints);
  const isc::BankSettings with_points{isc::BankMode::All, isc::ColumnNormalization::ZScore, kPoints};
  for (int n : fused_sizes) {
    isc::TemplateBank bank;
    const double build = timed_bank(n, with_points, bank);
    const double evaluate = seconds([&] { isc::evaluate(bank, test, threads, 0); });
    const double pairs = 0.5 * n * (n - 1.0);
    std::printf("| %d | %.1f s | %.1f s | %.3f ms |\n", n, build, evaluate, 1e3 * build * threads / pairs);
    std::fflush(stdout);
  }
}
