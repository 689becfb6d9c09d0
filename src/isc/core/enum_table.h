#pragma once
// One {value, name} table per enum, from which its to_string, its parsing,
// the command line's choices and their help all come, so that a name is
// written once.
//
// An enum E takes part by specializing EnumTable<E> beside its declaration:
//
//   template <> struct EnumTable<Color> {
//     static constexpr const char* what = "colour";  // in "unknown colour 'x' ..."
//     static constexpr EnumEntry<Color> entries[] = {
//         {Color::Red, "red", "the first"}, {Color::Green, "green", ""}};
//   };
//
// Then to_string(Color::Red) is "red", from_string<Color>("green") is
// Color::Green and from_string<Color>("x") throws InvalidInput "unknown
// colour 'x' (expected red or green)".

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc {

template <typename E>
struct EnumEntry {
  E value;
  const char* name;  ///< as files and the command line spell it
  const char* help;  ///< what the value means, for the command line's help ("" when the name says it)
};

/// Specialized for each enum that has names (see above).
template <typename E>
struct EnumTable;

namespace detail {
template <typename E, typename = void>
struct HasEnumTable : std::false_type {};
template <typename E>
struct HasEnumTable<E, std::void_t<decltype(EnumTable<E>::entries)>> : std::true_type {};
}  // namespace detail

/// True for an enum with a table.
template <typename E>
constexpr bool has_enum_table = detail::HasEnumTable<E>::value;

/// The name of `value`; "?" for a value outside the table (a cast integer).
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
std::string to_string(E value) {
  for (const auto& entry : EnumTable<E>::entries)
    if (entry.value == value) return entry.name;
  return "?";
}

/// Every name, in the table's order.
template <typename E>
std::vector<std::string> enum_names() {
  std::vector<std::string> names;
  for (const auto& entry : EnumTable<E>::entries) names.emplace_back(entry.name);
  return names;
}

/// Every value, in the table's order.
template <typename E>
std::vector<E> enum_values() {
  std::vector<E> values;
  for (const auto& entry : EnumTable<E>::entries) values.push_back(entry.value);
  return values;
}

/// The names as a phrase: "a, b or c".
template <typename E>
std::string enum_choices() {
  const std::vector<std::string> names = enum_names<E>();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

/// The values with their meaning, for help texts: "a (what a is), b, c (...)".
template <typename E>
std::string enum_help() {
  std::string out;
  for (const auto& entry : EnumTable<E>::entries) {
    out += (out.empty() ? "" : ", ") + std::string(entry.name);
    if (*entry.help != '\0') out += std::string(" (") + entry.help + ")";
  }
  return out;
}

/// The value named `name`; throws InvalidInput "unknown <what> '<name>'
/// (expected a, b or c)" for any other text.
template <typename E>
E from_string(const std::string& name) {
  for (const auto& entry : EnumTable<E>::entries)
    if (name == entry.name) return entry.value;
  throw InvalidInput(std::string("unknown ") + EnumTable<E>::what + " '" + name + "' (expected " + enum_choices<E>() +
                     ")");
}

}  // namespace isc
