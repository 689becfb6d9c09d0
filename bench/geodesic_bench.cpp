// Benchmark: CGAL's heat method against exact polyhedral geodesics on one
// resampled mesh: time for the farthest-point sources and the mean relative
// error of the heat distances, in one run.
//
//   geodesic_bench MESH [--vertices 2000] [--sources 500] [--exact-sources 50]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "isc/geodesic/geodesic.h"
#include "isc/geodesic/sampling.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Geodesic benchmark"};
  std::string path;
  std::size_t vertices = 2000;
  int sources = 500, exact_sources = 50;
  app.add_option("mesh", path)->required();
  app.add_option("--vertices", vertices);
  app.add_option("--sources", sources);
  app.add_option("--exact-sources", exact_sources, "Exact is slow: time this many and extrapolate");
  CLI11_PARSE(app, argc, argv);
  try {
    const isc::TriMesh mesh = isc::resample(isc::repair_mesh(isc::read_mesh(path)).mesh, {vertices});
    auto start = std::chrono::steady_clock::now();
    const isc::GeodesicSolver heat(mesh, isc::GeodesicMethod::Heat);
    const double heat_setup = seconds_since(start);
    start = std::chrono::steady_clock::now();
    isc::FarthestPointOptions fps;
    fps.count = sources;
    const isc::FarthestPointSamples samples = isc::farthest_point_samples(heat, fps);
    const double heat_time = seconds_since(start);

    const isc::GeodesicSolver exact(mesh, isc::GeodesicMethod::Exact);
    start = std::chrono::steady_clock::now();
    double error_sum = 0.0;
    long error_count = 0;
    const int n_exact = std::min(exact_sources, sources);
    for (int j = 0; j < n_exact; ++j) {
      // Spread the exact sources over the whole sample set.
      const int s = static_cast<int>(static_cast<long>(j) * sources / n_exact);
      const Eigen::VectorXd d = exact.distances(samples.vertices[s]);
      for (Eigen::Index v = 0; v < d.size(); ++v)
        if (d[v] > 0.0) {
          error_sum += std::abs(samples.distances(v, s) - d[v]) / d[v];
          ++error_count;
        }
    }
    const double exact_time = seconds_since(start);
    std::printf("mesh %s resampled to %ld vertices\n", path.c_str(), static_cast<long>(mesh.V.rows()));
    std::printf("heat:  setup %.3f s, %d sources (farthest-point sampling) %.3f s\n", heat_setup, sources, heat_time);
    std::printf("exact: %d sources %.3f s (%.1f ms each; %d sources would take %.1f s)\n", n_exact, exact_time,
                1000.0 * exact_time / n_exact, sources, exact_time / n_exact * sources);
    std::printf("heat vs exact: mean relative error %.2f%% over %ld vertex distances\n",
                100.0 * error_sum / error_count, error_count);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "geodesic_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
