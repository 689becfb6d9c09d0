// isc hks MESH -o OUT.ply [--csv OUT.csv]: the heat kernel signature as a
// colour-coded mesh (blue → green → yellow → red) and as a matrix.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "common.h"
#include "isc/core/atomic_file.h"
#include "isc/io/mesh_io.h"
#include "isc/report/colormap.h"

namespace isc::cli {

namespace {
struct HksCommandOptions {
  std::string mesh;
  std::string output;
  std::string csv;
  std::string times = "log";
  MeshOptions intake;
  MeshSpectrumOptions spectral;
};

void write_csv(const std::string& path, const std::vector<double>& times, const Eigen::MatrixXd& h) {
  write_atomically(path, [&](std::ostream& out) {
    out << "vertex";
    char buf[64];
    for (double t : times) {
      std::snprintf(buf, sizeof buf, ",%.9g", t);
      out << buf;
    }
    out << '\n';
    for (Eigen::Index i = 0; i < h.rows(); ++i) {
      out << i;
      for (Eigen::Index j = 0; j < h.cols(); ++j) {
        std::snprintf(buf, sizeof buf, ",%.9g", h(i, j));
        out << buf;
      }
      out << '\n';
    }
  });
}

void run_hks(const HksCommandOptions& o) {
  // Refuse bad arguments before the expensive part.
  if (mesh_format_from_path(o.output) != MeshFormat::Ply)
    throw InvalidInput(o.output + ": the coloured mesh must be a .ply file");
  check_outputs({{"-o", o.output}, {"--csv", o.csv}}, {o.mesh});
  const HksOptions hks_options = hks_options_from_string(o.times);
  const bool auto_k = o.spectral.auto_eigenpairs;
  if (auto_k && hks_options.preset == HksPreset::Log)
    throw UsageError("-k auto needs times that do not depend on the spectrum (seed or a list), not log");
  const TriMesh mesh = prepare_mesh(o.mesh, o.intake);
  const MeshHks signature = with_file(o.mesh, "computing its heat kernel signature",
                                      [&] { return mesh_hks(mesh, checked_options(o.spectral), hks_options); });
  if (auto_k) std::cerr << "isc: -k auto chose k = " << signature.spectrum.values.size() << '\n';
  const std::vector<double>& times = signature.times;
  const Eigen::MatrixXd& h = signature.signature;
  const RgbColors colors = blue_green_yellow_red(hks_mean_normalized(h));
  // Both files appear together or not at all.
  AtomicFile ply(o.output);
  ply.fill([&](const std::string& temp) { write_mesh(temp, mesh, &colors); });
  std::optional<AtomicFile> csv;
  if (!o.csv.empty()) {
    csv.emplace(o.csv);
    csv->fill([&](const std::string& temp) { write_csv(temp, times, h); });
  }
  commit_together(csv ? std::vector<AtomicFile*>{&ply, &*csv} : std::vector<AtomicFile*>{&ply});
  std::ostringstream line;
  line << "wrote " << o.output << " (" << mesh.V.rows() << " vertices, " << times.size() << " times)";
  report(line.str());
}

}  // namespace

Command make_hks_command(CLI::App& parent) {
  auto options = std::make_shared<HksCommandOptions>();
  CLI::App* app = parent.add_subcommand(
      "hks", "Heat kernel signature: a PLY coloured by the time-averaged normalized HKS, and the HKS matrix");
  app->add_option("mesh", options->mesh, "Mesh file (.off, .ply, .obj, .stl)")->required();
  app->add_option("-o,--output", options->output, "Coloured mesh to write (.ply)")->required();
  app->add_option("--csv", options->csv,
                  "Also write the HKS matrix as CSV: header 'vertex,t1,t2,...', one row per vertex");
  app->add_option("--times", options->times,
                  "Diffusion times: seed (t = 100..1000, columns scaled to [0,1]; meant for the graph "
                  "Laplacians), log (100 log-spaced times from the spectrum, heat-trace scaled; any "
                  "Laplacian and scale), or a list t1,t2,...")
      ->capture_default_str();
  add_mesh_options(*app, options->intake);
  add_spectral_options(*app, options->spectral, /*automatic=*/true);
  return {app, [options] { run_hks(*options); }};
}

}  // namespace isc::cli
