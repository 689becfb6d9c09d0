#include "isc/spectral/hks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "isc/core/exceptions.h"

namespace isc {

HksOptions hks_options_from_string(const std::string& spec) {
  HksOptions options;
  if (spec == "seed" || spec == "log") {
    options.preset = from_string<HksPreset>(spec);
    return options;
  }
  if (spec.rfind("log:", 0) == 0) {
    // "log:N": the log preset with N times.
    const char* first = spec.data() + 4;
    const char* last = spec.data() + spec.size();
    int count = 0;
    const auto [ptr, ec] = std::from_chars(first, last, count);
    if (first == last || ec != std::errc() || ptr != last || count < 1 || count > 10000)
      throw InvalidInput("bad HKS times '" + spec + "' (log:N needs a count N between 1 and 10000)");
    options.preset = HksPreset::Log;
    options.count = count;
    return options;
  }
  options.preset = HksPreset::Explicit;
  std::stringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    double t = 0.0;
    const char* first = item.data();
    const char* last = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(first, last, t);
    if (item.empty() || ec != std::errc() || ptr != last || !(t > 0.0) || !std::isfinite(t))
      throw InvalidInput("bad HKS times '" + spec +
                         "' (expected seed, log, log:N, or a comma-separated list of positive numbers)");
    options.times.push_back(t);
  }
  if (options.times.empty())
    throw InvalidInput("bad HKS times '" + spec + "' (expected seed, log, log:N, or a list of positive numbers)");
  return options;
}

std::vector<double> hks_times(const Spectrum& spectrum, const HksOptions& options) {
  switch (options.preset) {
    case HksPreset::Seed: {
      std::vector<double> times;
      for (int i = 1; i <= 10; ++i) times.push_back(100.0 * i);
      return times;
    }
    case HksPreset::Explicit:
      if (options.times.empty()) throw InvalidInput("hks: explicit preset with no times");
      for (double t : options.times)
        if (!(t > 0.0) || !std::isfinite(t)) throw InvalidInput("hks: times must be positive and finite");
      return options.times;
    case HksPreset::Log: {
      const auto& lambda = spectrum.values;
      if (lambda.size() < 2 || !(lambda[1] > 0.0))
        throw InvalidInput("hks: the log preset needs at least 2 eigenvalues with λ_2 > 0");
      if (options.count < 1) throw InvalidInput("hks: the log preset needs count >= 1");
      const double t_min = 4.0 * std::log(10.0) / lambda[lambda.size() - 1];
      const double t_max = 4.0 * std::log(10.0) / lambda[1];
      std::vector<double> times(static_cast<std::size_t>(options.count));
      const double lo = std::log(t_min), hi = std::log(t_max);
      for (int i = 0; i < options.count; ++i)
        times[static_cast<std::size_t>(i)] =
            options.count == 1 ? t_min : std::exp(lo + (hi - lo) * i / (options.count - 1));
      return times;
    }
  }
  throw InvalidInput("hks: unknown preset");
}

Eigen::MatrixXd heat_kernel_signature(const Spectrum& spectrum, const std::vector<double>& times) {
  const Eigen::Index k = spectrum.values.size();
  if (k == 0 || spectrum.vectors.cols() != k) throw InvalidInput("hks: empty or inconsistent spectrum");
  const Eigen::MatrixXd phi2 = spectrum.vectors.array().square().matrix();  // #V by k
  // Eigenvalues at round-off level below zero are treated as zero so that
  // exp(−λt) cannot exceed 1 at long times.
  const Eigen::ArrayXd lambda = spectrum.values.array().max(0.0);
  Eigen::MatrixXd weights(k, static_cast<Eigen::Index>(times.size()));
  for (std::size_t j = 0; j < times.size(); ++j)
    weights.col(static_cast<Eigen::Index>(j)) = (-lambda * times[j]).exp().matrix();
  return phi2 * weights;
}

namespace {
void scale_columns_to_unit_range(Eigen::MatrixXd& h) {
  for (Eigen::Index j = 0; j < h.cols(); ++j) {
    const double lo = h.col(j).minCoeff(), hi = h.col(j).maxCoeff();
    // A column that does not vary (all heat has diffused away) carries no
    // information: it becomes 0 rather than 0/0.
    if (hi - lo > 1e-12 * std::max(std::abs(hi), 1e-300))
      h.col(j) = (h.col(j).array() - lo) / (hi - lo);
    else
      h.col(j).setZero();
  }
}
}  // namespace

Eigen::MatrixXd unit_range_columns(const Eigen::MatrixXd& hks) {
  Eigen::MatrixXd h = hks;
  scale_columns_to_unit_range(h);
  return h;
}

Eigen::VectorXd hks_mean_normalized(const Eigen::MatrixXd& hks) {
  if (hks.cols() == 0) throw InvalidInput("hks: signature has no columns");
  Eigen::MatrixXd h = hks;
  scale_columns_to_unit_range(h);
  return h.rowwise().mean();
}

Eigen::MatrixXd heat_kernel_signature(const Spectrum& spectrum, const HksOptions& options) {
  const std::vector<double> times = hks_times(spectrum, options);
  Eigen::MatrixXd h = heat_kernel_signature(spectrum, times);
  if (options.preset == HksPreset::Seed) {
    scale_columns_to_unit_range(h);
  } else if (options.preset == HksPreset::Log) {
    const Eigen::ArrayXd lambda = spectrum.values.array().max(0.0);
    for (Eigen::Index j = 0; j < h.cols(); ++j) {
      const double trace = (-lambda * times[static_cast<std::size_t>(j)]).exp().sum();
      h.col(j) /= trace;
    }
  }
  if (!h.allFinite()) throw SolverError("hks: signature has NaN or infinite values");
  return h;
}

Spectrum spectrum_for_hks(const Laplacian& laplacian, double t_min, SpectrumOptions options, double tol) {
  if (!(t_min > 0.0) || !(tol > 0.0 && tol < 1.0))
    throw InvalidInput("hks: automatic k needs t_min > 0 and 0 < tol < 1");
  const int n = static_cast<int>(laplacian.W.rows());
  const double lambda_needed = -std::log(tol) / t_min;
  const bool cotan = laplacian.kind == LaplacianKind::Cotan || laplacian.kind == LaplacianKind::IntrinsicCotan;
  // First guess: Weyl's law for the cotangent operators; for the graph ones,
  // whose eigenvalues have no such scale, a small start that doubles.
  int k = 32;
  if (cotan) k = static_cast<int>(std::ceil(1.2 * lambda_needed * laplacian.M.sum() / (4.0 * M_PI))) + 8;
  k = std::clamp(k, std::min(16, n - 1), n - 1);
  for (;;) {
    options.k = k;
    Spectrum s = spectrum(laplacian, options);
    const double last = s.values[s.values.size() - 1];
    if (last > lambda_needed) {
      const int keep = hks_truncation_k(s.values, t_min, tol);
      s.values.conservativeResize(keep);
      s.vectors.conservativeResize(Eigen::NoChange, keep);
      return s;
    }
    if (k >= n - 1) {
      std::ostringstream msg;
      msg << "hks: automatic k: even all " << k
          << " eigenpairs leave a truncation error exp(-lambda_k t) = " << std::exp(-last * t_min)
          << " at t = " << t_min << " (above " << tol << "); use longer times or set eigenpairs=N";
      throw InvalidInput(msg.str());
    }
    k = std::min(2 * k, n - 1);
  }
}

int hks_truncation_k(const Eigen::VectorXd& eigenvalues, double t_min, double tol) {
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i)
    if (std::exp(-std::max(eigenvalues[i], 0.0) * t_min) < tol) return static_cast<int>(i + 1);
  return static_cast<int>(eigenvalues.size());
}

}  // namespace isc
