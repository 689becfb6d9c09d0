#pragma once
// What the Python functions take, turned into the library's types while the
// GIL is held: a mesh given as a path or as (V, F) arrays, keyword options
// named as the command line's (underscored), and the two exceptions a
// caller meets (isc.InvalidInput and isc.UsageError, both ValueErrors).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "interrupts.h"
#include "isc/core/enum_table.h"
#include "isc/core/exceptions.h"
#include "isc/core/mesh.h"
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

/// HKS times: the command line's text ("log", "seed", "log:N", "t1,t2")
/// or a list of times.
HksOptions times_argument(const py::handle& value, const std::string& name);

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
