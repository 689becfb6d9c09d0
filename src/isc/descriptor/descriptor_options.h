#pragma once
// The parameters of the ISC-HKS descriptor (descriptor.h): operator,
// signatures (HKS times, WKS energies, SI-HKS frequencies), field,
// geodesics, samples, rings, angular bins and row order, with the ranges
// every reader of them enforces.

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "isc/core/enum_table.h"
#include "isc/core/parameter.h"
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

/// A per-vertex signature the fields are made from (the spectral stage).
enum class SignatureKind {
  /// The heat kernel signature (hks.h) at the options' times: time_count()
  /// columns.
  Hks,
  /// The wave kernel signature (wks.h) at `energies` log-energies, the
  /// authors' variance 6.
  Wks,
  /// The scale-invariant HKS (sihks.h) on the paper's τ grid, its
  /// `frequencies` lowest frequencies.
  Sihks,
};
template <>
struct EnumTable<SignatureKind> {
  static constexpr const char* what = "signature";
  static constexpr EnumEntry<SignatureKind> entries[] = {
      {SignatureKind::Hks, "hks", "heat kernel signature at --times"},
      {SignatureKind::Wks, "wks", "wave kernel signature at --energies log-energies"},
      {SignatureKind::Sihks, "sihks", "scale-invariant HKS, its --frequencies lowest frequencies"},
  };
};

/// Parses one signature name or several joined by '+' ("hks", "hks+wks"),
/// each at most once; throws InvalidInput naming the bad part and the
/// choices otherwise.
std::vector<SignatureKind> signatures_from_string(const std::string& spec);

/// How the signatures' columns, each scaled to [0, 1] over the vertices,
/// become the T fields the charts average (T counts every signature).
enum class FieldMode {
  /// One field per signature: its columns averaged (for the HKS alone the
  /// report's field). T = the number of signatures, so hks+wks gives 2.
  Mean,
  /// One field: column `time_index` of the signatures' columns stacked in
  /// their order (the HKS's times are the columns of plain hks). T = 1.
  Single,
  /// Every column of every signature as its own field. T = signature_columns().
  AllTimes,
};
template <>
struct EnumTable<FieldMode> {
  static constexpr const char* what = "field";
  static constexpr EnumEntry<FieldMode> entries[] = {
      {FieldMode::Mean, "mean", "each signature's normalized columns averaged: one field per signature"},
      {FieldMode::Single, "single", "one column, see --time-index"},
      {FieldMode::AllTimes, "all", "every column of every signature as its own field"},
  };
};

/// Ranges DescriptorOptions::validate() enforces, far beyond any useful
/// setting (the report: 500 samples, 3 rings, 4 bins, 300 eigenpairs, 100
/// times), so that a bank or descriptor file cannot ask for a computation
/// that would never end or an allocation that cannot succeed (eigenpairs:
/// kMaxEigenpairs, spectrum.h).
constexpr int kMaxHksTimes = 10000;  ///< log:N and explicit lists (hks_options_from_string)
constexpr int kMaxWksEnergies = 10000;
/// (n − 1) / 2 + 1 for the n = 385 τ samples of the paper's grid (sihks.h):
/// the higher frequencies mirror these.
constexpr int kMaxSihksFrequencies = 193;
constexpr int kMaxSamples = 1000000;
constexpr int kMaxRings = 100;
constexpr int kMaxAngularBins = 360;
/// Relative radii are fractions of √(surface area): a geodesic ring of 100
/// √area needs a tube some 60 000 times longer than wide. Absolute radii are
/// bounded like mesh sizes (mesh_check.h, 1e50).
constexpr double kMaxRelativeRadius = 100.0;
constexpr double kMaxAbsoluteRadius = 1e50;

/// The most cells (samples × columns) a descriptor may have: each costs
/// about 2 µs and 120 bytes from the charts to the written file (measured:
/// 6,000,000 cells, --field all --times log:1000, took 10.6 s and 730 MB),
/// so 60,000,000 (--field all --times log:10000) would take minutes and
/// gigabytes. The default descriptor has 6000 cells, the shipped banks'
/// 60,000.
constexpr long long kMaxDescriptorCells = 2'000'000;

struct DescriptorOptions {
  /// Laplace–Beltrami operator for the HKS (laplacian.h).
  LaplacianKind laplacian = LaplacianKind::IntrinsicCotan;
  /// Eigenpairs for the HKS (Kokkinos et al. use 300); capped at #V − 1.
  int eigenpairs = 300;
  /// The signatures the fields are made from, in this order, their columns
  /// stacked; at least one, each at most once. The default, the HKS alone,
  /// is the report's.
  std::vector<SignatureKind> signature = {SignatureKind::Hks};
  /// Diffusion times and their normalization (hks.h), for SignatureKind::Hks.
  HksOptions hks;
  /// SignatureKind::Wks: N, the log-energies (Aubry et al.: 100).
  int energies = 100;
  /// SignatureKind::Sihks: W, the lowest frequencies kept (Bronstein and
  /// Kokkinos: 6).
  int frequencies = 6;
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
  /// How the rows are ordered (why ColumnSorted: descriptor_options.cpp).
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

  /// Whether `kind` is one of the signatures.
  bool uses(SignatureKind kind) const;

  /// Columns one signature gives: time_count(), energies or frequencies.
  int signature_columns(SignatureKind kind) const;

  /// Columns of all the signatures, stacked (what FieldMode::Single's
  /// time_index counts and AllTimes makes fields of).
  long long signature_columns() const;

  /// T, the fields: the number of signatures (Mean), 1 (Single) or
  /// signature_columns() (AllTimes).
  long long field_count() const;

  /// Columns of the descriptor, R·A·T: rings × angular bins × field_count().
  /// For valid options; a long long, so that no product overflows.
  long long columns() const;

  /// Throws InvalidInput naming the first bad field: every range the
  /// command line enforces (eigenpairs 2..kMaxEigenpairs, 1 to 3 distinct
  /// signatures, 1..kMaxHksTimes positive finite times, energies
  /// 2..kMaxWksEnergies, frequencies 1..kMaxSihksFrequencies, 0 <= time
  /// index < signature_columns() for FieldMode::Single, samples 1..kMaxSamples, 1..kMaxRings radii positive,
  /// finite, increasing and at most kMaxRelativeRadius (kMaxAbsoluteRadius
  /// with absolute_radii), angular bins 1..kMaxAngularBins, quantiles 0 or
  /// 2..samples with the sorted order, samples × columns() at most
  /// kMaxDescriptorCells). Files are held to the same ranges.
  void validate() const;
};

/// One parameter of DescriptorOptions, as for_each_parameter declares it
/// (parameter.h). T is the member's type: int, bool, an enum with an
/// EnumTable, std::vector<double> (the radii), HksOptions or
/// std::vector<SignatureKind>. Its key is the node that holds it in
/// descriptor and bank files ("angular_bins"; HksOptions take three nodes,
/// key + "_preset", "_count", "_times"); one that does not apply
/// (time-index without FieldMode::Single, quantiles 0, the default
/// signature hks, energies without wks) is left out of option_items().
template <typename T>
using DescriptorParameter = Parameter<DescriptorOptions, T>;

/// Calls visit(parameter) for each parameter of DescriptorOptions in order,
/// with a DescriptorParameter<T> of the member's type. The order is that of
/// the command line's options, option_items() and the files' nodes.
template <typename Visit>
void for_each_parameter(Visit&& visit) {
  using O = DescriptorOptions;
  visit(DescriptorParameter<LaplacianKind>{"laplacian", "laplacian", "Laplace-Beltrami operator", &O::laplacian});
  visit(DescriptorParameter<int>{"eigenpairs", "eigenpairs", "Eigenpairs for the HKS (capped at vertices - 1)",
                                 &O::eigenpairs, 2, kMaxEigenpairs, nullptr, "k"});
  visit(DescriptorParameter<std::vector<SignatureKind>>{
      "signature", "signature",
      "Signature the fields are made from; several joined by + (hks+wks) stack their columns in that order",
      &O::signature, 1, 0, [](const O& o) { return o.signature != std::vector<SignatureKind>{SignatureKind::Hks}; },
      nullptr, true});
  visit(DescriptorParameter<HksOptions>{
      "times", "hks", "HKS times: seed, log (100 log-spaced), log:N (N log-spaced), or a list t1,t2,...", &O::hks, 1, 0,
      [](const O& o) { return o.uses(SignatureKind::Hks); }});
  visit(DescriptorParameter<int>{"energies", "wks_energies", "WKS log-energies (with --signature wks)", &O::energies, 2,
                                 kMaxWksEnergies, [](const O& o) { return o.uses(SignatureKind::Wks); }, nullptr,
                                 true});
  visit(DescriptorParameter<int>{"frequencies", "sihks_frequencies",
                                 "SI-HKS frequencies kept, the lowest (with --signature sihks)", &O::frequencies, 1,
                                 kMaxSihksFrequencies, [](const O& o) { return o.uses(SignatureKind::Sihks); }, nullptr,
                                 true});
  visit(DescriptorParameter<FieldMode>{"field", "field", "Field averaged over the bins", &O::field});
  visit(DescriptorParameter<int>{"time-index", "time_index",
                                 "Column used by --field single (0-based, of the signatures' columns stacked)",
                                 &O::time_index, 1, 0, [](const O& o) { return o.field == FieldMode::Single; }});
  visit(DescriptorParameter<GeodesicMethod>{"geodesic", "geodesic", "Geodesic distances", &O::geodesic});
  visit(DescriptorParameter<int>{"samples", "samples_count", "Farthest-point samples (descriptor rows)", &O::samples, 1,
                                 kMaxSamples});
  visit(DescriptorParameter<std::vector<double>>{
      "radii", "radii",
      "Outer radii of the rings, increasing: fractions of sqrt(area), or mesh units with --absolute-radii", &O::radii});
  visit(DescriptorParameter<bool>{"absolute-radii", "absolute_radii",
                                  "Radii are in mesh units (the report used 10,20,30)", &O::absolute_radii});
  visit(DescriptorParameter<int>{"angular-bins", "angular_bins", "Angular bins per ring", &O::angular_bins, 1,
                                 kMaxAngularBins});
  visit(DescriptorParameter<RowOrder>{"order", "row_order", "Row order", &O::order});
  visit(DescriptorParameter<int>{
      "quantiles", "quantiles",
      "With --order sorted: keep this many rows, each column's quantiles at evenly spaced ranks (0: one row per "
      "sample)",
      &O::quantiles, 1, 0, [](const O& o) { return o.quantiles != 0; }});
}

template <>
struct ParameterTable<DescriptorOptions> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_parameter(visit);
  }
};

/// A parameter's value as option_items() spells it, without spaces: the
/// number, "yes"/"no", the enum's name, radii as "0.1,0.2,0.3" (shortest
/// text that reads back as the same double), times as "seed", "log:N" or
/// the list, signatures joined by '+'.
std::string parameter_text(int value);
std::string parameter_text(bool value);
std::string parameter_text(const std::vector<double>& values);
std::string parameter_text(const HksOptions& hks);
std::string parameter_text(const std::vector<SignatureKind>& signatures);
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
std::string parameter_text(E value) {
  return to_string(value);
}

/// Every parameter that applies as (name, value), in for_each_parameter's
/// order and spelling ("laplacian", "times", "angular-bins", ...; values
/// from parameter_text).
std::vector<std::pair<std::string, std::string>> option_items(const DescriptorOptions& options);

/// Every parameter on one line in the command line's spelling
/// ("laplacian=idt eigenpairs=300 times=log:100 field=mean ..."); equal
/// strings mean equal descriptors. Used as a cache key and in messages.
std::string to_string(const DescriptorOptions& options);

/// The parameters in which a and b differ, as "name A vs B, ..."; empty when
/// they describe alike.
std::string option_differences(const DescriptorOptions& a, const DescriptorOptions& b);

}  // namespace isc
