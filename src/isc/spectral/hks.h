#pragma once
// The heat kernel signature (Sun, Ovsjanikov, Guibas 2009):
//   h_t(x) = Σ_i exp(−λ_i t) φ_i(x)²
// from a truncated spectrum (spectrum.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "isc/core/enum_table.h"
#include "isc/spectral/spectrum.h"

namespace isc {

enum class HksPreset {
  /// The report's times t = 100, 200, …, 1000, each column then scaled to
  /// [0, 1] over the vertices. Meant for the graph Laplacians (eigenvalues of
  /// order 1, mesh-independent units); on a cotangent Laplacian of a mesh of
  /// area far from 1 the times are far too long or too short.
  Seed,
  /// Sun et al.: `count` times log-spaced between 4 ln10 / λ_max and
  /// 4 ln10 / λ_2, each column divided by the heat trace Σ_i exp(−λ_i t).
  /// Adapts to the spectrum, so it suits any Laplacian and any mesh scale.
  Log,
  /// Times given by the caller, no normalization.
  Explicit,
};
template <>
struct EnumTable<HksPreset> {
  static constexpr const char* what = "HKS preset";
  static constexpr EnumEntry<HksPreset> entries[] = {
      {HksPreset::Seed, "seed", ""},
      {HksPreset::Log, "log", ""},
      {HksPreset::Explicit, "explicit", ""},
  };
};

struct HksOptions {
  HksPreset preset = HksPreset::Log;  ///< the command line's default too
  /// Log: number of times (Sun et al. use 100).
  int count = 100;
  /// Explicit: the times, each > 0.
  std::vector<double> times;
};

/// Parses "seed", "log", "log:N" (the log preset with N times) or a
/// comma-separated list of positive times
/// ("10,20.5,1e3"); throws InvalidInput otherwise.
HksOptions hks_options_from_string(const std::string& spec);

/// The diffusion times the preset gives for this spectrum (needs λ_2 > 0
/// and k ≥ 2 for Log).
std::vector<double> hks_times(const Spectrum& spectrum, const HksOptions& options);

/// Raw signature, #V by T: column j is h_{times[j]}.
Eigen::MatrixXd heat_kernel_signature(const Spectrum& spectrum, const std::vector<double>& times);

/// The signature with the preset's normalization: Seed scales each column to
/// [0, 1] (a constant column becomes 0), Log divides by the heat trace,
/// Explicit leaves it raw. Never returns NaN: throws SolverError instead.
Eigen::MatrixXd heat_kernel_signature(const Spectrum& spectrum, const HksOptions& options);

/// Each column scaled to [0, 1] over the vertices; a column that does not
/// vary becomes 0 (never 0/0).
Eigen::MatrixXd unit_range_columns(const Eigen::MatrixXd& hks);

/// One value per vertex: each column of `hks` scaled to [0, 1] over the
/// vertices (a constant column becomes 0), then the columns averaged — the
/// report's "normalized HKS averaged over its time set".
Eigen::VectorXd hks_mean_normalized(const Eigen::MatrixXd& hks);

/// The spectrum truncated at the smallest k with exp(−λ_k t_min) < tol: the
/// bound on the signature's truncation error at the shortest time t_min
/// (-k auto). options.k is ignored; the other fields are used. Solves for a growing k, starting from a Weyl's-law
/// estimate (λ_k ≈ 4πk / area for the cotangent operators) or 32, doubling until λ_k is large enough, then cuts the
/// result. Throws InvalidInput if even #V − 1 eigenpairs leave a larger error.
Spectrum spectrum_for_hks(const Laplacian& laplacian, double t_min, SpectrumOptions options, double tol = 1e-6);

/// The smallest k for which the truncation bound exp(−λ_k t_min) < tol, given
/// a longer spectrum; returns spectrum.values.size() if none is that small.
int hks_truncation_k(const Eigen::VectorXd& eigenvalues, double t_min, double tol = 1e-6);

}  // namespace isc
