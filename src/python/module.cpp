// The compiled part of the Python package `isc` (isc/_isc): the library's
// stages on NumPy arrays, with the command line's option names and
// defaults. isc/__init__.py adds what is plain Python (the default bank,
// SciPy matrices). Every computation runs with the GIL released; results
// are the command line's, bit for bit.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "batch.h"
#include "describing.h"
#include "interrupts.h"
#include "isc/classify/classify.h"
#include "isc/classify/distance.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"
#include "isc/core/version.h"
#include "isc/correspondence/dense_map.h"
#include "isc/descriptor/describe_file.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/intake.h"
#include "isc/pipeline/bank_conformance.h"
#include "isc/pipeline/scoring.h"
#include "isc/spectral/laplacian.h"
#include "isc/spectral/mesh_hks.h"

namespace isc::python {

namespace {

/// (V, F) of a mesh, moved into NumPy arrays without a copy: V float64
/// (n, 3), F int32 (m, 3), both in Fortran order.
py::tuple mesh_tuple(TriMesh mesh) { return py::make_tuple(py::cast(std::move(mesh.V)), py::cast(std::move(mesh.F))); }

py::tuple read_mesh_py(const py::object& path) {
  const std::string file = path_argument(path, "path");
  TriMesh mesh =
      without_gil(file, [&](const RepairNotes&) { return with_file(file, [&] { return read_mesh(file); }); });
  return mesh_tuple(std::move(mesh));
}

/// The intake of the command line: a file's, or that of the arrays.
TriMesh intake(const MeshArgument& mesh, const IntakeOptions& options, const RepairNotes& notes) {
  if (mesh.from_file()) return intake_mesh(mesh.path, options, notes);
  return intake_mesh(mesh.mesh, options, notes);
}

py::tuple simplify_py(const py::object& mesh_object, const py::kwargs& kwargs) {
  IntakeOptions options;
  Keywords keywords("simplify");
  keywords.add_intake(options);
  keywords.apply(kwargs);
  const MeshArgument mesh = mesh_argument(mesh_object);
  TriMesh out = without_gil(mesh.name(), [&](const RepairNotes& notes) { return intake(mesh, options, notes); });
  return mesh_tuple(std::move(out));
}

/// laplacian(): W in CSR form (as CSC of a symmetric matrix) and the mass.
py::tuple laplacian_py(const py::object& mesh_object, const std::string& kind_name) {
  const auto kind = enum_named<LaplacianKind>(kind_name, "kind");
  const MeshArgument mesh = mesh_argument(mesh_object);
  Laplacian L = without_gil(mesh.name(), [&](const RepairNotes&) {
    const TriMesh raw = raw_mesh(mesh);
    return named(mesh, [&] { return laplacian(raw, kind); });
  });
  L.W.makeCompressed();
  const Eigen::Index n = L.W.rows(), nnz = L.W.nonZeros();
  // W is symmetric: its compressed columns are its compressed rows.
  py::array_t<double> data(nnz);
  py::array_t<int> indices(nnz), indptr(n + 1);
  std::copy(L.W.valuePtr(), L.W.valuePtr() + nnz, data.mutable_data());
  std::copy(L.W.innerIndexPtr(), L.W.innerIndexPtr() + nnz, indices.mutable_data());
  std::copy(L.W.outerIndexPtr(), L.W.outerIndexPtr() + n + 1, indptr.mutable_data());
  return py::make_tuple(data, indices, indptr, n, py::cast(std::move(L.M)));
}

py::tuple spectrum_py(const py::object& mesh_object, const py::kwargs& kwargs) {
  MeshSpectrumOptions options;
  Keywords keywords("spectrum");
  keywords.add_parameters(options);
  keywords.apply(kwargs);
  const MeshArgument mesh = mesh_argument(mesh_object);
  Spectrum spectrum = without_gil(mesh.name(), [&](const RepairNotes&) {
    const TriMesh raw = raw_mesh(mesh);
    return named(mesh, [&] { return mesh_spectrum(raw, options); });
  });
  return py::make_tuple(py::cast(std::move(spectrum.values)), py::cast(std::move(spectrum.vectors)));
}

py::tuple hks_py(const py::object& mesh_object, const py::kwargs& kwargs) {
  MeshSpectrumOptions options;
  HksOptions times;
  Keywords keywords("hks");
  keywords.add_parameters(options, /*automatic=*/true);
  keywords.add("times", [&times](const py::handle& v) { times = times_argument(v, "times"); });
  keywords.apply(kwargs);
  if (options.auto_eigenpairs && times.preset == HksPreset::Log)
    throw UsageError("eigenpairs='auto' needs times that do not depend on the spectrum (seed or a list), not log");
  const MeshArgument mesh = mesh_argument(mesh_object);
  MeshHks h = without_gil(mesh.name(), [&](const RepairNotes&) {
    const TriMesh raw = raw_mesh(mesh);
    return named(mesh, [&] { return mesh_hks(raw, options, times); });
  });
  py::array_t<double> t(static_cast<py::ssize_t>(h.times.size()));
  std::copy(h.times.begin(), h.times.end(), t.mutable_data());
  return py::make_tuple(py::cast(std::move(h.signature)), t);
}

py::array describe_py(const py::object& mesh_object, const py::kwargs& kwargs) {
  DescribeArguments a;
  Keywords keywords("describe");
  add_describe_keywords(keywords, a);
  keywords.apply(kwargs);
  a.descriptor = checked(a.descriptor);
  const MeshArgument mesh = mesh_argument(mesh_object);
  const FileDescriptor d =
      without_gil(mesh.name(), [&](const RepairNotes& notes) { return describe_argument(mesh, a, notes); });
  return float_array(d.descriptor.matrix);
}

py::array read_descriptor_py(const py::object& path) {
  const std::string file = path_argument(path, "path");
  const DescriptorRecord record = without_gil(file, [&](const RepairNotes&) { return read_descriptor(file); });
  return float_array(record.descriptor.matrix);
}

/// A template bank read once, to classify many meshes with.
class Bank {
 public:
  explicit Bank(const py::object& path) : path_(path_argument(path, "path")) {
    bank_ = without_gil(path_, [&](const RepairNotes&) { return read_bank(path_); });
  }

  const std::string& path() const { return path_; }
  const TemplateBank& bank() const { return bank_; }

  py::dict options() const {
    py::dict out;
    for (const auto& [name, value] : option_items(bank_.options)) out[py::str(name)] = value;
    return out;
  }

  py::dict classify(const py::object& mesh_object, const py::object& metric, const py::object& by,
                    const py::kwargs& kwargs) const {
    DescribeArguments a;
    Keywords keywords("Bank.classify");
    keywords.add_intake(a.intake);  // vertices: the bank's (conform_to_bank)
    keywords.add_threads(a.threads);
    add_cache(keywords, a.cache);
    keywords.apply(kwargs);
    // Queries are prepared and described like the templates, as
    // `isc classify` has them.
    a.descriptor = bank_.options;
    const QueryScoring scoring = conformed_scoring(a.intake, kwargs.contains("vertices"), metric, by);
    const int points = scoring.points;
    const ScoringMethod method = scoring.by;
    const std::vector<MatchMetric>& metrics = scoring.metrics;
    if (const std::string why = point_rows_unavailable(bank_.options, points); !why.empty())
      throw UsageError(path_ + ": " + why);

    const MeshArgument mesh = mesh_argument(mesh_object);
    const auto results = without_gil(mesh.name(), [&](const RepairNotes& notes) {
      const FileDescriptor d = describe_argument(mesh, a, notes);
      const cv::Mat rows = matching_rows(d.sampling_rows, points);
      return named(mesh, [&] {
        return classify_query(bank_, method, metrics, d.descriptor.matrix, rows, d.descriptor.global, a.threads);
      });
    });
    py::dict predictions;
    for (const auto& [name, p] : results) {
      py::dict one;
      one["class"] = bank_.classes[static_cast<std::size_t>(p.label)];
      one["score"] = p.score;
      if (name == kFusedName) one["unknown"] = p.unknown;
      predictions[py::str(name)] = one;
    }
    py::dict out;
    out["file"] = mesh.name();
    out["predictions"] = predictions;
    return out;
  }

 private:
  /// The pipeline's conform_to_bank and query_scoring for a query of
  /// `intake`, their errors in Python's terms.
  QueryScoring conformed_scoring(IntakeOptions& intake, bool vertices_given, const py::object& metric,
                                 const py::object& by) const {
    try {
      conform_to_bank(bank_, vertices_given ? std::vector<std::string>{"vertices"} : std::vector<std::string>{},
                      bank_.options, intake);
    } catch (const BankConformanceError& e) {
      throw UsageError(path_ + ": " + e.what());
    }
    // by and metric as the scoring table has them (metric also "all").
    ScoringOptions asked;
    Keywords keywords("Bank.classify");
    keywords.add_parameters(asked, /*automatic=*/true);
    const auto apply = [&keywords](const char* name, const py::object& value) {
      py::kwargs one;
      one[name] = value;
      keywords.apply(one);
    };
    std::optional<ScoringMethod> method;
    if (!by.is_none()) {
      apply("by", by);
      method = asked.by;
    }
    // The metric's name is read once it is known to go with the method.
    std::optional<std::vector<MatchMetric>> metrics;
    if (!metric.is_none()) metrics.emplace();
    QueryScoring scoring;
    try {
      scoring = query_scoring(bank_, method, metrics);
    } catch (const ScoringConflict&) {
      throw UsageError("metric goes with by='template'");
    } catch (const ScoringUnavailable& e) {
      throw UsageError(path_ + ": " + e.what());
    }
    if (!metric.is_none()) {
      apply("metric", metric);
      scoring.metrics = asked.metrics();
    }
    return scoring;
  }

  std::string path_;
  TemplateBank bank_;
};

/// The dense shape of a mesh argument, as `isc match` makes it.
DenseShape dense_argument(const MeshArgument& mesh, const IntakeOptions& intake, const DenseMatchOptions& options,
                          const RepairNotes& notes) {
  if (mesh.from_file()) return read_dense_shape(mesh.path, intake, options, notes);
  return dense_shape(mesh.mesh, intake_mesh(mesh.mesh, intake, notes), options);
}

py::tuple match_py(const py::object& a_object, const py::object& b_object, const py::kwargs& kwargs) {
  IntakeOptions intake;
  DenseMatchOptions options;
  int threads = 0;
  Keywords keywords("match");
  keywords.add_intake(intake);
  keywords.add_threads(threads);
  keywords.add_parameters(options);
  keywords.apply(kwargs);
  checked_options(options);
  const MeshArgument a = mesh_argument(a_object), b = mesh_argument(b_object);
  // Each mesh's repairs are named for it.
  std::vector<std::string> notes_b;
  DenseMap map = without_gil(a.name(), [&](const RepairNotes& notes_a) {
    const DenseShape sa = dense_argument(a, intake, options, notes_a);
    const DenseShape sb =
        dense_argument(b, intake, options, [&notes_b](const std::string& note) { notes_b.push_back(note); });
    return dense_match(sa, sb, options, threads);
  });
  warn_repairs(b.name(), notes_b);
  const auto n = static_cast<py::ssize_t>(map.target.size());
  py::array_t<long long> pairs({n, py::ssize_t{2}});
  auto view = pairs.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    view(i, 0) = i;
    view(i, 1) = map.target[static_cast<std::size_t>(i)];
  }
  py::array_t<double> costs(n);
  std::copy(map.cost.begin(), map.cost.end(), costs.mutable_data());
  return py::make_tuple(pairs, costs);
}

/// Options' table as Python sees it: per parameter (keyword, min, max),
/// min > max where it has no range of its own.
template <typename Options>
py::list parameter_table() {
  py::list out;
  visit_parameters<Options>([&out](const auto& p) { out.append(py::make_tuple(underscored(p.name), p.min, p.max)); });
  return out;
}

}  // namespace

/// The tables of the option families the functions take (isc._isc._parameters).
py::dict parameter_tables() {
  py::dict out;
  out["intake"] = parameter_table<IntakeOptions>();
  out["descriptor"] = parameter_table<DescriptorOptions>();
  out["spectral"] = parameter_table<MeshSpectrumOptions>();
  out["dense_match"] = parameter_table<DenseMatchOptions>();
  out["bank"] = parameter_table<BankSettings>();
  out["scoring"] = parameter_table<ScoringOptions>();
  return out;
}

}  // namespace isc::python

PYBIND11_MODULE(_isc, m) {
  namespace py = pybind11;
  using namespace isc::python;
  using namespace pybind11::literals;
  m.doc() = "isc: intrinsic shape context (ISC-HKS) descriptors, classification and matching of triangle meshes";
  m.attr("__version__") = isc::version();
  remember_main_thread();  // the thread whose calls Ctrl-C stops (interrupts.h)

  // Every error the library throws on purpose carries one line naming its
  // file; a caller's wrong call is a UsageError, as the command line's exit 2.
  static py::exception<isc::Error> invalid_input(m, "InvalidInput", PyExc_ValueError);
  static py::exception<UsageError> usage_error(m, "UsageError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const isc::Error& e) {
      PyErr_SetString(invalid_input.ptr(), e.what());
    } catch (const UsageError& e) {
      PyErr_SetString(usage_error.ptr(), e.what());
    } catch (const isc::Cancelled&) {
      set_interrupted_error();  // KeyboardInterrupt for Ctrl-C (interrupts.h)
    }
  });
  repair_warning = PyErr_NewExceptionWithDoc("isc.RepairWarning",
                                             "A repair made to a mesh as it was taken in (merged duplicate vertices, "
                                             "a dropped component, ...): the command line's warnings.",
                                             PyExc_UserWarning, nullptr);
  m.attr("RepairWarning") = py::handle(repair_warning);

  m.def("read_mesh", &read_mesh_py, "path"_a,
        "(V, F) of a mesh file (.off, .ply, .obj, .stl) as read, before any repair: V float64 (n, 3), F int32 (m, 3).");
  // Defaults in the docstrings are the option structs' (their tables' members).
  const isc::MeshSpectrumOptions spectral;
  const std::string spectral_defaults = "eigenpairs (" + std::to_string(spectral.spectrum.k) + "), laplacian ('" +
                                        isc::to_string(spectral.laplacian) + "'), solver ('" +
                                        isc::to_string(spectral.spectrum.solver) + "')";
  m.def("simplify", &simplify_py, "mesh"_a,
        ("The command line's intake: read, check and repair, resample to `vertices` (default " +
         std::to_string(isc::IntakeOptions{}.vertices) +
         "; 0 keeps the mesh). Options: vertices, strict, max_input_vertices. Returns (V, F).")
            .c_str());
  m.def("_laplacian", &laplacian_py, "mesh"_a, "kind"_a = "idt");
  m.def("spectrum", &spectrum_py, "mesh"_a,
        ("The k lowest eigenpairs of W phi = lambda M phi on the mesh as given: (values (k,), vectors (n, k), "
         "M-orthonormal). Options: " +
         spectral_defaults + ".")
            .c_str());
  m.def("hks", &hks_py, "mesh"_a,
        ("The heat kernel signature on the mesh as given: (signature (n, T), times (T,)). Options: times ('log', "
         "'seed', 'log:N' or a list), " +
         spectral_defaults + " (eigenpairs also 'auto').")
            .c_str());
  m.def("describe", &describe_py, "mesh"_a,
        "The ISC-HKS descriptor, float32 (rows, cols): the bytes `isc describe` writes. Options: those of `isc "
        "describe`, underscored (samples, radii, angular_bins, order, ...), vertices, strict, max_input_vertices, "
        "threads (0: one per core) and cache (a folder; paths only).");
  m.def("read_descriptor", &read_descriptor_py, "path"_a,
        "The matrix of a descriptor file that `isc describe` wrote (.yml.gz), float32 (rows, cols).");
  m.def("match", &match_py, "a"_a, "b"_a,
        "Dense correspondence by functional maps, as `isc match`: (pairs (n, 2) int64, costs (n,)), one row per "
        "input vertex of a, in order: (a vertex, its image in b). Options: basis, select_at, zoomout_to, "
        "zoomout_step, orientation_weight, vertices, strict, max_input_vertices, threads.");

  add_batch_functions(m);
  m.attr("_parameters") = parameter_tables();

  py::class_<Bank>(m, "_Bank")
      .def(py::init<const py::object&>(), "path"_a)
      .def_property_readonly("path", &Bank::path)
      .def_property_readonly("classes", [](const Bank& b) { return b.bank().classes; })
      .def_property_readonly("vertices", [](const Bank& b) { return b.bank().vertices; })
      .def_property_readonly("options", &Bank::options)
      .def_property_readonly("templates", [](const Bank& b) { return b.bank().templates.size(); })
      .def_property_readonly("points", [](const Bank& b) { return b.bank().settings.points; })
      .def_property_readonly("has_global", [](const Bank& b) { return b.bank().has_global(); })
      .def("classify", &Bank::classify, "mesh"_a, "metric"_a = py::none(), "by"_a = py::none(),
           "The class of a mesh, as `isc classify --json` gives it: {'file', 'predictions': {method: {'class', "
           "'score'[, 'unknown']}}}. by: 'template', 'matching' or 'fused' (default: fused when the bank has "
           "global descriptors); metric: a cv::matchTemplate metric or 'all' (with by='template'). Options: "
           "vertices (the bank's; another is refused), strict, max_input_vertices, threads, cache.");
}
