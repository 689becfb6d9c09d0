#include "isc/descriptor/descriptor_options.h"

#include <charconv>
#include <cmath>

#include "isc/core/exceptions.h"

namespace isc {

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

long long DescriptorOptions::columns() const {
  const long long fields = field == FieldMode::AllTimes ? time_count() : 1;
  return static_cast<long long>(radii.size()) * angular_bins * fields;
}

void DescriptorOptions::validate() const {
  const auto range = [](const char* what, long long value, long long lo, long long hi) {
    if (value < lo || value > hi)
      throw InvalidInput(std::string("descriptor: ") + what + " must be between " + std::to_string(lo) + " and " +
                         std::to_string(hi) + ", not " + std::to_string(value));
  };
  range("eigenpairs", eigenpairs, 2, kMaxEigenpairs);
  switch (hks.preset) {
    case HksPreset::Seed:
      break;
    case HksPreset::Log:
      range("the number of HKS times (log:N)", hks.count, 1, kMaxHksTimes);
      break;
    case HksPreset::Explicit:
      range("the number of HKS times", static_cast<long long>(hks.times.size()), 1, kMaxHksTimes);
      for (double t : hks.times)
        if (!(t > 0.0) || !std::isfinite(t)) throw InvalidInput("descriptor: HKS times must be positive and finite");
      break;
  }
  range("samples", samples, 1, kMaxSamples);
  range("angular bins", angular_bins, 1, kMaxAngularBins);
  range("the number of radii", static_cast<long long>(radii.size()), 1, kMaxRings);
  const double largest = absolute_radii ? kMaxAbsoluteRadius : kMaxRelativeRadius;
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!(radii[i] > 0.0) || !(radii[i] <= largest) || (i > 0 && !(radii[i] > radii[i - 1])))
      throw InvalidInput(std::string("descriptor: radii must be positive, increasing and at most ") +
                         (absolute_radii ? "1e50 (absolute)" : "100 (fractions of sqrt(area))"));
  if (field == FieldMode::Single && (time_index < 0 || time_index >= time_count()))
    throw InvalidInput("descriptor: time index " + std::to_string(time_index) + " out of range (" +
                       std::to_string(time_count()) + " times)");
  if (quantiles != 0 && order != RowOrder::ColumnSorted)
    throw InvalidInput("descriptor: quantiles go with the column-sorted row order");
  if (quantiles != 0 && (quantiles < 2 || quantiles > samples))
    throw InvalidInput("descriptor: quantiles must be between 2 and the number of samples (" + std::to_string(samples) +
                       "), or 0");
}

namespace {

std::string join_numbers(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Shortest text that reads back as the same double.
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
    out += (i ? "," : "") + std::string(buffer, result.ptr);
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> option_items(const DescriptorOptions& o) {
  std::string times;
  switch (o.hks.preset) {
    case HksPreset::Seed:
      times = "seed";
      break;
    case HksPreset::Log:
      times = "log:" + std::to_string(o.hks.count);
      break;
    case HksPreset::Explicit:
      times = join_numbers(o.hks.times);
      break;
  }
  std::vector<std::pair<std::string, std::string>> items = {
      {"laplacian", to_string(o.laplacian)},
      {"eigenpairs", std::to_string(o.eigenpairs)},
      {"times", times},
      {"field", to_string(o.field)},
  };
  if (o.field == FieldMode::Single) items.emplace_back("time-index", std::to_string(o.time_index));
  items.emplace_back("geodesic", to_string(o.geodesic));
  items.emplace_back("samples", std::to_string(o.samples));
  items.emplace_back("radii", join_numbers(o.radii));
  items.emplace_back("absolute-radii", o.absolute_radii ? "yes" : "no");
  items.emplace_back("angular-bins", std::to_string(o.angular_bins));
  items.emplace_back("order", to_string(o.order));
  if (o.quantiles != 0) items.emplace_back("quantiles", std::to_string(o.quantiles));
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
