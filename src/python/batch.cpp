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

/// build_bank of the gathered members [(source, label, described)] and
/// write_bank, as build-bank does; returns (classes, templates).
py::tuple write_bank_py(const py::object& out, const std::vector<std::string>& classes, const py::list& members,
                        const py::dict& given, const std::string& format, const py::kwargs& kwargs) {
  const std::string path = path_argument(out, "out");
  DescribeArguments a;
  Keywords keywords("build_bank");
  add_describe_keywords(keywords, a);
  keywords.apply(kwargs);
  a.descriptor = checked(a.descriptor);
  const BankSettings settings = bank_settings(given, a);
  const BankFormat bank_format =
      format == "auto" ? bank_format_for(path) : enum_named<BankFormat>(format, "format", " (or auto)");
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
  const TemplateBank bank = without_gil(path, [&](const RepairNotes&) {
    TemplateBank built = build_bank(classes, items, a.descriptor, a.intake.vertices, settings, a.threads);
    write_bank(path, built, bank_format);
    return built;
  });
  return py::make_tuple(bank.classes.size(), bank.templates.size());
}

}  // namespace

void add_batch_functions(py::module_& m) {
  m.def("_read_manifest", &read_manifest_py, "manifest"_a);
  m.def("_describe_member", &describe_member_py, "mesh"_a, "points"_a = 0);
  m.def("_bank_points", &bank_points_py, "settings"_a);
  m.def("_write_bank", &write_bank_py, "out"_a, "classes"_a, "members"_a, "settings"_a, "format"_a);
  // The keywords of the bank settings, which build_bank takes beside the describe options.
  BankSettings settings;
  Keywords keywords("build_bank");
  keywords.add_parameters(settings);
  m.attr("_bank_keywords") = keywords.names();
}

}  // namespace isc::python
