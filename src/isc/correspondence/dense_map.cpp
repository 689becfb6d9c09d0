#include "isc/correspondence/dense_map.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <type_traits>

#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/correspondence/correspondence.h"
#include "isc/fmap/operators.h"
#include "isc/io/mesh_io.h"

namespace isc {

namespace {

/// A number as reports show it (an ostream's default: "1", "0.5").
template <typename T>
std::string number_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void check_range(const char* name, double value, long long lo, long long hi) {
  if (value < static_cast<double>(lo) || value > static_cast<double>(hi) || value != value)
    throw InvalidInput(std::string(name) + " " + number_text(value) + " is not in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
}

}  // namespace

void DenseMatchOptions::validate() const {
  for_each_dense_match_parameter([this](const auto& p) {
    const auto& value = value_of(*this, p);
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      check_range(p.name, value, p.min, p.max);
    } else {
      if (value.empty()) throw InvalidInput(std::string(p.name) + ": no basis size given");
      for (const int k : value) check_range(p.name, k, p.min, p.max);
    }
  });
  if (select_at > zoomout.to)
    throw InvalidInput("select-at " + std::to_string(select_at) + " is beyond zoomout-to " +
                       std::to_string(zoomout.to));
  for (const int k : bases)
    if (k > select_at)
      throw InvalidInput("basis " + std::to_string(k) + " is beyond select-at " + std::to_string(select_at) +
                         " (every candidate is refined to that size before they are compared)");
}

std::string to_string(const DenseMatchOptions& options) {
  std::string out;
  for_each_dense_match_parameter([&](const auto& p) {
    const auto& value = value_of(options, p);
    out += (out.empty() ? "" : " ") + std::string(p.key) + "=";
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      out += number_text(value);
    } else {
      for (std::size_t i = 0; i < value.size(); ++i) out += (i ? "," : "") + std::to_string(value[i]);
    }
    if (std::string(p.name) == "select-at")
      out += " probes=wks:" + std::to_string(options.fmap.probes.energies) + "/" +
             std::to_string(options.fmap.probes.stride);
  });
  return out;
}

DenseShape dense_shape(TriMesh input, TriMesh mesh, const DenseMatchOptions& options) {
  DenseShape shape;
  shape.input = std::move(input);
  shape.mesh = std::move(mesh);
  // As many eigenpairs as the steps use; a small mesh has fewer than that:
  // take what it has.
  SpectralShapeOptions spectral = options.spectral;
  spectral.eigenpairs = std::max({spectral.eigenpairs, options.zoomout.to, options.fmap.probes.eigenpairs});
  spectral.eigenpairs = std::min<int>(spectral.eigenpairs, static_cast<int>(shape.mesh.V.rows()) - 1);
  shape.spectral = spectral_shape(shape.mesh, spectral);
  check_cancelled();
  ProbeOptions probes = options.fmap.probes;
  probes.eigenpairs = std::min<int>(probes.eigenpairs, static_cast<int>(shape.spectral.basis.cols()));
  shape.probes = probe_functions(shape.spectral, probes);
  shape.mesh_of_input = nearest_vertices(shape.input.V, shape.mesh.V);
  shape.input_of_mesh = nearest_vertices(shape.mesh.V, shape.input.V);
  return shape;
}

DenseShape read_dense_shape(const std::string& path, const IntakeOptions& intake, const DenseMatchOptions& options,
                            const RepairNotes& notes) {
  DenseShape shape;
  with_file(path, "preparing it for matching", [&] {
    TriMesh input = read_mesh(path);
    TriMesh mesh = intake_mesh(input, intake, notes);
    shape = dense_shape(std::move(input), std::move(mesh), options);
  });
  shape.path = path;
  return shape;
}

double laplacian_defect(const Eigen::MatrixXd& C, const SpectralShape& a, const SpectralShape& b) {
  if (C.rows() > a.values.size() || C.cols() > b.values.size())
    throw InvalidInput("laplacian defect: a " + std::to_string(C.rows()) + " by " + std::to_string(C.cols()) +
                       " map for spectra of " + std::to_string(a.values.size()) + " and " +
                       std::to_string(b.values.size()));
  double defect = 0.0;
  for (Eigen::Index j = 0; j < C.cols(); ++j)
    for (Eigen::Index i = 0; i < C.rows(); ++i) {
      const double d = a.values[i] - b.values[j];
      defect += C(i, j) * C(i, j) * d * d;
    }
  return defect;
}

DenseMap dense_match(const DenseShape& a, const DenseShape& b, const DenseMatchOptions& options, int threads) {
  DenseMap out;
  with_file(a.path, "matching it", [&] {
    options.validate();
    // Sizes beyond a small mesh's basis shrink to what it has.
    const int available = static_cast<int>(std::min(a.spectral.basis.cols(), b.spectral.basis.cols()));
    ZoomOutOptions last_options = options.zoomout, to_selection = options.zoomout;
    last_options.to = std::min(options.zoomout.to, available);
    to_selection.to = std::min(options.select_at, last_options.to);
    std::vector<Eigen::MatrixXd> refined(options.bases.size());
    out.defects.assign(options.bases.size(), 0.0);
    parallel_for(options.bases.size(), threads, [&](std::size_t c) {
      FunctionalMapOptions fmap = options.fmap;
      fmap.basis = std::min(options.bases[c], to_selection.to);
      const Eigen::MatrixXd initial = functional_map(a.spectral, b.spectral, a.probes, b.probes, fmap);
      refined[c] = zoomout(initial, a.spectral, b.spectral, to_selection, 1).map;
      out.defects[c] = laplacian_defect(refined[c], a.spectral, b.spectral);
    });
    std::size_t best = 0;
    for (std::size_t c = 1; c < refined.size(); ++c)
      if (out.defects[c] < out.defects[best]) best = c;
    out.basis = options.bases[best];
    check_cancelled();
    ZoomOutResult last = zoomout(refined[best], a.spectral, b.spectral, last_options, threads);
    out.fmap = std::move(last.map);
    out.points = std::move(last.points);
  });
  out.target.resize(a.mesh_of_input.size());
  out.cost.resize(a.mesh_of_input.size());
  for (std::size_t i = 0; i < a.mesh_of_input.size(); ++i) {
    const auto v = static_cast<std::size_t>(a.mesh_of_input[i]);
    out.target[i] = b.input_of_mesh[static_cast<std::size_t>(out.points.target[v])];
    out.cost[i] = out.points.distance[v];
  }
  return out;
}

PairScore score_dense_map(const DenseShape& a, const DenseShape& b, const DenseMap& map, std::size_t samples,
                          unsigned long long seed) {
  if (a.input.V.rows() != b.input.V.rows())
    throw InvalidInput(b.path + ": has " + std::to_string(b.input.V.rows()) + " vertices and " + a.path + " " +
                       std::to_string(a.input.V.rows()) + " (classes must share their vertex numbering)");
  const auto n = static_cast<int>(a.input.V.rows());
  std::vector<int> chosen;
  if (samples > 0 && samples < static_cast<std::size_t>(n)) {
    const std::vector<int> order = seeded_permutation(n, seed);
    chosen.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(samples));
    std::sort(chosen.begin(), chosen.end());
  } else {
    chosen.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) chosen[static_cast<std::size_t>(i)] = i;
  }
  std::vector<int> matched, truth;
  for (const int i : chosen) {
    matched.push_back(b.mesh_of_input[static_cast<std::size_t>(map.target[static_cast<std::size_t>(i)])]);
    truth.push_back(b.mesh_of_input[static_cast<std::size_t>(i)]);
  }
  return score_matches(b.mesh, matched, truth, seed);
}

}  // namespace isc
