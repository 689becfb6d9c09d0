// isc simplify MESH -n N -o OUT: resample a mesh to N vertices and write it.

#include <iostream>
#include <sstream>

#include "common.h"
#include "isc/io/mesh_io.h"

namespace isc::cli {

namespace {
struct SimplifyOptions {
  std::string mesh;
  std::string output;
  MeshOptions intake;
};

void run_simplify(const SimplifyOptions& o) {
  mesh_format_from_path(o.output);  // refuse a bad extension or destination before any work
  check_outputs({{"-o", o.output}}, {o.mesh});
  const TriMesh mesh = prepare_mesh(o.mesh, o.intake);
  write_mesh(o.output, mesh);
  std::ostringstream line;
  line << "wrote " << o.output << " (" << mesh.V.rows() << " vertices, " << mesh.F.rows() << " faces)";
  report(line.str());
}

}  // namespace

Command make_simplify_command(CLI::App& parent) {
  auto options = std::make_shared<SimplifyOptions>();
  CLI::App* app = parent.add_subcommand(
      "simplify", "Repair and resample a mesh to a fixed vertex count (CGAL quadric edge collapse)");
  app->add_option("mesh", options->mesh, "Mesh file (.off, .ply, .obj, .stl)")->required();
  app->add_option("-o,--output", options->output, "Output mesh (.ply, .off or .obj)")->required();
  Binding binding;
  binding.aliases = {{"vertices", "n"}};
  add_mesh_options(*app, options->intake, binding);
  return {app, [options] { run_simplify(*options); }};
}

}  // namespace isc::cli
