// Every subcommand's help states each parameter of the tables it binds
// (isc/core/parameter.h) as the table declares it: the flag, the range and
// the default of a default-constructed options struct. A parameter declared
// by hand beside its table, or a range typed twice and changed once, fails
// here.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "isc/classify/distance.h"
#include "isc/classify/template_bank.h"
#include "isc/correspondence/dense_map.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/spectral/mesh_hks.h"
#include "support/cli_fixture.h"

namespace isc {
namespace {

/// The option header of `flag` in a help text ("--vertices UINT:UINT in [0 -
/// 1000000]=2000"), without its help; empty when the help has no such option.
std::string header_of(const std::string& help, const std::string& flag) {
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line[start] != '-') continue;
    std::string header = line.substr(start);
    header = header.substr(0, header.find("  "));  // the help follows two or more spaces
    const std::string names = header.substr(0, header.find(' '));
    std::istringstream each(names);
    for (std::string name; std::getline(each, name, ',');)
      if (name == flag) return header;
  }
  return "";
}

template <typename T>
std::string number_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// Checks every parameter of Options' table in `help`, the defaults those of `defaults`.
/// `only`: those parameters alone (a command that binds part of a table).
template <typename Options>
void expect_table_in_help(const std::string& command, const std::string& help, const Options& defaults = {},
                          const std::vector<std::string>& only = {}) {
  visit_parameters<Options>([&](const auto& p) {
    if (!only.empty() && std::find(only.begin(), only.end(), p.name) == only.end()) return;
    const std::string header = header_of(help, std::string("--") + p.name);
    ASSERT_FALSE(header.empty()) << command << ": no --" << p.name << " in\n" << help;
    if (p.alias != nullptr) {
      EXPECT_EQ(header.rfind(std::string("-") + p.alias + ",", 0), 0u) << header;
    }
    const auto& value = value_of(defaults, p);
    using T = std::decay_t<decltype(value)>;
    std::string range, fallback;
    if constexpr (std::is_floating_point_v<T>) {
      range = number_text(static_cast<T>(p.min)) + " - " + number_text(static_cast<T>(p.max));
      fallback = number_text(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      EXPECT_EQ(header.find('='), std::string::npos) << command << ": a flag has no default: " << header;
    } else if constexpr (std::is_arithmetic_v<T>) {
      range = std::to_string(p.min) + " - " + std::to_string(p.max);
      fallback = std::to_string(value);
    } else if constexpr (std::is_enum_v<T>) {
      fallback = to_string(value);
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
      range = std::to_string(p.min) + " - " + std::to_string(p.max);
      for (std::size_t i = 0; i < value.size(); ++i) fallback += (i ? "," : "[") + std::to_string(value[i]);
      fallback += "]";
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      fallback = "[" + parameter_text(value) + "]";
    } else {
      fallback = parameter_text(value);
    }
    if (p.default_text != nullptr) fallback = p.default_text;  // shown instead of the member's
    if (p.default_text != nullptr && fallback.empty()) {
      EXPECT_EQ(header.find('='), std::string::npos)
          << command << ": a default from elsewhere is not shown: " << header;
    }
    if (p.has_range() && !range.empty()) {
      EXPECT_NE(header.find("in [" + range + "]"), std::string::npos)
          << command << " --" << p.name << ": the table's range [" << range << "] not in: " << header;
    }
    if (!fallback.empty()) {
      const std::size_t at = header.rfind('=');
      ASSERT_NE(at, std::string::npos) << command << " --" << p.name << ": no default in: " << header;
      const std::string shown = header.substr(at + 1);
      EXPECT_EQ(shown.substr(0, shown.find(' ')), fallback) << command << " --" << p.name << ": " << header;
    }
  });
}

class Parameters : public Cli {
 protected:
  std::string help(const std::string& command) const {
    const RunResult r = isc(command + " --help");
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
  }
};

TEST_F(Parameters, EveryCommandStatesTheIntakeTable) {
  for (const char* command : {"simplify", "spectrum", "hks", "describe", "build-bank", "classify", "compare-metrics",
                              "match", "evaluate-matches", "evaluate-retrieval"})
    expect_table_in_help<IntakeOptions>(command, help(command));
  EXPECT_EQ(header_of(help("simplify"), "-n"), header_of(help("simplify"), "--vertices"));
}

TEST_F(Parameters, TheDescriptorCommandsStateTheDescriptorTable) {
  for (const char* command : {"describe", "build-bank", "classify", "compare-metrics", "evaluate-retrieval"})
    expect_table_in_help<DescriptorOptions>(command, help(command));
  DescriptorOptions assignment;  // the assignment's rows are in sampling order
  assignment.order = RowOrder::Sampling;
  for (const char* command : {"match", "evaluate-matches"})
    expect_table_in_help<DescriptorOptions>(command, help(command), assignment);
}

TEST_F(Parameters, SpectrumAndHksStateTheSpectralTable) {
  for (const char* command : {"spectrum", "hks"}) expect_table_in_help<MeshSpectrumOptions>(command, help(command));
  EXPECT_NE(header_of(help("hks"), "-k").find("{auto}"), std::string::npos);
  EXPECT_EQ(header_of(help("spectrum"), "-k").find("auto"), std::string::npos);
}

TEST_F(Parameters, MatchCommandsStateTheDenseMatchTable) {
  for (const char* command : {"match", "evaluate-matches"})
    expect_table_in_help<DenseMatchOptions>(command, help(command));
}

TEST_F(Parameters, BankCommandsStateTheBankSettingsTable) {
  for (const char* command : {"build-bank", "compare-metrics"})
    expect_table_in_help<BankSettings>(command, help(command));
}

TEST_F(Parameters, TheScoringCommandsStateTheScoringTable) {
  const std::string retrieval = help("evaluate-retrieval"), classify = help("classify");
  expect_table_in_help<ScoringOptions>("evaluate-retrieval", retrieval);
  expect_table_in_help<ScoringOptions>("classify", classify, {}, {"by", "metric"});
  // classify's --metric also takes all (every metric), evaluate-retrieval's not.
  EXPECT_NE(header_of(classify, "--metric").find(",all}"), std::string::npos) << header_of(classify, "--metric");
  EXPECT_EQ(header_of(retrieval, "--metric").find("all"), std::string::npos) << header_of(retrieval, "--metric");
  EXPECT_EQ(header_of(classify, "--points"), "") << "classify takes the bank's points";
  EXPECT_EQ(header_of(classify, "--normalization"), "") << "classify takes the bank's normalization";
}

}  // namespace
}  // namespace isc
