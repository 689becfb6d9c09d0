#pragma once
// The parameters of the ISC-HKS descriptor (descriptor.h): operator, HKS
// times, field, geodesics, samples, rings, angular bins and row order, with
// the ranges every reader of them enforces.

#include <string>
#include <utility>
#include <vector>

#include "isc/core/enum_table.h"
#include "isc/geodesic/geodesic.h"
#include "isc/spectral/hks.h"
#include "isc/spectral/laplacian.h"

namespace isc {

enum class RowOrder {
  /// Farthest-point sampling order (the report's). Depends on the start.
  Sampling,
  /// Rows sorted by the field value at their sample vertex, largest first
  /// (ties: sampling order): intrinsic, so comparable across shapes.
  Canonical,
  /// Each column sorted on its own, ascending: a quantile function per bin,
  /// free of any row order.
  ColumnSorted,
};
template <>
struct EnumTable<RowOrder> {
  static constexpr const char* what = "row order";
  static constexpr EnumEntry<RowOrder> entries[] = {
      {RowOrder::Sampling, "sampling", "farthest-point order"},
      {RowOrder::Canonical, "canonical", "rows sorted by the field at the sample"},
      {RowOrder::ColumnSorted, "sorted", "each column sorted on its own"},
  };
};

enum class FieldMode {
  /// One field: every HKS column scaled to [0, 1], then averaged over the
  /// times (the report's). T = 1.
  Mean,
  /// One field: the HKS column `time_index`, scaled to [0, 1]. T = 1.
  Single,
  /// Every HKS time as its own field, each scaled to [0, 1]. T = #times.
  AllTimes,
};
template <>
struct EnumTable<FieldMode> {
  static constexpr const char* what = "field";
  static constexpr EnumEntry<FieldMode> entries[] = {
      {FieldMode::Mean, "mean", "normalized HKS averaged over the times"},
      {FieldMode::Single, "single", "one time, see --time-index"},
      {FieldMode::AllTimes, "all", "every time as its own columns"},
  };
};

/// Ranges DescriptorOptions::validate() enforces, far beyond any useful
/// setting (the report: 500 samples, 3 rings, 4 bins, 300 eigenpairs, 100
/// times), so that a bank or descriptor file cannot ask for a computation
/// that would never end or an allocation that cannot succeed.
constexpr int kMaxEigenpairs = 100000;
constexpr int kMaxHksTimes = 10000;  ///< log:N and explicit lists (hks_options_from_string)
constexpr int kMaxSamples = 1000000;
constexpr int kMaxRings = 100;
constexpr int kMaxAngularBins = 360;
/// Relative radii are fractions of √(surface area): a geodesic ring of 100
/// √area needs a tube some 60 000 times longer than wide. Absolute radii are
/// bounded like mesh sizes (mesh_check.h, 1e50).
constexpr double kMaxRelativeRadius = 100.0;
constexpr double kMaxAbsoluteRadius = 1e50;

struct DescriptorOptions {
  /// Laplace–Beltrami operator for the HKS (laplacian.h).
  LaplacianKind laplacian = LaplacianKind::IntrinsicCotan;
  /// Eigenpairs for the HKS (Kokkinos et al. use 300); capped at #V − 1.
  int eigenpairs = 300;
  /// Diffusion times and their normalization (hks.h).
  HksOptions hks = hks_options_from_string("log");
  FieldMode field = FieldMode::Mean;
  int time_index = 0;  ///< for FieldMode::Single, 0-based
  GeodesicMethod geodesic = GeodesicMethod::Heat;
  /// Farthest-point samples, one row each (the report: 500).
  int samples = 500;
  /// Outer radii of the R rings, increasing. Fractions of √(surface area)
  /// unless absolute_radii, then mesh units (the report: 10, 20, 30).
  std::vector<double> radii = {0.1, 0.2, 0.3};
  bool absolute_radii = false;
  /// A, angular bins per ring (the report: 4).
  int angular_bins = 4;
  /// ColumnSorted by default: on resampled TOSCA poses (12 meshes, 6
  /// classes) it made every mesh's nearest neighbour one of its own class
  /// under TM_CCOEFF_NORMED, against 11 of 12 for Canonical.
  RowOrder order = RowOrder::ColumnSorted;
  /// ColumnSorted only: keep this many rows, each column's quantile function
  /// read (linearly interpolated) at evenly spaced ranks from the smallest to
  /// the largest value; 0 keeps one row per sample. A shorter matrix for
  /// template banks with many templates (2 ≤ quantiles ≤ samples).
  int quantiles = 0;

  /// Rows of the descriptor: quantiles if set, else samples.
  int rows() const { return quantiles != 0 ? quantiles : samples; }

  /// HKS times the options give: 10 (seed), hks.count (log) or the explicit
  /// list's length.
  int time_count() const;

  /// Columns of the descriptor, R·A·T: rings × angular bins × fields (T = 1
  /// for FieldMode Mean and Single, time_count() for AllTimes). For valid
  /// options; a long long, so that no product overflows.
  long long columns() const;

  /// Throws InvalidInput naming the first bad field: every range the
  /// command line enforces (eigenpairs 2..kMaxEigenpairs, 1..kMaxHksTimes
  /// positive finite times, 0 <= time index < time_count() for
  /// FieldMode::Single, samples 1..kMaxSamples, 1..kMaxRings radii positive,
  /// finite, increasing and at most kMaxRelativeRadius (kMaxAbsoluteRadius
  /// with absolute_radii), angular bins 1..kMaxAngularBins, quantiles 0 or
  /// 2..samples with the sorted order). Files are held to the same ranges.
  void validate() const;
};

/// Every parameter as (name, value), names as the command line spells its
/// options ("laplacian", "times", "angular-bins", ...), values without spaces.
std::vector<std::pair<std::string, std::string>> option_items(const DescriptorOptions& options);

/// Every parameter on one line in the command line's spelling
/// ("laplacian=idt eigenpairs=300 times=log:100 field=mean ..."); equal
/// strings mean equal descriptors. Used as a cache key and in messages.
std::string to_string(const DescriptorOptions& options);

/// The parameters in which a and b differ, as "name A vs B, ..."; empty when
/// they describe alike.
std::string option_differences(const DescriptorOptions& a, const DescriptorOptions& b);

}  // namespace isc
