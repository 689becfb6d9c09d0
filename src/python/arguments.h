#pragma once
// What the Python functions take, turned into the library's types while the
// GIL is held: a mesh given as a path or as (V, F) arrays, keyword options
// named as the command line's (underscored), and the two exceptions a
// caller meets (isc.InvalidInput and isc.UsageError, both ValueErrors).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <climits>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "interrupts.h"
#include "isc/core/enum_table.h"
#include "isc/core/exceptions.h"
#include "isc/core/mesh.h"
#include "isc/core/parameter.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/spectral/hks.h"

namespace isc::python {

namespace py = pybind11;

/// A wrong call (an unknown option, a value of the wrong type or out of
/// range): raised as isc.UsageError, as the command line exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The mesh argument of every function that takes one.
struct MeshArgument {
  std::string path;  ///< the file, when given as a path (str or os.PathLike)
  TriMesh mesh;      ///< the arrays, when given as (V, F)
  bool from_file() const { return !path.empty(); }
  /// The path, or "(V, F)" for arrays: what a result reports as its "file".
  std::string name() const { return from_file() ? path : "(V, F)"; }
};

/// Reads the argument: a path, or a pair (V, F) with V a real array of
/// shape (n, 3) (any float or integer dtype; copied to float64) and F an
/// integer array of shape (m, 3) whose entries index V. Throws UsageError
/// for anything else, InvalidInput for an index out of range ("face <f>
/// has index <i> out of range (<n> vertices)").
MeshArgument mesh_argument(const py::handle& mesh);

/// The raw mesh of the argument: the arrays, or read_mesh(path).
TriMesh raw_mesh(const MeshArgument& mesh);

/// A file path argument (str or os.PathLike); UsageError naming `what` otherwise.
std::string path_argument(const py::handle& value, const std::string& what);

/// Keyword options: each name a function takes with the setter it calls.
/// apply() calls the setter of every given option and refuses
/// (UsageError) a name it does not know, listing the names it does.
class Keywords {
 public:
  using Setter = std::function<void(const py::handle&)>;
  explicit Keywords(std::string function) : function_(std::move(function)) {}

  void add(const std::string& name, Setter set) { setters_[name] = std::move(set); }
  /// The descriptor parameters (for_each_parameter), as describe's options:
  /// `radii=[0.1, 0.2]` or "0.1,0.2", `times="log:50"` or a list of times,
  /// `signature="hks+wks"` or a list of names, enums by name, counts as
  /// ints, flags as bools.
  void add_descriptor(DescriptorOptions& options);
  /// vertices, strict and max_input_vertices (for_each_intake_parameter).
  void add_intake(IntakeOptions& options);
  /// A keyword per parameter of Options' table (parameter.h), its name
  /// underscored ("zoomout_to"), its range the table's; `automatic`: counts
  /// with an automatic choice also take "auto", and enums their word
  /// (Parameter::automatic_word: metric's "all").
  template <typename Options>
  void add_parameters(Options& options, bool automatic = false);
  /// The names it takes, sorted.
  std::vector<std::string> names() const;
  /// threads: 0 (one per core) to the command line's limit.
  void add_threads(int& threads);

  void apply(const py::kwargs& kwargs) const;

 private:
  std::string function_;
  std::map<std::string, Setter> setters_;
};

/// A Python int as an int in [lo, hi]; UsageError naming `name` otherwise
/// (a bool is not a count).
long long int_argument(const py::handle& value, const std::string& name, long long lo, long long hi);
/// A real number (int or float, not bool), finite: NaN and infinity are
/// refused, as every real option refuses them.
double real_argument(const py::handle& value, const std::string& name);
bool bool_argument(const py::handle& value, const std::string& name);
std::string string_argument(const py::handle& value, const std::string& name);

/// The E that `text` names (EnumTable); UsageError "<name>: <the
/// library's message><also>" otherwise, `also` naming further choices
/// (" (or all)").
template <typename E>
E enum_named(const std::string& text, const std::string& name, const std::string& also = "") {
  try {
    return from_string<E>(text);
  } catch (const InvalidInput& e) {
    throw UsageError(name + ": " + e.what() + also);
  }
}

/// The command line's name in Python's spelling: '_' for '-'.
std::string underscored(std::string name);

/// A list or tuple of numbers, or text in the command line's spelling
/// ("0.1,0.2"), as doubles.
std::vector<double> reals_argument(const py::handle& value, const std::string& name);

/// Names joined by '+' ("hks+wks") from text as it is or a list of names.
std::string joined_names(const py::handle& value, const std::string& name);

/// A library refusal of a value (InvalidInput) as the caller's mistake.
template <typename F>
auto as_usage(const std::string& name, F&& f) {
  try {
    return f();
  } catch (const InvalidInput& e) {
    throw UsageError(name + ": " + e.what());
  }
}

/// HKS times: the command line's text ("log", "seed", "log:N", "t1,t2")
/// or a list of times.
HksOptions times_argument(const py::handle& value, const std::string& name);

/// Sets one parameter of a table from a Python value: counts as ints in
/// the table's range (no range: 0 to the type's largest), reals finite and
/// in range, flags as bools, enums by name (or, automatic, their word),
/// lists as lists (or, for reals,
/// the command line's "0.1,0.2"; for counts, one int), times and
/// signatures as the command line's text or a list.
template <typename Options>
class ParameterSetter {
 public:
  ParameterSetter(Keywords& keywords, Options& options, bool automatic)
      : keywords_(keywords), options_(options), automatic_(automatic) {}

  template <typename T>
  void operator()(const Parameter<Options, T>& p) {
    const std::string name = underscored(p.name);
    T& member = value_of(options_, p);
    bool* automatic = p.automatic != nullptr && automatic_ ? &(options_.*p.automatic) : nullptr;
    const long long lo = p.has_range() ? p.min : 0;
    const long long hi = p.has_range() ? p.max : largest<T>();
    const std::string word = p.automatic_word;
    keywords_.add(name, [&member, automatic, name, lo, hi, word](const py::handle& v) {
      if constexpr (std::is_same_v<T, bool>) {
        member = bool_argument(v, name);
      } else if constexpr (std::is_enum_v<T>) {
        const std::string text = string_argument(v, name);
        if (automatic != nullptr) *automatic = text == word;
        if (automatic == nullptr || !*automatic)
          member = enum_named<T>(text, name, automatic != nullptr ? " (or " + word + ")" : "");
      } else if constexpr (std::is_same_v<T, HksOptions>) {
        member = times_argument(v, name);
      } else if constexpr (std::is_same_v<T, std::vector<SignatureKind>>) {
        const std::string text = joined_names(v, name);
        member = as_usage(name, [&] { return signatures_from_string(text); });
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        member = reals_argument(v, name);
      } else if constexpr (std::is_floating_point_v<T>) {
        const T x = real_argument(v, name);
        if (x < lo || x > hi)
          throw UsageError(name + ": " + py::str(v).cast<std::string>() + " is not in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
        member = x;
      } else if constexpr (std::is_integral_v<T>) {
        if (automatic != nullptr && py::isinstance<py::str>(v) && v.cast<std::string>() == word) {
          *automatic = true;
          return;
        }
        member = static_cast<T>(int_argument(v, name, lo, hi));
      } else {  // a list of counts, or one
        T items;
        if (PyIndex_Check(v.ptr()) && !py::isinstance<py::bool_>(v)) {
          items.push_back(static_cast<typename T::value_type>(int_argument(v, name, lo, hi)));
        } else {
          if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
            throw UsageError(name + ": expected an integer or a list of integers");
          for (const py::handle k : py::reinterpret_borrow<py::sequence>(v))
            items.push_back(static_cast<typename T::value_type>(int_argument(k, name, lo, hi)));
        }
        if (items.empty()) throw UsageError(name + ": no value given");
        member = items;
      }
    });
  }

 private:
  template <typename T>
  static long long largest() {
    if constexpr (std::is_integral_v<T>)
      return static_cast<long long>(std::min<unsigned long long>(std::numeric_limits<T>::max(), LLONG_MAX));
    else
      return LLONG_MAX;
  }
  Keywords& keywords_;
  Options& options_;
  bool automatic_;
};

template <typename Options>
void Keywords::add_parameters(Options& options, bool automatic) {
  visit_parameters<Options>(ParameterSetter<Options>(*this, options, automatic));
}

/// options.validate(), its InvalidInput a UsageError whose message spells
/// the table's names as keywords ("select_at 50 is beyond zoomout_to 40").
template <typename Options>
const Options& checked_options(const Options& options) {
  try {
    options.validate();
  } catch (const InvalidInput& e) {
    std::string message = e.what();
    visit_parameters<Options>([&message](const auto& p) {
      const std::string name = p.name, keyword = underscored(name);
      for (std::size_t at = message.find(name); at != std::string::npos; at = message.find(name, at + 1))
        message.replace(at, name.size(), keyword);
    });
    throw UsageError(message);
  }
  return options;
}

/// f() with errors prefixed by the mesh's file (with_file), or as they are
/// for arrays.
template <typename F>
decltype(auto) named(const MeshArgument& mesh, F&& f) {
  if (mesh.from_file()) return with_file(mesh.path, std::forward<F>(f));
  return std::forward<F>(f)();
}

/// `options` once validated; a bad combination is a UsageError, as on the
/// command line.
DescriptorOptions checked(const DescriptorOptions& options);

/// A NumPy array viewing `matrix` (CV_32FC1, continuous), which it keeps
/// alive: no copy.
py::array float_array(const cv::Mat& matrix);

/// Issues each note as an isc.RepairWarning "<name>: <note>", as the
/// command line warns (isc: warning: <file>: <note>).
void warn_repairs(const std::string& name, const std::vector<std::string>& notes);

/// The isc.RepairWarning category (set by the module when it is imported).
extern PyObject* repair_warning;

/// Runs f(notes) with the GIL released, stopped by Ctrl-C (interrupts.h),
/// then, with it held again, issues the repair notes f passed to `notes`
/// (warn_repairs) and returns what f returned or rethrows what it threw
/// (isc::Cancelled becomes the interrupt's Python exception, module.cpp).
template <typename F>
auto without_gil(const std::string& name, F&& f) {
  std::vector<std::string> notes;
  const RepairNotes collect = [&notes](const std::string& note) { notes.push_back(note); };
  std::optional<decltype(f(collect))> result;
  std::exception_ptr failure;
  {
    const InterruptsCancel interrupts;  // Ctrl-C stops f (isc::Cancelled)
    py::gil_scoped_release release;
    try {
      result.emplace(f(collect));
    } catch (...) {
      failure = std::current_exception();
    }
  }
  warn_repairs(name, notes);
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

}  // namespace isc::python
