#include "batch.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <climits>
#include <cstring>
#include <string>
#include <vector>

#include "arguments.h"
#include "describing.h"
#include "isc/classify/template_bank.h"
#include "isc/io/manifest.h"
#include "isc/pipeline/bank_assembly.h"
#include "isc/pipeline/output_check.h"

namespace isc::python {

namespace {

using namespace pybind11::literals;

/// (entries [(file, class, line)], classes): read_manifest and
/// manifest_classes, the files resolved against the manifest's folder.
py::tuple read_manifest_py(const py::object& manifest) {
  const std::string path = path_argument(manifest, "manifest");
  std::vector<ManifestEntry> entries = without_gil(path, [&](const RepairNotes&) { return read_manifest(path); });
  py::list rows;
  for (const auto& e : entries) rows.append(py::make_tuple(e.file, e.label, e.line));
  return py::make_tuple(rows, manifest_classes(entries));
}

/// A float32 (rows, cols) array as a matrix of its own.
cv::Mat matrix_of(const py::handle& value, const std::string& what) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2) throw UsageError(what + ": expected a float32 array of shape (rows, cols)");
  cv::Mat m(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_32FC1);
  if (!m.empty()) std::memcpy(m.data, a.data(), m.total() * sizeof(float));
  return m;
}

std::vector<float> floats_of(const py::handle& value) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1) throw UsageError("global descriptor: expected a float32 array of one dimension");
  return std::vector<float>(a.data(), a.data() + a.size());
}

py::array floats_array(const std::vector<float>& values) {
  py::array_t<float> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// One member as build-bank describes it: (descriptor, point rows or None,
/// Shape-DNA, shell harmonics), every part plain arrays so that it pickles.
py::tuple describe_member_py(const py::object& mesh_object, int points, const py::kwargs& kwargs) {
  DescribeArguments a;
  Keywords keywords("describe member");
  add_describe_keywords(keywords, a);
  keywords.apply(kwargs);
  a.descriptor = checked(a.descriptor);
  if (const std::string why = point_rows_unavailable(a.descriptor, points); !why.empty()) throw UsageError(why);
  const MeshArgument mesh = mesh_argument(mesh_object);
  const FileDescriptor d =
      without_gil(mesh.name(), [&](const RepairNotes& notes) { return describe_argument(mesh, a, notes); });
  const py::object rows =
      points > 0 ? py::object(float_array(matching_rows(d.sampling_rows, points))) : py::object(py::none());
  return py::make_tuple(float_array(d.descriptor.matrix), rows, floats_array(d.descriptor.global.shape_dna),
                        floats_array(d.descriptor.global.harmonics));
}

/// The bank settings given in `given` (for_each_bank_parameter's keywords),
/// the points, when not given, resolved for the descriptor options `a`.
BankSettings bank_settings(const py::dict& given, const DescribeArguments& a) {
  BankSettings settings;
  Keywords keywords("build_bank");
  keywords.add_parameters(settings);
  keywords.apply(py::reinterpret_borrow<py::kwargs>(given));
  return with_default_points(settings, given.contains("points"), checked(a.descriptor));
}

/// The points build-bank keeps with these settings and descriptor options
/// (default_bank_points when not given: 30, or every sample when there are
/// fewer); refuses bad settings before any mesh is described.
int bank_points_py(const py::dict& settings, const py::kwargs& kwargs) {
  DescribeArguments a;
  Keywords keywords("build_bank");
  add_describe_keywords(keywords, a);
  keywords.apply(kwargs);
  return bank_settings(settings, a).points;
}

/// The gathered members [(source, label, described)] as the pipeline's.
std::vector<LabelledDescriptor> members_of(const py::list& members) {
  std::vector<LabelledDescriptor> items;
  for (const py::handle member : members) {
    const auto t = member.cast<py::tuple>();
    const auto described = t[2].cast<py::tuple>();
    LabelledDescriptor item;
    item.source = t[0].cast<std::string>();
    item.label = t[1].cast<int>();
    item.matrix = matrix_of(described[0], item.source);
    if (!described[1].is_none()) item.points = matrix_of(described[1], item.source);
    item.global.shape_dna = floats_of(described[2]);
    item.global.harmonics = floats_of(described[3]);
    items.push_back(std::move(item));
  }
  return items;
}

/// check_bank_members, its refusals worded for build_bank's keywords.
void check_members(const std::string& manifest, const BankMembers& members, bool skip_failed) {
  try {
    check_bank_members(manifest, members, skip_failed);
  } catch (const EveryMeshFailed& e) {
    if (e.single) throw;
    throw InvalidInput(std::string(e.what()) + " (first: " + e.first_error + ")");
  } catch (const SomeMeshesFailed& e) {
    throw InvalidInput(std::string(e.what()) + " (skip_failed=True builds it from the others; first: " + e.first_error +
                       ")");
  }
}

/// build-bank's protocol (bank_assembly.h) on the gathered members of
/// `manifest` [(source, label, described)] and the failures (`errors`, of
/// `listed` rows), with the bank settings `given` (for_each_bank_parameter's
/// keywords): refused as build-bank refuses it, else each failure a
/// UserWarning "<error> (left out of the bank)" and the bank built and
/// written as build-bank writes it; returns (classes, templates).
py::tuple write_bank_py(const py::object& out, const py::object& manifest_path, const std::vector<std::string>& classes,
                        const py::list& members, const std::vector<std::string>& errors, std::size_t listed,
                        const py::dict& given, const std::string& format, bool skip_failed, const py::kwargs& kwargs) {
  const std::string path = path_argument(out, "out"), manifest = path_argument(manifest_path, "manifest");
  DescribeArguments a;
  Keywords keywords("build_bank");
  add_describe_keywords(keywords, a);
  keywords.apply(kwargs);
  a.descriptor = checked(a.descriptor);
  const BankSettings settings = bank_settings(given, a);
  const BankFormat bank_format =
      format == "auto" ? bank_format_for(path) : enum_named<BankFormat>(format, "format", " (or auto)");
  BankMembers gathered;
  gathered.classes = classes;
  gathered.members = members_of(members);
  gathered.errors = errors;
  gathered.listed = listed;
  check_members(manifest, gathered, skip_failed);
  for (const std::string& error : errors)  // stack level 2: build_bank's caller
    if (PyErr_WarnEx(PyExc_UserWarning, (error + " (left out of the bank)").c_str(), 2) != 0)
      throw py::error_already_set();
  const TemplateBank bank = without_gil(path, [&](const RepairNotes&) {
    TemplateBank built = assemble_bank(gathered, a.descriptor, a.intake.vertices, settings, a.threads);
    write_bank(path, built, bank_format);
    return built;
  });
  return py::make_tuple(bank.classes.size(), bank.templates.size());
}

/// check_outputs: the outputs [(name, path)] can be written and none is
/// one of `inputs`, by any path or link; a conflict is a UsageError.
void check_outputs_py(const py::list& outputs, const py::list& inputs) {
  std::vector<std::pair<std::string, std::string>> named;
  for (const py::handle output : outputs) {
    const auto t = output.cast<py::tuple>();
    named.emplace_back(t[0].cast<std::string>(), path_argument(t[1], t[0].cast<std::string>()));
  }
  std::vector<std::string> read;
  for (const py::handle input : inputs) read.push_back(path_argument(input, "input"));
  without_gil(named.empty() ? std::string() : named.front().second, [&](const RepairNotes&) {
    try {
      check_outputs(named, read);
    } catch (const OutputConflict& e) {
      if (e.kind == OutputConflict::Kind::IsInput)
        throw UsageError(e.name + " " + e.path + " is an input of this call: it would be overwritten");
      throw UsageError(e.other + " and " + e.name + " name the same file " + e.path);
    }
    return 0;
  });
}

}  // namespace

void add_batch_functions(py::module_& m) {
  m.def("_read_manifest", &read_manifest_py, "manifest"_a);
  m.def("_describe_member", &describe_member_py, "mesh"_a, "points"_a = 0);
  m.def("_bank_points", &bank_points_py, "settings"_a);
  m.def("_write_bank", &write_bank_py, "out"_a, "manifest"_a, "classes"_a, "members"_a, "errors"_a, "listed"_a,
        "settings"_a, "format"_a, "skip_failed"_a);
  m.def("_check_outputs", &check_outputs_py, "outputs"_a, "inputs"_a);
  // The keywords of the bank settings, which build_bank takes beside the describe options.
  BankSettings settings;
  Keywords keywords("build_bank");
  keywords.add_parameters(settings);
  m.attr("_bank_keywords") = keywords.names();
}

}  // namespace isc::python
