// isc match A B: point-to-point correspondence between two meshes from
// per-point ISC-HKS descriptors, χ² costs and a minimum-cost one-to-one
// assignment; the matched pairs as CSV (a,b,cost; input vertex ids),
// cheapest first, optionally both meshes side by side as a coloured PLY.

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "common.h"
#include "isc/core/atomic_file.h"
#include "isc/correspondence/correspondence.h"
#include "isc/io/mesh_io.h"
#include "match_common.h"

namespace isc::cli {

namespace {

struct MatchCliOptions {
  std::string a, b;
  std::string output;  ///< CSV; empty: stdout unless --json
  std::string ply;
  int top = 0;  ///< 0: every pair
  bool json = false;
  bool dense = false;
  MeshOptions intake;
  DescriptorOptions descriptor;
  int chart_threads = 0;
};

/// Shortest text that reads back as the same double.
std::string number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

struct Pair {
  int a, b;
  double cost;
};

void write_csv(std::ostream& out, const std::vector<Pair>& pairs) {
  out << "a,b,cost\n";
  for (const auto& p : pairs) out << p.a << ',' << p.b << ',' << number(p.cost) << '\n';
}

/// Both input meshes in one: B moved along +x to start a fifth of A's
/// largest extent beyond A's right end. Each matched pair gets one colour,
/// taken from the position of its A point in A's bounding box (so that a
/// good matching shows the same smooth colouring on B), painted on the
/// vertices within 2% of √area of the point; everything else is grey.
void write_side_by_side(const std::string& path, const PointShape& a, const PointShape& b,
                        const std::vector<Pair>& pairs) {
  const TriMesh& ma = a.input;
  const TriMesh& mb = b.input;
  const Eigen::RowVector3d lo_a = ma.V.colwise().minCoeff(), hi_a = ma.V.colwise().maxCoeff();
  const Eigen::RowVector3d lo_b = mb.V.colwise().minCoeff();
  const double gap = 0.2 * (hi_a - lo_a).maxCoeff();
  TriMesh both;
  both.V.resize(ma.V.rows() + mb.V.rows(), 3);
  both.F.resize(ma.F.rows() + mb.F.rows(), 3);
  both.V.topRows(ma.V.rows()) = ma.V;
  Eigen::RowVector3d shift(hi_a.x() + gap - lo_b.x(), 0.0, 0.0);
  both.V.bottomRows(mb.V.rows()) = mb.V.rowwise() + shift;
  both.F.topRows(ma.F.rows()) = ma.F;
  both.F.bottomRows(mb.F.rows()) = mb.F.array() + static_cast<int>(ma.V.rows());

  std::vector<Eigen::Matrix<unsigned char, 1, 3>> colour(pairs.size());
  const Eigen::RowVector3d extent = (hi_a - lo_a).cwiseMax(1e-300);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Eigen::RowVector3d t = (ma.V.row(pairs[k].a) - lo_a).cwiseQuotient(extent);
    for (int c = 0; c < 3; ++c) colour[k][c] = static_cast<unsigned char>(std::lround(40.0 + 215.0 * t[c]));
  }
  VertexColors colors(both.V.rows(), 3);
  colors.setConstant(200);
  auto paint = [&](const TriMesh& mesh, Eigen::Index offset, bool side_a) {
    const double radius = 0.02 * std::sqrt(surface_area(mesh));
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
      double best = radius * radius;
      std::ptrdiff_t which = -1;
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const double d = (mesh.V.row(v) - mesh.V.row(side_a ? pairs[k].a : pairs[k].b)).squaredNorm();
        if (d <= best) {
          best = d;
          which = static_cast<std::ptrdiff_t>(k);
        }
      }
      if (which >= 0) colors.row(offset + v) = colour[static_cast<std::size_t>(which)];
    }
  };
  paint(ma, 0, true);
  paint(mb, ma.V.rows(), false);
  write_mesh(path, both, &colors);
}

void run_match(const MatchCliOptions& o) {
  const DescriptorOptions descriptor = to_point_descriptor_options(o.descriptor);
  if (!o.ply.empty() && mesh_format_from_path(o.ply) != MeshFormat::Ply)
    throw UsageError(o.ply + ": the side-by-side picture must be written as .ply");
  check_outputs({{"-o", o.output}, {"--ply", o.ply}}, {o.a, o.b});
  const PointShape a = describe_points(o.a, o.intake, descriptor, o.dense, o.chart_threads, repair_warnings(o.a));
  const PointShape b = describe_points(o.b, o.intake, descriptor, o.dense, o.chart_threads, repair_warnings(o.b));
  PointMatching matching;
  with_file(o.a, [&] { matching = match_points(a.descriptor.matrix, b.descriptor.matrix, o.chart_threads); });

  std::vector<Pair> pairs;
  for (const auto& m : matching.matches)
    pairs.push_back({a.input_ids[static_cast<std::size_t>(m.a)], b.input_ids[static_cast<std::size_t>(m.b)], m.cost});
  // Cheapest first; ties (also between rows that land on one input
  // vertex) by a id, then b id.
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    if (x.cost != y.cost) return x.cost < y.cost;
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  const std::size_t total = pairs.size();
  if (o.top > 0 && static_cast<std::size_t>(o.top) < pairs.size()) pairs.resize(static_cast<std::size_t>(o.top));

  // Both files appear together or not at all.
  std::unique_ptr<AtomicFile> csv, ply;
  if (!o.output.empty()) {
    csv = std::make_unique<AtomicFile>(o.output);
    std::ofstream out(csv->temp_path(), std::ios::binary);
    write_csv(out, pairs);
    out.close();
    if (!out) throw IoError(o.output + ": cannot write");
  }
  if (!o.ply.empty()) {
    ply = std::make_unique<AtomicFile>(o.ply);
    write_side_by_side(ply->temp_path(), a, b, pairs);
  }
  if (ply) ply->commit();
  if (csv) csv->commit();

  if (o.json) {
    nlohmann::json matches = nlohmann::json::array();
    for (const auto& p : pairs) matches.push_back({{"a", p.a}, {"b", p.b}, {"cost", p.cost}});
    nlohmann::json report = {
        {"a", o.a}, {"b", o.b}, {"matches", matches}, {"total_cost", matching.total_cost}, {"pairs", total}};
    print_json(report);
  } else if (o.output.empty()) {
    write_csv(std::cout, pairs);
  }
}

}  // namespace

Command make_match_command(CLI::App& parent) {
  auto options = std::make_shared<MatchCliOptions>();
  CLI::App* app = parent.add_subcommand(
      "match",
      "Point-to-point correspondence: per-point ISC-HKS descriptors, chi-squared costs, minimum-cost one-to-one "
      "assignment. CSV a,b,cost of input vertex ids (each descriptor point carried to its nearest input vertex), "
      "cheapest first");
  app->add_option("a", options->a, "First mesh (its points are matched to B's)")->required();
  app->add_option("b", options->b, "Second mesh")->required();
  app->add_option("-o,--output", options->output, "Write the pairs here as CSV (default: stdout, unless --json)");
  app->add_option("--ply", options->ply,
                  "Write both input meshes side by side, matched points in matching colours (.ply)");
  app->add_option("--top", options->top, "Keep the N cheapest pairs (default: all)")->check(CLI::PositiveNumber);
  app->add_flag("--json", options->json,
                "Print {\"a\", \"b\", \"matches\": [{\"a\", \"b\", \"cost\"}], \"total_cost\", \"pairs\"} as JSON "
                "(total_cost and pairs count every pair, matches only the --top ones)");
  add_mesh_options(*app, options->intake);
  add_point_descriptor_options(*app, options->descriptor, options->dense);
  add_chart_threads_option(*app, options->chart_threads);
  return {app, [options] { run_match(*options); }};
}

}  // namespace isc::cli
