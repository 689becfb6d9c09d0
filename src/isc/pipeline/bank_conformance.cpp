#include "isc/pipeline/bank_conformance.h"

#include <algorithm>

namespace isc {

namespace {

std::string differences_text(const std::vector<ParameterDifference>& differences) {
  std::string text;
  for (const ParameterDifference& d : differences)
    text += (text.empty() ? "" : ", ") + d.name + " " + d.wanted + " (bank: " + d.bank + ")";
  return text;
}

}  // namespace

BankConformanceError::BankConformanceError(std::vector<ParameterDifference> found)
    : ParameterError("the bank's templates were described with other parameters: " + differences_text(found)),
      differences(std::move(found)) {}

BankConformanceError::BankConformanceError(std::size_t wanted, std::size_t bank)
    : ParameterError("the bank's meshes were resampled to " + std::to_string(bank) + " vertices, not " +
                     std::to_string(wanted)),
      vertices(wanted),
      bank_vertices(bank) {}

bool is_given(const std::vector<std::string>& given, const std::string& name) {
  return std::find(given.begin(), given.end(), name) != given.end();
}

void conform_to_bank(const TemplateBank& bank, const std::vector<std::string>& given,
                     const DescriptorOptions& descriptor, IntakeOptions& intake) {
  const auto have = option_items(bank.options), want = option_items(descriptor);
  std::vector<ParameterDifference> differences;
  for_each_parameter([&](const auto& p) {
    if (!is_given(given, p.name)) return;
    std::string a, b;
    for (const auto& [n, v] : have)
      if (n == p.name) a = v;
    for (const auto& [n, v] : want)
      if (n == p.name) b = v;
    // A parameter left out of the bank's items has its default there (a bank
    // of the HKS alone names no signature).
    if (a != b && a.empty()) a = parameter_text(bank.options.*p.member);
    if (a != b) differences.push_back({p.name, b, a});
  });
  if (!differences.empty()) throw BankConformanceError(std::move(differences));
  if (is_given(given, "vertices") && intake.vertices != bank.vertices)
    throw BankConformanceError(intake.vertices, bank.vertices);
  take_bank_vertices(bank, given, intake);
}

void take_bank_vertices(const TemplateBank& bank, const std::vector<std::string>& given, IntakeOptions& intake) {
  if (!is_given(given, "vertices")) intake.vertices = bank.vertices;
}

}  // namespace isc
