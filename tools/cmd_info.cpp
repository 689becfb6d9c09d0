// isc info MESH [--json]: what the mesh is and what is wrong with it.

#include <iostream>
#include <nlohmann/json.hpp>

#include "common.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"

namespace isc::cli {

namespace {
struct InfoOptions {
  std::string mesh;
  bool json = false;
};

nlohmann::json to_json(const std::string& path, const MeshReport& r) {
  nlohmann::json j;
  j["file"] = path;
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["components"] = r.components;
  j["boundary_loops"] = r.boundary_loops;
  j["boundary_edges"] = r.boundary_edges;
  j["manifold"] = r.manifold();
  j["closed"] = r.closed();
  j["area"] = r.area;
  j["bbox"] = {{"min", {r.bbox_min.x(), r.bbox_min.y(), r.bbox_min.z()}},
               {"max", {r.bbox_max.x(), r.bbox_max.y(), r.bbox_max.z()}}};
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["inconsistent_edges"] = r.inconsistent_edges;
  j["degenerate_faces"] = r.degenerate_faces;
  j["duplicate_faces"] = r.duplicate_faces;
  j["duplicate_vertices"] = r.duplicate_vertices;
  j["isolated_vertices"] = r.isolated_vertices;
  j["nonfinite_vertices"] = r.nonfinite_vertices;
  j["problems"] = r.problems();
  return j;
}

void print_text(const std::string& path, const MeshReport& r) {
  auto yes = [](bool b) { return b ? "yes" : "no"; };
  std::cout << "file:           " << path << '\n'
            << "vertices:       " << r.vertices << '\n'
            << "faces:          " << r.faces << '\n'
            << "components:     " << r.components << '\n'
            << "boundary loops: " << r.boundary_loops << " (" << r.boundary_edges << " edges)\n"
            << "manifold:       " << yes(r.manifold()) << '\n'
            << "closed:         " << yes(r.closed()) << '\n'
            << "area:           " << r.area << '\n'
            << "bounding box:   [" << r.bbox_min.transpose() << "] .. [" << r.bbox_max.transpose() << "]\n";
  const auto problems = r.problems();
  if (problems.empty()) {
    std::cout << "problems:       none\n";
  } else {
    std::cout << "problems:\n";
    for (const auto& p : problems) std::cout << "  - " << p << '\n';
  }
}

void run_info(const InfoOptions& o) {
  MeshReport report;
  with_file(o.mesh, "reading and checking it", [&] { report = check_mesh(read_mesh(o.mesh)); });
  if (o.json)
    print_json(to_json(o.mesh, report));
  else
    print_text(o.mesh, report);
}

}  // namespace

Command make_info_command(CLI::App& parent) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app = parent.add_subcommand("info", "Report a mesh's size, topology and problems");
  app->add_option("mesh", options->mesh, "Mesh file (.off, .ply, .obj, .stl)")->required();
  app->add_flag("--json", options->json, "Print the report as JSON");
  return {app, [options] { run_info(*options); }};
}

}  // namespace isc::cli
