// isc match A B: point-to-point correspondence between two meshes. By
// default dense, by functional maps (correspondence/dense_map.h): every
// input vertex of A mapped to an input vertex of B, as CSV a,b,cost in A's
// vertex order. With --method assignment, the minimum-cost one-to-one
// assignment of per-point ISC-HKS descriptors (χ² costs) between
// farthest-point samples, cheapest first. Optionally both meshes side by
// side as a coloured PLY.

#include <algorithm>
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
  MeshOptions intake;
  MatchOptions match;
  int threads = 0;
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
/// largest extent beyond A's right end, with the colours given per vertex.
void write_side_by_side(const std::string& path, const TriMesh& ma, const TriMesh& mb, const VertexColors& colors_a,
                        const VertexColors& colors_b) {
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
  VertexColors colors(both.V.rows(), 3);
  colors.topRows(ma.V.rows()) = colors_a;
  colors.bottomRows(mb.V.rows()) = colors_b;
  write_mesh(path, both, &colors);
}

/// The colour of a point from its place in a bounding box: x, y, z to red,
/// green, blue, each in 40..255.
Eigen::Matrix<unsigned char, 1, 3> box_colour(const Eigen::RowVector3d& p, const Eigen::RowVector3d& lo,
                                              const Eigen::RowVector3d& extent) {
  const Eigen::RowVector3d t = (p - lo).cwiseQuotient(extent);
  Eigen::Matrix<unsigned char, 1, 3> c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<unsigned char>(std::lround(40.0 + 215.0 * std::clamp(t[k], 0.0, 1.0)));
  return c;
}

/// The sample matching: each matched pair gets one colour, taken from the
/// position of its A point in A's bounding box (so that a good matching
/// shows the same smooth colouring on B), painted on the vertices within
/// 2% of √area of the point; everything else is grey.
void write_sample_pairs(const std::string& path, const TriMesh& ma, const TriMesh& mb, const std::vector<Pair>& pairs) {
  const Eigen::RowVector3d lo_a = ma.V.colwise().minCoeff(), hi_a = ma.V.colwise().maxCoeff();
  const Eigen::RowVector3d extent = (hi_a - lo_a).cwiseMax(1e-300);
  std::vector<Eigen::Matrix<unsigned char, 1, 3>> colour(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) colour[k] = box_colour(ma.V.row(pairs[k].a), lo_a, extent);
  auto paint = [&](const TriMesh& mesh, bool side_a) {
    VertexColors colors(mesh.V.rows(), 3);
    colors.setConstant(200);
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
      if (which >= 0) colors.row(v) = colour[static_cast<std::size_t>(which)];
    }
    return colors;
  };
  write_side_by_side(path, ma, mb, paint(ma, true), paint(mb, false));
}

/// The dense map: B coloured by position in its bounding box, each vertex
/// of A in the colour of its image (`target`, one per vertex of A).
void write_dense_map(const std::string& path, const TriMesh& ma, const TriMesh& mb, const std::vector<int>& target) {
  const Eigen::RowVector3d lo_b = mb.V.colwise().minCoeff(), hi_b = mb.V.colwise().maxCoeff();
  const Eigen::RowVector3d extent = (hi_b - lo_b).cwiseMax(1e-300);
  VertexColors colors_b(mb.V.rows(), 3), colors_a(ma.V.rows(), 3);
  for (Eigen::Index v = 0; v < mb.V.rows(); ++v) colors_b.row(v) = box_colour(mb.V.row(v), lo_b, extent);
  for (Eigen::Index v = 0; v < ma.V.rows(); ++v) colors_a.row(v) = colors_b.row(target[static_cast<std::size_t>(v)]);
  write_side_by_side(path, ma, mb, colors_a, colors_b);
}

/// The matched pairs of either method, and what the picture needs.
struct MatchResult {
  std::vector<Pair> pairs;  ///< fmap: one per input vertex of A, in its order; assignment: cheapest first
  double total_cost = 0.0;
  TriMesh input_a, input_b;
  std::vector<int> dense_target;  ///< fmap: pairs[i].b
};

MatchResult match_dense(const MatchCliOptions& o) {
  const DenseShape a = read_dense_shape(o.a, o.intake, o.match.dense, repair_warnings(o.a));
  const DenseShape b = read_dense_shape(o.b, o.intake, o.match.dense, repair_warnings(o.b));
  const DenseMap map = dense_match(a, b, o.match.dense, o.threads);
  MatchResult r;
  for (std::size_t i = 0; i < map.target.size(); ++i) {
    r.pairs.push_back({static_cast<int>(i), map.target[i], map.cost[i]});
    r.total_cost += map.cost[i];
  }
  r.dense_target = map.target;
  r.input_a = a.input;
  r.input_b = b.input;
  return r;
}

MatchResult match_assignment(const MatchCliOptions& o, const DescriptorOptions& descriptor) {
  const PointShape a = describe_points(o.a, o.intake, descriptor, o.match.dense_rows, o.threads, repair_warnings(o.a));
  const PointShape b = describe_points(o.b, o.intake, descriptor, o.match.dense_rows, o.threads, repair_warnings(o.b));
  PointMatching matching;
  with_file(o.a, [&] { matching = match_points(a.descriptor.matrix, b.descriptor.matrix, o.threads); });
  MatchResult r;
  for (const auto& m : matching.matches)
    r.pairs.push_back({a.input_ids[static_cast<std::size_t>(m.a)], b.input_ids[static_cast<std::size_t>(m.b)], m.cost});
  r.total_cost = matching.total_cost;
  r.input_a = a.input;
  r.input_b = b.input;
  return r;
}

/// Cheapest first; ties (also between rows that land on one input vertex)
/// by a id, then b id.
void sort_cheapest_first(std::vector<Pair>& pairs) {
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    if (x.cost != y.cost) return x.cost < y.cost;
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
}

void run_match(const MatchCliOptions& o) {
  const DescriptorOptions descriptor = checked_match_options(o.match);
  if (!o.ply.empty() && mesh_format_from_path(o.ply) != MeshFormat::Ply)
    throw UsageError(o.ply + ": the side-by-side picture must be written as .ply");
  check_outputs({{"-o", o.output}, {"--ply", o.ply}}, {o.a, o.b});
  const bool dense = o.match.method == MatchMethod::FunctionalMap;
  MatchResult result = dense ? match_dense(o) : match_assignment(o, descriptor);
  std::vector<Pair>& pairs = result.pairs;
  if (!dense) sort_cheapest_first(pairs);
  const std::size_t total = pairs.size();
  if (o.top > 0 && static_cast<std::size_t>(o.top) < pairs.size()) {
    if (dense) sort_cheapest_first(pairs);
    pairs.resize(static_cast<std::size_t>(o.top));
  }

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
    write_temporary_file(*ply, [&](const std::string& temp) {
      if (dense)
        write_dense_map(temp, result.input_a, result.input_b, result.dense_target);
      else
        write_sample_pairs(temp, result.input_a, result.input_b, pairs);
    });
  }
  std::vector<AtomicFile*> outputs;
  for (const auto& f : {csv.get(), ply.get()})
    if (f) outputs.push_back(f);
  commit_together(outputs);

  if (o.json) {
    nlohmann::json matches = nlohmann::json::array();
    for (const auto& p : pairs) matches.push_back({{"a", p.a}, {"b", p.b}, {"cost", p.cost}});
    nlohmann::json report = {{"a", o.a},
                             {"b", o.b},
                             {"method", to_string(o.match.method)},
                             {"matches", matches},
                             {"total_cost", result.total_cost},
                             {"pairs", total}};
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
      "Point-to-point correspondence as CSV a,b,cost of input vertex ids. Default (--method fmap): every vertex of "
      "A, in order, mapped to B by a functional map (wave-kernel probes, orientation-preserving term, ZoomOut) "
      "between the resampled meshes, cost = distance in the spectral embedding. --method assignment: minimum-cost "
      "one-to-one assignment of farthest-point samples' ISC-HKS rows (chi-squared), cheapest first");
  app->add_option("a", options->a, "First mesh (its points are matched to B's)")->required();
  app->add_option("b", options->b, "Second mesh")->required();
  app->add_option("-o,--output", options->output, "Write the pairs here as CSV (default: stdout, unless --json)");
  app->add_option("--ply", options->ply,
                  "Write both input meshes side by side (.ply): fmap colours B by position and A by its image; "
                  "assignment paints matched points in matching colours");
  app->add_option(
         "--top", options->top,
         "Keep the N cheapest pairs, listed cheapest first (default: all; fmap lists every vertex of A in order)")
      ->check(CLI::PositiveNumber);
  app->add_flag(
      "--json", options->json,
      "Print {\"a\", \"b\", \"method\", \"matches\": [{\"a\", \"b\", \"cost\"}], \"total_cost\", \"pairs\"} as JSON "
      "(total_cost and pairs count every pair, matches only the --top ones)");
  add_mesh_options(*app, options->intake);
  add_match_options(*app, options->match);
  app->add_option("--threads", options->threads,
                  "Threads (fmap: nearest-neighbour searches; assignment: charts and costs; 0: one per core); the "
                  "output is the same for any")
      ->check(whole_number())
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  return {app, [options] { run_match(*options); }};
}

}  // namespace isc::cli
