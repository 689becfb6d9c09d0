#include "common.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "isc/core/atomic_file.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"
#include "isc/pipeline/output_check.h"
#include "progress.h"

namespace isc::cli {

CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return "";
        return "'" + one_line(text) + "' is not a whole number in decimal digits";
      },
      "", "whole number");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::string lower;
        for (const char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool parsed = end != text.c_str() && *end == '\0';
        if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos ||
            (parsed && !std::isfinite(value)))
          return "'" + one_line(text) + "' is not a finite number";
        return "";  // anything else that is no number, CLI11's conversion refuses
      },
      "", "finite number");
}

CLI::Validator nonempty_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return text.empty() ? "an empty value (or list item) is no value" : ""; },
      "", "non-empty");
}

void check_option_values(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* option : sub->get_options()) {
      if (option->get_expected_min() > 0) option->check(nonempty_value());
      const std::string type = option->get_type_name();
      if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) option->check(whole_number());
      if (type.rfind("FLOAT", 0) == 0) option->check(finite_number());
    }
}

void refuse_empty_list_items(const CLI::App& app, int argc, const char* const* argv) {
  const CLI::App* sub = nullptr;
  for (int i = 1; i < argc && !sub; ++i)
    for (const CLI::App* candidate : app.get_subcommands([](const CLI::App*) { return true; }))
      if (candidate->get_name() == argv[i]) sub = candidate;
  if (!sub) return;
  const auto check = [](const CLI::Option* option, const std::string& value) {
    const char d = option->get_delimiter();
    const std::string twice(2, d);
    if (value.empty() || value.front() == d || value.back() == d || value.find(twice) != std::string::npos)
      throw CLI::ValidationError(option->get_name(), "'" + one_line(value) + "' has an empty item (list items are " +
                                                         std::string(1, d) + "-separated values)");
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.rfind("--", 0) != 0) continue;
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    for (const CLI::Option* option : sub->get_options()) {
      if (option->get_delimiter() == '\0' || !option->check_name(name)) continue;
      if (equals != std::string::npos)
        check(option, arg.substr(equals + 1));
      else if (i + 1 < argc)
        check(option, argv[i + 1]);
    }
  }
}

std::string percent(double rate) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f%%", 100.0 * rate);
  return buffer;
}

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string hex_byte(unsigned char byte, bool upper) {
  const char* digits = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  return {digits[byte >> 4], digits[byte & 15]};
}

std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((u < 0x20 && c != '\t') || u == 0x7f) {
      out += "\\x" + hex_byte(u);
    } else {
      out += c;
    }
  }
  return out;
}

void report(const std::string& message) { Progress::print("isc: " + one_line(message)); }

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

void warn(const std::string& message) { report("warning: " + message); }

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs) {
  try {
    isc::check_outputs(outputs, inputs);
  } catch (const OutputConflict& e) {
    if (e.kind == OutputConflict::Kind::IsInput)
      throw UsageError(e.name + " " + e.path + " is an input of this command: it would be overwritten");
    throw UsageError(e.other + " and " + e.name + " name the same file " + e.path);
  }
}

void add_mesh_options(CLI::App& app, MeshOptions& options, const Binding& binding) {
  add_parameter_options(app, options, binding);
}

RepairNotes repair_warnings(const std::string& path) {
  return [path](const std::string& note) { warn(path + ": " + note); };
}

TriMesh prepare_mesh(const std::string& path, const MeshOptions& options) {
  return intake_mesh(path, options, repair_warnings(path));
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void add_descriptor_options(CLI::App& app, DescriptorOptions& options) { add_parameter_options(app, options); }

void add_chart_threads_option(CLI::App& app, int& threads) {
  app.add_option("--threads", threads, "Threads for the charts (0: one per core); the output is the same for any")
      ->check(whole_number())
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
}

DescriptorOptions checked_descriptor_options(const DescriptorOptions& options) {
  try {
    options.validate();
  } catch (const InvalidInput& e) {
    throw UsageError(e.what());
  }
  return options;
}

void add_spectral_options(CLI::App& app, MeshSpectrumOptions& options, bool automatic) {
  Binding binding;
  binding.automatic = automatic;
  add_parameter_options(app, options, binding);
}

}  // namespace isc::cli
