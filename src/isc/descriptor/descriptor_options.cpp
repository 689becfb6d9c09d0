#include "isc/descriptor/descriptor_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>

#include "isc/core/exceptions.h"

namespace isc {

// The default row order, ColumnSorted: on resampled TOSCA poses (12 meshes,
// 6 classes) it made every mesh's nearest neighbour one of its own class
// under TM_CCOEFF_NORMED, against 11 of 12 for Canonical.

int DescriptorOptions::time_count() const {
  switch (hks.preset) {
    case HksPreset::Seed:
      return 10;
    case HksPreset::Log:
      return hks.count;
    case HksPreset::Explicit:
      return static_cast<int>(hks.times.size());
  }
  return 0;
}

bool DescriptorOptions::uses(SignatureKind kind) const {
  return std::find(signature.begin(), signature.end(), kind) != signature.end();
}

int DescriptorOptions::signature_columns(SignatureKind kind) const {
  switch (kind) {
    case SignatureKind::Hks:
      return time_count();
    case SignatureKind::Wks:
      return energies;
    case SignatureKind::Sihks:
      return frequencies;
  }
  return 0;
}

long long DescriptorOptions::signature_columns() const {
  long long total = 0;
  for (SignatureKind kind : signature) total += signature_columns(kind);
  return total;
}

long long DescriptorOptions::field_count() const {
  switch (field) {
    case FieldMode::Mean:
      return static_cast<long long>(signature.size());
    case FieldMode::Single:
      return 1;
    case FieldMode::AllTimes:
      return signature_columns();
  }
  return 0;
}

long long DescriptorOptions::columns() const {
  return static_cast<long long>(radii.size()) * angular_bins * field_count();
}

std::vector<SignatureKind> signatures_from_string(const std::string& spec) {
  std::vector<SignatureKind> kinds;
  std::size_t start = 0;
  for (;;) {
    const std::size_t plus = spec.find('+', start);
    const std::string part = spec.substr(start, plus == std::string::npos ? std::string::npos : plus - start);
    const SignatureKind kind = from_string<SignatureKind>(part);  // "unknown signature 'x' (expected ...)"
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
      throw InvalidInput("signature '" + spec + "' names " + part + " twice");
    kinds.push_back(kind);
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  return kinds;
}

namespace {

void check_range(const std::string& what, long long value, long long lo, long long hi) {
  if (value < lo || value > hi)
    throw InvalidInput("descriptor: " + what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                       ", not " + std::to_string(value));
}

/// The checks of one parameter on its own (validate() adds those between
/// parameters).
template <typename T>
void check_parameter(const DescriptorParameter<T>& p, const DescriptorOptions& o) {
  if constexpr (std::is_same_v<T, int>) {
    if (p.min <= p.max) {
      std::string what = p.name;
      std::replace(what.begin(), what.end(), '-', ' ');
      check_range(what, o.*p.member, p.min, p.max);
    }
  }
}

void check_parameter(const DescriptorParameter<HksOptions>& p, const DescriptorOptions& o) {
  const HksOptions& hks = o.*p.member;
  switch (hks.preset) {
    case HksPreset::Seed:
      break;
    case HksPreset::Log:
      check_range("the number of HKS times (log:N)", hks.count, 1, kMaxHksTimes);
      break;
    case HksPreset::Explicit:
      check_range("the number of HKS times", static_cast<long long>(hks.times.size()), 1, kMaxHksTimes);
      for (double t : hks.times)
        if (!(t > 0.0) || !std::isfinite(t)) throw InvalidInput("descriptor: HKS times must be positive and finite");
      break;
  }
}

void check_parameter(const DescriptorParameter<std::vector<SignatureKind>>& p, const DescriptorOptions& o) {
  const std::vector<SignatureKind>& kinds = o.*p.member;
  const std::size_t known = enum_values<SignatureKind>().size();
  check_range("the number of signatures", static_cast<long long>(kinds.size()), 1, static_cast<long long>(known));
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    if (to_string(kinds[i]) == "?") throw InvalidInput("descriptor: unknown signature");
    if (std::find(kinds.begin(), kinds.begin() + static_cast<std::ptrdiff_t>(i), kinds[i]) !=
        kinds.begin() + static_cast<std::ptrdiff_t>(i))
      throw InvalidInput("descriptor: signature " + parameter_text(kinds) + " names " + to_string(kinds[i]) + " twice");
  }
}

void check_parameter(const DescriptorParameter<std::vector<double>>& p, const DescriptorOptions& o) {
  const std::vector<double>& radii = o.*p.member;
  check_range("the number of radii", static_cast<long long>(radii.size()), 1, kMaxRings);
  const double largest = o.absolute_radii ? kMaxAbsoluteRadius : kMaxRelativeRadius;
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!(radii[i] > 0.0) || !(radii[i] <= largest) || (i > 0 && !(radii[i] > radii[i - 1])))
      throw InvalidInput(std::string("descriptor: radii must be positive, increasing and at most ") +
                         (o.absolute_radii ? "1e50 (absolute)" : "100 (fractions of sqrt(area))"));
}

}  // namespace

void DescriptorOptions::validate() const {
  for_each_parameter([this](const auto& p) { check_parameter(p, *this); });
  if (field == FieldMode::Single && (time_index < 0 || time_index >= signature_columns()))
    throw InvalidInput(
        "descriptor: time index " + std::to_string(time_index) + " out of range (" +
        std::to_string(signature_columns()) +
        (signature == std::vector<SignatureKind>{SignatureKind::Hks} ? " times)" : " signature columns)"));
  if (const long long cells = samples * columns(); cells > kMaxDescriptorCells)
    throw InvalidInput("descriptor: " + std::to_string(samples) + " samples x " + std::to_string(columns()) +
                       " columns (rings x angular bins x " + std::to_string(field_count()) + " fields) are " +
                       std::to_string(cells) + " cells, more than the " + std::to_string(kMaxDescriptorCells) +
                       " a descriptor may have (minutes and gigabytes beyond): use --field mean or single, fewer "
                       "times, rings, angular bins or samples");
  if (quantiles != 0 && order != RowOrder::ColumnSorted)
    throw InvalidInput("descriptor: quantiles go with the column-sorted row order");
  if (quantiles != 0 && (quantiles < 2 || quantiles > samples))
    throw InvalidInput("descriptor: quantiles must be between 2 and the number of samples (" + std::to_string(samples) +
                       "), or 0");
}

std::string parameter_text(int value) { return std::to_string(value); }

std::string parameter_text(bool value) { return value ? "yes" : "no"; }

std::string parameter_text(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Shortest text that reads back as the same double.
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
    out += (i ? "," : "") + std::string(buffer, result.ptr);
  }
  return out;
}

std::string parameter_text(const HksOptions& hks) {
  switch (hks.preset) {
    case HksPreset::Seed:
      return "seed";
    case HksPreset::Log:
      return "log:" + std::to_string(hks.count);
    case HksPreset::Explicit:
      return parameter_text(hks.times);
  }
  return "?";
}

std::string parameter_text(const std::vector<SignatureKind>& signatures) {
  std::string out;
  for (std::size_t i = 0; i < signatures.size(); ++i) out += (i ? "+" : "") + to_string(signatures[i]);
  return out;
}

std::vector<std::pair<std::string, std::string>> option_items(const DescriptorOptions& o) {
  std::vector<std::pair<std::string, std::string>> items;
  for_each_parameter([&](const auto& p) {
    if (p.applies == nullptr || p.applies(o)) items.emplace_back(p.name, parameter_text(o.*p.member));
  });
  return items;
}

std::string to_string(const DescriptorOptions& options) {
  std::string out;
  for (const auto& [name, value] : option_items(options)) out += (out.empty() ? "" : " ") + name + "=" + value;
  return out;
}

std::string option_differences(const DescriptorOptions& a, const DescriptorOptions& b) {
  auto ia = option_items(a), ib = option_items(b);
  std::string out;
  for (const auto& [name, value] : ia) {
    std::string other = "(unset)";
    for (const auto& [n2, v2] : ib)
      if (n2 == name) other = v2;
    if (other != value) out += (out.empty() ? "" : ", ") + name + " " + value + " vs " + other;
  }
  for (const auto& [name, value] : ib) {
    bool found = false;
    for (const auto& item : ia) found = found || item.first == name;
    if (!found) out += (out.empty() ? "" : ", ") + name + " (unset) vs " + value;
  }
  return out;
}

}  // namespace isc
