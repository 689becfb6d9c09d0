#include "arguments.h"

#include <climits>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/io/mesh_io.h"
#include "isc/spectral/hks.h"

namespace isc::python {

PyObject* repair_warning = nullptr;

namespace {

std::string type_name(const py::handle& value) { return Py_TYPE(value.ptr())->tp_name; }

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) text += (d > 0 ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

/// `value` as an (n, 3) array of dtype kinds `kinds` ("f" real, "iu" integer).
py::array checked_array(const py::handle& value, const std::string& what, const std::string& kinds,
                        const std::string& expected) {
  py::array a = py::array::ensure(value);
  if (!a) throw UsageError(what + ": expected " + expected + ", not " + type_name(value));
  if (kinds.find(a.dtype().kind()) == std::string::npos)
    throw UsageError(what + ": expected " + expected + ", not an array of dtype " + dtype_text(a));
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw UsageError(what + ": expected " + expected + ", not an array of shape " + shape_text(a));
  return a;
}

Vertices vertices_of(const py::handle& value) {
  const py::array a = checked_array(value, "V", "fiu", "a real array of shape (n, 3)");
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!v) throw py::error_already_set();
  const auto view = v.unchecked<2>();
  Vertices V(view.shape(0), 3);
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = view(i, k);
  return V;
}

Faces faces_of(const py::handle& value, Eigen::Index vertices) {
  const py::array a = checked_array(value, "F", "iu", "an integer array of shape (m, 3)");
  const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!f) throw py::error_already_set();
  const auto view = f.unchecked<2>();
  Faces F(view.shape(0), 3);
  for (py::ssize_t i = 0; i < view.shape(0); ++i)
    for (int k = 0; k < 3; ++k) {
      const long long index = view(i, k);
      // Checked here, before the narrowing to int could wrap it.
      if (index < 0 || index >= vertices)
        throw InvalidInput("face " + std::to_string(i) + " has index " + std::to_string(index) + " out of range (" +
                           std::to_string(vertices) + " vertices)");
      F(i, k) = static_cast<int>(index);
    }
  return F;
}

/// x, unless it is NaN or infinite: no option of isc's takes those, and a
/// range check (x < lo) lets NaN through.
double finite_argument(double x, const std::string& name) {
  if (!std::isfinite(x))
    throw UsageError(name + ": " + (std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf") + " is not a finite number");
  return x;
}

}  // namespace

double real_argument(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) || !PyNumber_Check(value.ptr()))
    throw UsageError(name + ": expected a number, not " + type_name(value));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return finite_argument(x, name);
}

std::vector<double> reals_argument(const py::handle& value, const std::string& name) {
  std::vector<double> values;
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const std::string item = text.substr(start, comma - start);
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (item.empty() || used != item.size())
        throw UsageError(name + ": '" + item + "' is not a number (expected numbers separated by commas)");
      values.push_back(finite_argument(x, name));
      start = comma + 1;
    }
    return values;
  }
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::bytes>(value))
    throw UsageError(name + ": expected a list of numbers or text such as \"0.1,0.2\", not " + type_name(value));
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(value)) values.push_back(real_argument(item, name));
  return values;
}

std::string underscored(std::string name) {
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

std::string joined_names(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::bytes>(value))
    throw UsageError(name + ": expected a name, names joined by '+' or a list of names, not " + type_name(value));
  std::string text;
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(value))
    text += (text.empty() ? "" : "+") + string_argument(item, name);
  return text;
}

HksOptions times_argument(const py::handle& value, const std::string& name) {
  // A list of times is the command line's list: one parser for both.
  const std::string text =
      py::isinstance<py::str>(value) ? value.cast<std::string>() : parameter_text(reals_argument(value, name));
  return as_usage(name, [&] { return hks_options_from_string(text); });
}

std::string path_argument(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) && !py::hasattr(value, "__fspath__"))
    throw UsageError(what + ": expected a file path, not " + type_name(value));
  // The bytes the system takes (os.fsencode), so that a str holding
  // os.fsdecode's escapes of undecodable bytes is read as those bytes.
  const std::string path = py::module_::import("os").attr("fsencode")(value).cast<py::bytes>();
  if (path.empty()) throw UsageError(what + ": the path is empty");
  const auto shown = [&] { return py::repr(py::bytes(path)).cast<std::string>(); };
  if (path.find('\0') != std::string::npos)
    throw InvalidInput(what + ": the path " + shown() + " holds a NUL byte, which no file name can");
  // Paths go back to Python as str (messages, results, warnings): they must decode.
  if (PyObject* text = PyUnicode_DecodeUTF8(path.data(), static_cast<Py_ssize_t>(path.size()), "strict")) {
    Py_DECREF(text);
  } else {
    PyErr_Clear();
    throw InvalidInput(what + ": the path " + shown() +
                       " is not UTF-8, which the module's messages and results need (rename the file, or use the "
                       "command line, which takes any name)");
  }
  return path;
}

MeshArgument mesh_argument(const py::handle& mesh) {
  MeshArgument argument;
  if (py::isinstance<py::str>(mesh) || py::isinstance<py::bytes>(mesh) || py::hasattr(mesh, "__fspath__")) {
    argument.path = path_argument(mesh, "mesh");
    return argument;
  }
  if ((py::isinstance<py::tuple>(mesh) || py::isinstance<py::list>(mesh)) && py::len(mesh) == 2) {
    const auto pair = py::reinterpret_borrow<py::sequence>(mesh);
    argument.mesh.V = vertices_of(pair[0]);
    argument.mesh.F = faces_of(pair[1], argument.mesh.V.rows());
    return argument;
  }
  throw UsageError("mesh: expected a file path or a (V, F) pair of arrays, not " + type_name(mesh));
}

TriMesh raw_mesh(const MeshArgument& mesh) {
  if (!mesh.from_file()) return mesh.mesh;
  return with_file(mesh.path, [&] { return read_mesh(mesh.path); });
}

long long int_argument(const py::handle& value, const std::string& name, long long lo, long long hi) {
  if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
    throw UsageError(name + ": expected an integer, not " + type_name(value));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long n = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (n == -1 && PyErr_Occurred()) throw py::error_already_set();
  if (overflow != 0 || n < lo || n > hi)
    throw UsageError(name + ": " + py::str(value).cast<std::string>() + " is not in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return n;
}

bool bool_argument(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::bool_>(value)) throw UsageError(name + ": expected True or False, not " + type_name(value));
  return value.cast<bool>();
}

std::string string_argument(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::str>(value)) throw UsageError(name + ": expected a name (str), not " + type_name(value));
  return value.cast<std::string>();
}

void Keywords::add_descriptor(DescriptorOptions& options) { add_parameters(options); }

void Keywords::add_intake(IntakeOptions& options) { add_parameters(options); }

void Keywords::add_threads(int& threads) {
  add("threads",
      [&threads](const py::handle& v) { threads = static_cast<int>(int_argument(v, "threads", 0, kMaxThreads)); });
}

std::vector<std::string> Keywords::names() const {
  std::vector<std::string> out;
  for (const auto& [name, set] : setters_) out.push_back(name);
  return out;
}

void Keywords::apply(const py::kwargs& kwargs) const {
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    const auto it = setters_.find(name);
    if (it == setters_.end()) {
      std::string known;
      for (const auto& [n, set] : setters_) known += (known.empty() ? "" : ", ") + n;
      throw UsageError(function_ + ": unknown option '" + name + "' (it takes " + known + ")");
    }
    it->second(value);
  }
}

DescriptorOptions checked(const DescriptorOptions& options) {
  try {
    options.validate();
  } catch (const InvalidInput& e) {
    throw UsageError(e.what());
  }
  return options;
}

py::array float_array(const cv::Mat& matrix) {
  if (matrix.type() != CV_32FC1 || !matrix.isContinuous())
    throw Error("internal error: a descriptor that is not a continuous CV_32FC1 matrix");
  auto* owned = new cv::Mat(matrix);
  const py::capsule keep(owned, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array_t<float>({static_cast<py::ssize_t>(owned->rows), static_cast<py::ssize_t>(owned->cols)},
                            {static_cast<py::ssize_t>(owned->step[0]), static_cast<py::ssize_t>(sizeof(float))},
                            owned->ptr<float>(), keep);
}

void warn_repairs(const std::string& name, const std::vector<std::string>& notes) {
  for (const std::string& note : notes)
    if (PyErr_WarnEx(repair_warning, (name + ": " + note).c_str(), 1) != 0) throw py::error_already_set();
}

}  // namespace isc::python
