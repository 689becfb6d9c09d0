// isc spectrum MESH: the low spectrum of a Laplace–Beltrami operator.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.h"

namespace isc::cli {

namespace {
struct SpectrumCommandOptions {
  std::string mesh;
  MeshOptions intake;
  MeshSpectrumOptions spectral;
  bool json = false;
};

void run_spectrum(const SpectrumCommandOptions& o) {
  const TriMesh mesh = prepare_mesh(o.mesh, o.intake);
  const Spectrum s =
      with_file(o.mesh, "computing its spectrum", [&] { return mesh_spectrum(mesh, checked_options(o.spectral)); });
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.mesh;
    j["vertices"] = mesh.V.rows();
    j["laplacian"] = to_string(o.spectral.laplacian);
    j["solver"] = to_string(o.spectral.spectrum.solver);
    j["eigenvalues"] = std::vector<double>(s.values.data(), s.values.data() + s.values.size());
    print_json(j);
  } else {
    for (Eigen::Index i = 0; i < s.values.size(); ++i) std::printf("%.17g\n", s.values[i]);
  }
}

}  // namespace

Command make_spectrum_command(CLI::App& parent) {
  auto options = std::make_shared<SpectrumCommandOptions>();
  CLI::App* app =
      parent.add_subcommand("spectrum", "Smallest eigenvalues of the Laplace-Beltrami operator (W phi = lambda M phi)");
  app->add_option("mesh", options->mesh, "Mesh file (.off, .ply, .obj, .stl)")->required();
  add_mesh_options(*app, options->intake);
  add_spectral_options(*app, options->spectral);
  app->add_flag("--json", options->json,
                "Print {\"file\", \"vertices\", \"laplacian\", \"solver\", \"eigenvalues\"} as JSON");
  return {app, [options] { run_spectrum(*options); }};
}

}  // namespace isc::cli
