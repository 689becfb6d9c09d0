#pragma once
// One parameter of an options struct, as its table declares it: the one
// place that names it, states its range and help and says how files and
// cache keys hold it. Every options struct of the library that a front end
// sets (intake, descriptor, spectral, dense match, bank settings, scoring) has such
// a table, a function visiting each Parameter in order, and its struct
// member initializers are the defaults; the command line's binder
// (tools/parameter_options.h) and the Python one (src/python/arguments.h)
// read the tables and declare nothing of their own.

#include <type_traits>

namespace isc {

/// A parameter of type T of the struct Options.
template <typename Options, typename T>
struct Parameter {
  /// The command line's --name, the Python keyword (with '_' for '-'), and
  /// the name in texts, keys and messages ("angular-bins").
  const char* name;
  /// How files and cache keys hold it: the node name in descriptor and bank
  /// files ("angular_bins"), the name in a cache key; null: not saved or
  /// keyed (each table says which).
  const char* key;
  const char* help;  ///< the command line's help (an enum's values are explained after it)
  /// The member; null when `field` reaches it inside a nested struct.
  T Options::*member;
  /// Whole numbers (and the items of a list): the range validate() and both
  /// front ends enforce; none when min > max (a parameter checked against
  /// others instead, or a count without limit).
  long long min = 1, max = 0;
  /// Whether it applies: a parameter that does not is left out of texts
  /// and files (each table says how). Null: always.
  bool (*applies)(const Options&) = nullptr;
  const char* alias = nullptr;  ///< a one-letter flag of the command line ("k" for -k)
  /// Files hold the node only where the parameter applies, and one without
  /// it reads the default (parameters added after files were shipped).
  bool optional_node = false;
  /// For a member of a nested struct (member null): the value inside `o`.
  T& (*field)(Options& o) = nullptr;
  /// A count (or an enum) that also takes the word "auto" (automatic_word),
  /// which sets this flag instead (where the front end allows it); its
  /// meaning follows the help.
  bool Options::*automatic = nullptr;
  const char* automatic_help = nullptr;
  /// The word that sets `automatic` ("all" for an enum that also takes
  /// every value at once).
  const char* automatic_word = "auto";
  /// The default the front ends show instead of the member's: "" shows
  /// none (one that comes from elsewhere, as the help says: a bank's).
  const char* default_text = nullptr;

  bool has_range() const { return min <= max; }
};

/// The value a parameter names in `options`.
template <typename Options, typename T>
T& value_of(Options& options, const Parameter<Options, T>& p) {
  return p.member != nullptr ? options.*p.member : p.field(options);
}
template <typename Options, typename T>
const T& value_of(const Options& options, const Parameter<Options, T>& p) {
  return value_of(const_cast<Options&>(options), p);
}

/// The table of an options struct: a specialization per struct whose
/// static for_each(visit) calls visit(Parameter<Options, T>) for each
/// parameter in order (the command line's order).
template <typename Options>
struct ParameterTable;

template <typename Options, typename Visit>
void visit_parameters(Visit&& visit) {
  ParameterTable<std::remove_const_t<Options>>::for_each(visit);
}

}  // namespace isc
