#pragma once
// The command line's one binder of parameter tables (isc/core/parameter.h):
// an option per parameter of an options struct, its flag, help, range and
// default all read from the table, each setting its member as it is parsed.

#include <CLI/CLI.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "isc/core/enum_table.h"
#include "isc/core/exceptions.h"
#include "isc/core/parameter.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/spectral/hks.h"

namespace isc::cli {

/// How one command shows a table's parameters.
struct Binding {
  /// Put before each help ("fmap: " where two methods share a command).
  std::string help_prefix;
  /// Extra one-letter flags: {parameter name, letter} ("vertices", "n").
  std::vector<std::pair<std::string, std::string>> aliases;
  /// Counts with an automatic choice also take "auto" (hks's -k auto), and
  /// enums theirs ("all" for classify's --metric).
  bool automatic = false;
  /// The parameters bound, in this order; empty: every one, in the table's.
  std::vector<std::string> only;
  /// A command's own wording of a parameter's help: `text` instead of the
  /// table's, then (an enum's values and) `tail`.
  struct Help {
    std::string name, text, tail;
  };
  std::vector<Help> helps;
};

/// A CLI11 check that `parse(text)` accepts the text: its InvalidInput's
/// message otherwise.
template <typename Parse>
CLI::Validator parses_as(Parse parse) {
  return CLI::Validator(
      [parse](std::string& text) {
        try {
          parse(text);
          return std::string();
        } catch (const InvalidInput& e) {
          return std::string(e.what());
        }
      },
      "");
}

/// Adds the options of one table to an app.
template <typename Options>
class ParameterOptions {
 public:
  ParameterOptions(CLI::App& app, Options& options, Binding binding)
      : app_(app), options_(options), binding_(std::move(binding)) {}

  template <typename T>
  void operator()(const Parameter<Options, T>& p) {
    if (!binding_.only.empty() && binding_.only[next_] != p.name) return;
    T& value = value_of(options_, p);
    std::string help = binding_.help_prefix + p.help, tail;
    for (const Binding::Help& h : binding_.helps)
      if (h.name == p.name) help = h.text, tail = h.tail;
    CLI::Option* option = nullptr;
    if constexpr (std::is_same_v<T, bool>) {
      option = app_.add_flag(flags(p), value, help + tail);
    } else if constexpr (std::is_enum_v<T>) {
      option = add_enum(p, value, help, tail);
    } else if constexpr (std::is_same_v<T, HksOptions>) {
      option = app_.add_option_function<std::string>(
                       flags(p), [&value](const std::string& text) { value = hks_options_from_string(text); }, help)
                   ->check(parses_as([](const std::string& text) { hks_options_from_string(text); }))
                   ->default_str(parameter_text(value));
    } else if constexpr (std::is_same_v<T, std::vector<SignatureKind>>) {
      option = app_.add_option_function<std::string>(
                       flags(p), [&value](const std::string& text) { value = signatures_from_string(text); },
                       help + ": " + enum_help<SignatureKind>())
                   ->check(parses_as([](const std::string& text) { signatures_from_string(text); }))
                   ->default_str(parameter_text(value));
    } else if constexpr (std::is_arithmetic_v<T>) {
      if (p.automatic != nullptr && binding_.automatic)
        option = add_automatic(p, value, help + tail);
      else
        option = ranged(p, app_.add_option(flags(p), value, help + tail)->capture_default_str());
    } else {  // a list: of doubles (radii) or counts (basis sizes), each in the range
      option = ranged(p, app_.add_option(flags(p), value, help + tail)->delimiter(',')->capture_default_str());
    }
    if (p.default_text != nullptr) option->default_str(p.default_text);
  }

  /// With `only`: binds the next of its names (visit the table once per name).
  void bind_next(std::size_t at) { next_ = at; }

 private:
  template <typename T>
  std::string flags(const Parameter<Options, T>& p) const {
    std::string out;
    if (p.alias != nullptr) out += "-" + std::string(p.alias) + ",";
    for (const auto& [name, letter] : binding_.aliases)
      if (name == p.name) out += "-" + letter + ",";
    return out + "--" + p.name;
  }
  template <typename T>
  static CLI::Option* ranged(const Parameter<Options, T>& p, CLI::Option* option) {
    if (!p.has_range()) return option;
    if constexpr (std::is_arithmetic_v<T>)
      return option->check(CLI::Range(static_cast<T>(p.min), static_cast<T>(p.max)));
    else
      return option->check(
          CLI::Range(static_cast<typename T::value_type>(p.min), static_cast<typename T::value_type>(p.max)));
  }
  /// One of the enum's names, or (automatic) the parameter's word, which
  /// sets its flag.
  template <typename T>
  CLI::Option* add_enum(const Parameter<Options, T>& p, T& value, const std::string& help, const std::string& tail) {
    std::vector<std::string> names = enum_names<T>();
    std::string text = help + ": " + enum_help<T>();
    bool* every = nullptr;
    if (p.automatic != nullptr && binding_.automatic) {
      every = &(options_.*p.automatic);
      names.emplace_back(p.automatic_word);
      text += std::string(", ") + p.automatic_word;
    }
    const std::string word = p.automatic_word;
    return app_
        .add_option_function<std::string>(
            flags(p),
            [&value, every, word](const std::string& name) {
              if (every != nullptr) *every = name == word;
              if (every == nullptr || !*every) value = from_string<T>(name);
            },
            text + tail)
        ->check(CLI::IsMember(names))
        ->default_str(to_string(value));
  }
  /// A count in its range or "auto", which sets the parameter's flag.
  template <typename T>
  CLI::Option* add_automatic(const Parameter<Options, T>& p, T& value, const std::string& help) {
    bool& automatic = options_.*p.automatic;
    const long long lo = p.min, hi = p.max;
    const CLI::Validator count(
        [lo, hi](std::string& text) {
          long long parsed = 0;
          if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18 ||
              (parsed = std::stoll(text)) < lo || parsed > hi)
            return "must be an integer in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]";
          return std::string();
        },
        "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
    return app_
        .add_option_function<std::string>(
            flags(p),
            [&value, &automatic](const std::string& text) {
              automatic = text == "auto";
              if (!automatic) value = static_cast<T>(std::stoll(text));
            },
            help + ", or auto: " + p.automatic_help)
        ->check(count | CLI::IsMember({"auto"}))
        ->default_str(std::to_string(value));
  }

  CLI::App& app_;
  Options& options_;
  Binding binding_;
  std::size_t next_ = 0;
};

/// An option per parameter of Options' table, in its order; the defaults
/// shown are `options`' values. Returns the options added.
template <typename Options>
std::vector<CLI::Option*> add_parameter_options(CLI::App& app, Options& options, const Binding& binding = {}) {
  const std::size_t before = app.get_options().size();
  ParameterOptions<Options> bind(app, options, binding);
  if (binding.only.empty()) visit_parameters<Options>(bind);
  for (std::size_t at = 0; at < binding.only.size(); ++at) {
    bind.bind_next(at);
    visit_parameters<Options>(bind);
  }
  const std::vector<CLI::Option*> all = app.get_options();
  return {all.begin() + static_cast<std::ptrdiff_t>(before), all.end()};
}

/// `message` with each of the table's names that begins a word and is
/// followed by a space spelled as its flag ("select-at 50" becomes
/// "--select-at 50").
template <typename Options>
std::string flags_named(std::string message) {
  std::vector<std::string> names;
  visit_parameters<Options>([&names](const auto& p) { names.emplace_back(p.name); });
  std::string out;
  for (std::size_t i = 0; i < message.size();) {
    bool found = false;
    if (i == 0 || message[i - 1] == ' ' || message[i - 1] == '(')
      for (const std::string& name : names)
        if (message.compare(i, name.size() + 1, name + " ") == 0) {
          out += "--" + name;
          i += name.size();
          found = true;
          break;
        }
    if (!found) out += message[i++];
  }
  return out;
}

}  // namespace isc::cli
