#include "isc/pipeline/bank_assembly.h"

#include <algorithm>

namespace isc {

SomeMeshesFailed::SomeMeshesFailed(const std::string& manifest, std::size_t failures, std::size_t rows,
                                   std::string first)
    : Error(manifest + ": " + std::to_string(failures) + " of " + std::to_string(rows) +
            " meshes failed; no bank written"),
      failed(failures),
      listed(rows),
      first_error(std::move(first)) {}

BankMembers bank_members(const std::vector<ManifestEntry>& entries, const BatchResult& described) {
  BankMembers m;
  m.classes = manifest_classes(entries);
  m.listed = entries.size();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!described.descriptors[i]) {
      m.errors.push_back(described.errors[i]);
      continue;
    }
    const auto label = std::find(m.classes.begin(), m.classes.end(), entries[i].label) - m.classes.begin();
    m.members.push_back({*described.descriptors[i], static_cast<int>(label), entries[i].file, described.points[i],
                         described.globals[i]});
  }
  return m;
}

void check_bank_members(const std::string& manifest, const BankMembers& m, bool skip_failed) {
  if (m.members.empty() && m.listed == 1) throw EveryMeshFailed(m.errors.front(), true, m.errors.front());
  if (m.members.empty())
    throw EveryMeshFailed(manifest + ": every mesh failed; no bank written", false, m.errors.front());
  if (!m.errors.empty() && !skip_failed) throw SomeMeshesFailed(manifest, m.errors.size(), m.listed, m.errors.front());
}

TemplateBank assemble_bank(const BankMembers& m, const DescriptorOptions& options, std::size_t vertices,
                           const BankSettings& settings, int threads, const ProgressCallbacks& callbacks) {
  TemplateBank bank = build_bank(m.classes, m.members, options, vertices, settings, threads);
  for (std::size_t c = 0; c < m.classes.size(); ++c) {
    bool has = false;
    for (const auto& t : bank.templates) has = has || t.label == static_cast<int>(c);
    if (!has) warn_through(callbacks, "class '" + m.classes[c] + "' has no template: all its meshes failed");
  }
  return bank;
}

}  // namespace isc
