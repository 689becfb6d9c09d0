// isc describe MESH... -o DIR: the ISC-HKS descriptor of each mesh, as
// DIR/<stem>.yml.gz (the matrix and every parameter) and DIR/<stem>.png.
// isc describe MESH... --cache DIR [--shard K/N]: fill a descriptor cache
// (that build-bank, classify and the rest read), the meshes split among N
// jobs of a scheduler.
// isc describe MESH --chart-vertex V --chart-ply OUT.ply: one polar chart,
// coloured by bin on the mesh.

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "common.h"
#include "isc/core/atomic_file.h"
#include "isc/core/detail/hash.h"
#include "isc/descriptor/describe_file.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/mesh_io.h"
#include "isc/report/colormap.h"
#include "isc/report/descriptor_png.h"
#include "progress.h"

namespace isc::cli {

namespace {

namespace fs = std::filesystem;

struct DescribeOptions {
  std::vector<std::string> meshes;
  std::string output_dir;
  std::string cache;  ///< a descriptor cache to read and fill; empty: none
  std::string shard;  ///< "K/N": only the meshes of shard K of N
  bool json = false;
  MeshOptions intake;
  DescriptorOptions descriptor;
  int chart_threads = 0;
  int chart_vertex = -1;
  std::string chart_ply;
};

/// "man.off" → "man"; "a/b/x.tar.off" → "x.tar".
std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

/// Colours for a chart: each bin its own hue (angular position) and
/// brightness (ring, darker inside); vertices outside the chart grey.
RgbColors chart_colors(const PolarChart& chart) {
  RgbColors colors(static_cast<Eigen::Index>(chart.bin.size()), 3);
  for (std::size_t v = 0; v < chart.bin.size(); ++v) {
    const int b = chart.bin[v];
    if (b < 0) {
      colors.row(static_cast<Eigen::Index>(v)) << 190, 190, 190;
      continue;
    }
    const int ring = b / chart.angular_bins, a = b % chart.angular_bins;
    const double hue = 360.0 * a / chart.angular_bins;
    const double value = 0.45 + 0.55 * (ring + 1) / chart.rings;
    // HSV (saturation 1) to RGB.
    const double c = value, h = hue / 60.0, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
    double r = 0, g = 0, bl = 0;
    if (h < 1)
      r = c, g = x;
    else if (h < 2)
      r = x, g = c;
    else if (h < 3)
      g = c, bl = x;
    else if (h < 4)
      g = x, bl = c;
    else if (h < 5)
      r = x, bl = c;
    else
      r = c, bl = x;
    colors.row(static_cast<Eigen::Index>(v)) << static_cast<unsigned char>(255 * r),
        static_cast<unsigned char>(255 * g), static_cast<unsigned char>(255 * bl);
  }
  colors.row(chart.center) << 255, 255, 255;
  for (int l : chart.landmarks) colors.row(l) << 0, 0, 0;
  return colors;
}

void run_chart(const DescribeOptions& o, const DescriptorOptions& descriptor) {
  if (o.meshes.size() != 1) throw UsageError("--chart-ply takes exactly one mesh");
  if (mesh_format_from_path(o.chart_ply) != MeshFormat::Ply)
    throw UsageError(o.chart_ply + ": the chart must be written as .ply");
  const std::string& path = o.meshes.front();
  const TriMesh mesh = prepare_mesh(path, o.intake);
  PolarChart chart;
  with_file(path, "computing the chart", [&] { chart = descriptor_chart(mesh, o.chart_vertex, descriptor); });
  const RgbColors colors = chart_colors(chart);
  write_mesh(o.chart_ply, mesh, &colors);
  std::ostringstream line;
  line << "wrote " << o.chart_ply << " (chart around vertex " << o.chart_vertex << " of the resampled mesh)";
  report(line.str());
}

/// The meshes of shard "K/N" (all without one): each path goes to shard
/// 1 + FNV-1a(path) mod N, so that a path lands in the same shard whatever
/// else is listed and however a list is split among calls (xargs).
std::vector<std::string> shard_of(const std::vector<std::string>& meshes, const std::string& shard) {
  if (shard.empty()) return meshes;
  const std::size_t slash = shard.find('/');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 7 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string k_text = shard.substr(0, slash), n_text = slash == std::string::npos ? "" : shard.substr(slash + 1);
  if (slash == std::string::npos || !digits(k_text) || !digits(n_text) || std::stoul(k_text) < 1 ||
      std::stoul(k_text) > std::stoul(n_text))
    throw UsageError("--shard takes K/N, whole numbers with 1 <= K <= N (such as 3/16), not '" + shard + "'");
  const std::uint64_t k = std::stoul(k_text), n = std::stoul(n_text);
  std::vector<std::string> mine;
  for (const std::string& path : meshes)
    if (Fnv1a64().add(path).value() % n == k - 1) mine.push_back(path);
  return mine;
}

void run_describe(const DescribeOptions& o) {
  const DescriptorOptions descriptor = checked_descriptor_options(o.descriptor);
  if (!o.chart_ply.empty() || o.chart_vertex >= 0) {
    if (o.chart_ply.empty() || o.chart_vertex < 0) throw UsageError("--chart-vertex and --chart-ply go together");
    if (!o.cache.empty() || !o.shard.empty()) throw UsageError("--chart-ply takes neither --cache nor --shard");
    run_chart(o, descriptor);
    return;
  }
  if (o.output_dir.empty() && o.cache.empty()) throw UsageError("describe needs -o DIR, --cache DIR or both");
  const std::vector<std::string> meshes = shard_of(o.meshes, o.shard);
  const bool write_files = !o.output_dir.empty();
  std::set<std::string> stems;
  for (const auto& m : meshes)
    if (write_files && !stems.insert(stem_of(m)).second)
      throw UsageError("two meshes share the name '" + stem_of(m) + "': their outputs would collide");
  std::optional<DescriptorCache> cache;
  if (!o.cache.empty()) cache.emplace(o.cache);
  // A run that writes nothing leaves no trace, not even the folders.
  std::optional<OutputFolder> folder;
  if (write_files) folder.emplace(o.output_dir);

  nlohmann::json results = nlohmann::json::array();
  Progress progress("described", meshes.size());
  for (const auto& path : meshes) {
    std::string error;
    try {
      DescriptorRecord record;
      // With -o the descriptor files are the output, and a cache that cannot
      // be written is a warning; with --cache alone it is the output, and a
      // failure (a job array's task must not pass for done).
      const auto store_failed = [&](const std::string& why) {
        if (!write_files) throw IoError(path + ": cannot store its descriptor in the cache: " + why);
        warn("cache not written: " + why);
      };
      const FileDescriptor described = describe_file(path, o.intake, descriptor, cache ? &*cache : nullptr,
                                                     o.chart_threads, repair_warnings(path), store_failed);
      record.descriptor = described.descriptor;
      record.options = descriptor;
      record.vertices = o.intake.vertices;
      record.source = path;
      nlohmann::json line = {{"file", path},
                             {"rows", record.descriptor.matrix.rows},
                             {"cols", record.descriptor.matrix.cols},
                             {"cached", described.from_cache}};
      if (write_files) {
        const std::string base = (fs::path(o.output_dir) / stem_of(path)).string();
        // The pair appears together or not at all.
        AtomicFile yml(base + ".yml.gz"), png(base + ".png");
        yml.fill([&](const std::string& temp) { write_descriptor(temp, record); });
        png.fill([&](const std::string& temp) { write_descriptor_png(temp, record.descriptor.matrix); });
        commit_together({&png, &yml});
        line["output"] = base + ".yml.gz";
      }
      results.push_back(line);
    } catch (const Error& e) {
      if (meshes.size() == 1) throw;
      error = e.what();
    }
    progress.finish(error);
  }
  if (o.json) print_json(results);
  if (!o.json && !o.shard.empty())
    report("shard " + o.shard + ": " + std::to_string(meshes.size()) + " of " + std::to_string(o.meshes.size()) +
           " meshes");
  if (progress.failed() > 0) throw Error(failure_summary("", progress.failed(), meshes.size()));
}

}  // namespace

Command make_describe_command(CLI::App& parent) {
  auto options = std::make_shared<DescribeOptions>();
  CLI::App* app = parent.add_subcommand(
      "describe", "ISC-HKS descriptors: per mesh DIR/<stem>.yml.gz (matrix + parameters) and DIR/<stem>.png");
  app->add_option("meshes", options->meshes, "Mesh files (.off, .ply, .obj, .stl)")->required();
  app->add_option("-o,--output", options->output_dir, "Folder for the descriptor files (created if missing)");
  app->add_option("--cache", options->cache,
                  "Descriptor cache folder to read and fill (what build-bank, classify and the rest read); with it "
                  "-o is optional");
  app->add_option("--shard", options->shard,
                  "K/N: only the meshes of shard K of N (a mesh's shard follows from its path alone), for a job "
                  "array or GNU parallel; with --cache, build-bank then finds every descriptor");
  app->add_flag("--json", options->json,
                "Print [{\"file\", \"rows\", \"cols\", \"cached\", \"output\"}] as JSON (output with -o)");
  add_mesh_options(*app, options->intake);
  add_descriptor_options(*app, options->descriptor);
  add_chart_threads_option(*app, options->chart_threads);
  app->add_option("--chart-vertex", options->chart_vertex, "Vertex of the resampled mesh to draw the chart of");
  app->add_option("--chart-ply", options->chart_ply, "Write the chart around --chart-vertex, coloured by bin (.ply)");
  return {app, [options] { run_describe(*options); }};
}

}  // namespace isc::cli
