#include "flag_names.h"

#include <CLI/CLI.hpp>
#include <cstring>
#include <utility>
#include <vector>

#include "isc/classify/distance.h"
#include "isc/classify/template_bank.h"
#include "isc/core/parameter.h"
#include "isc/correspondence/dense_map.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/spectral/mesh_hks.h"

namespace isc::cli {

namespace {

/// Every parameter of the tables (isc/core/parameter.h) by its library
/// name (underscored: "max_input_vertices"), and its alias ("k"), with the
/// command line's flag of each ("--max-input-vertices", "-k").
std::vector<std::pair<std::string, std::string>> flag_names() {
  std::vector<std::pair<std::string, std::string>> out;
  const auto add = [&out](const auto& p) {
    std::string name = p.name;
    for (char& c : name)
      if (c == '-') c = '_';
    out.emplace_back(name, std::string("--") + p.name);
    if (p.alias != nullptr) out.emplace_back(p.alias, std::string("-") + p.alias);
  };
  visit_parameters<IntakeOptions>(add);
  visit_parameters<DescriptorOptions>(add);
  visit_parameters<MeshSpectrumOptions>(add);
  visit_parameters<DenseMatchOptions>(add);
  visit_parameters<BankSettings>(add);
  visit_parameters<ScoringOptions>(add);
  return out;
}

const std::vector<std::pair<std::string, std::string>>& known_flags() {
  static const std::vector<std::pair<std::string, std::string>> names = flag_names();
  return names;
}

const CLI::App* running = nullptr;  // name_flags_as

/// Every name the running command gives the flag `flag` ("-n, --vertices"),
/// or `flag` alone when it has no such option.
std::string all_names(const std::string& flag) {
  const CLI::Option* option = running != nullptr ? running->get_option_no_throw(flag) : nullptr;
  if (option == nullptr) return flag;
  std::string names;
  for (const std::string& s : option->get_snames()) names += (names.empty() ? "-" : ", -") + s;
  for (const std::string& l : option->get_lnames()) names += (names.empty() ? "--" : ", --") + l;
  return names;
}

/// The flag spelling of the parameter named at `at` in `text`, and where
/// the form ends; {nullptr, at} when none begins there.
std::pair<std::string, std::size_t> flag_at(const std::string& text, std::size_t at) {
  const char before = at == 0 ? ' ' : text[at - 1];
  if (before != ' ' && before != '(') return {std::string(), at};
  for (const auto& [name, flag] : known_flags()) {
    const std::size_t end = at + name.size();
    if (text.compare(at, end - at, name) != 0 || end >= text.size()) continue;
    if (text[end] == ')' && before == '(') return {all_names(flag), end};
    if (text[end] != '=') continue;
    std::size_t first = end + 1, last = first;
    if (first < text.size() && text[first] == '\'') {
      last = text.find('\'', first + 1);
      if (last == std::string::npos || last == first + 1) continue;
      return {flag + " " + text.substr(first + 1, last - first - 1), last + 1};
    }
    while (last < text.size() && std::strchr(" ,;)", text[last]) == nullptr) ++last;
    if (last == first) continue;
    return {flag + " " + text.substr(first, last - first), last};
  }
  return {std::string(), at};
}

}  // namespace

void name_flags_as(const CLI::App* command) { running = command; }

std::string with_flags(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (std::size_t i = 0; i < message.size();) {
    const auto [flag, end] = flag_at(message, i);
    if (end == i) {
      out += message[i++];
      continue;
    }
    out += flag;
    i = end;
  }
  return out;
}

}  // namespace isc::cli
