#include "common.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "isc/core/atomic_file.h"
#include "isc/io/mesh_io.h"
#include "isc/mesh/mesh_check.h"
#include "isc/mesh/resample.h"

namespace isc::cli {

CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return "";
        return "'" + one_line(text) + "' is not a whole number in decimal digits";
      },
      "", "whole number");
}

void require_decimal_integers(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* option : sub->get_options()) {
      const std::string type = option->get_type_name();
      if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0) option->check(whole_number());
    }
}

std::string hex_byte(unsigned char byte, bool upper) {
  const char* digits = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  return {digits[byte >> 4], digits[byte & 15]};
}

std::string one_line(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((u < 0x20 && c != '\t') || u == 0x7f) {
      out += "\\x" + hex_byte(u);
    } else {
      out += c;
    }
  }
  return out;
}

void report(const std::string& message) { std::cerr << "isc: " << one_line(message) << '\n'; }

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

void warn(const std::string& message) { report("warning: " + message); }

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const auto where = [](const std::string& path) {
    std::error_code ec;
    fs::path same = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? fs::path(path).lexically_normal() : same;
  };
  const auto same_file = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;  // hard links too; false when either does not exist
  };
  std::vector<std::pair<std::string, fs::path>> seen;
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    for (const std::string& input : inputs)
      if (!input.empty() && (where(input) == where(path) || same_file(input, path)))
        throw UsageError(option + " " + path + " is an input of this command: it would be overwritten");
    check_output_path(path);
    const fs::path here = where(path);
    for (const auto& [other, at] : seen)
      if (at == here) throw UsageError(other + " and " + option + " name the same file " + path);
    seen.emplace_back(option, here);
  }
}

void with_file(const std::string& path, const std::function<void()>& f) {
  auto prefixed = [&](const std::exception& e) {
    const std::string what = e.what();
    return what.rfind(path + ":", 0) == 0 ? what : path + ": " + what;
  };
  try {
    f();
  } catch (const InvalidInput& e) {
    throw InvalidInput(prefixed(e));
  } catch (const SolverError& e) {
    throw SolverError(prefixed(e));
  } catch (const IoError& e) {
    throw IoError(prefixed(e));
  } catch (const Error& e) {
    throw Error(prefixed(e));
  }
}

void add_mesh_options(CLI::App& app, MeshOptions& options) {
  app.add_option("--vertices", options.vertices,
                 "Resample to this many vertices with CGAL's quadric edge collapse (0 keeps the mesh)")
      ->check(CLI::Range(std::size_t{0}, kMaxResampleVertices))
      ->capture_default_str();
  app.add_flag("--strict", options.strict,
               "Refuse a mesh with problems (several components, non-manifold, degenerate faces, ...) "
               "instead of repairing it");
  app.add_option("--max-input-vertices", options.max_input_vertices,
                 "Refuse an input mesh with more vertices than this (peak memory is about 0.5 KB per input "
                 "vertex; 0: no limit)")
      ->capture_default_str();
}

TriMesh prepare_mesh(const std::string& path, const MeshOptions& options) {
  TriMesh mesh;
  with_file(path, [&] {
    const TriMesh raw = read_mesh(path);
    const auto n = static_cast<std::size_t>(raw.V.rows());
    if (options.max_input_vertices != 0 && n > options.max_input_vertices)
      throw InvalidInput(std::to_string(n) + " vertices, more than the maximum of " +
                         std::to_string(options.max_input_vertices) + " (--max-input-vertices)");
    RepairOptions repair_options;
    repair_options.strict = options.strict;
    RepairResult repaired = repair_mesh(raw, repair_options);
    for (const auto& note : repaired.notes) warn(path + ": " + note);
    ResampleOptions resample_options;
    resample_options.vertices = options.vertices;
    mesh = resample(repaired.mesh, resample_options);
  });
  return mesh;
}

namespace {
void add_laplacian_option(CLI::App& app, std::string& laplacian) {
  app.add_option("--laplacian", laplacian,
                 "Laplace-Beltrami operator: graph (D - A), normalized (I - D^-1/2 A D^-1/2), cotan "
                 "(cotangent weights, Meyer's mixed Voronoi mass), idt (cotan on the intrinsic Delaunay "
                 "triangulation: robust on skinny triangles)")
      ->check(CLI::IsMember({"graph", "normalized", "cotan", "idt"}))
      ->capture_default_str();
}
}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void add_descriptor_options(CLI::App& app, DescriptorCliOptions& o, bool chart_threads) {
  add_laplacian_option(app, o.laplacian);
  app.add_option("-k,--eigenpairs", o.eigenpairs, "Eigenpairs for the HKS (capped at vertices - 1)")
      ->check(CLI::Range(2, kMaxEigenpairs))
      ->capture_default_str();
  app.add_option("--times", o.times, "HKS times: seed, log (100 log-spaced), log:N (N log-spaced), or a list t1,t2,...")
      ->capture_default_str();
  app.add_option("--field", o.field,
                 "Field averaged over the bins: mean (normalized HKS averaged over the times), single "
                 "(one time, see --time-index), all (every time as its own columns)")
      ->check(CLI::IsMember({"mean", "single", "all"}))
      ->capture_default_str();
  app.add_option("--time-index", o.time_index, "Time used by --field single (0-based)")->capture_default_str();
  app.add_option("--geodesic", o.geodesic, "Geodesic distances: heat (CGAL heat method) or exact")
      ->check(CLI::IsMember({"heat", "exact"}))
      ->capture_default_str();
  app.add_option("--samples", o.samples, "Farthest-point samples (descriptor rows)")
      ->check(CLI::Range(1, kMaxSamples))
      ->capture_default_str();
  app.add_option("--radii", o.radii,
                 "Outer radii of the rings, increasing: fractions of sqrt(area), or mesh units with "
                 "--absolute-radii")
      ->delimiter(',')
      ->capture_default_str();
  app.add_flag("--absolute-radii", o.absolute_radii, "Radii are in mesh units (the report used 10,20,30)");
  app.add_option("--angular-bins", o.angular_bins, "Angular bins per ring")
      ->check(CLI::Range(1, kMaxAngularBins))
      ->capture_default_str();
  app.add_option("--order", o.order,
                 "Row order: sampling (farthest-point order), canonical (rows sorted by the field at the "
                 "sample), sorted (each column sorted on its own)")
      ->check(CLI::IsMember({"sampling", "canonical", "sorted"}))
      ->capture_default_str();
  app.add_option("--quantiles", o.quantiles,
                 "With --order sorted: keep this many rows, each column's quantiles at evenly spaced ranks "
                 "(0: one row per sample)")
      ->capture_default_str();
  if (chart_threads)
    app.add_option("--threads", o.threads, "Threads for the charts (0: one per core); the output is the same for any")
        ->check(whole_number())
        ->check(CLI::Range(0, kMaxThreads))
        ->capture_default_str();
}

DescriptorOptions to_descriptor_options(const DescriptorCliOptions& c) {
  DescriptorOptions o;
  try {
    o.laplacian = from_string<LaplacianKind>(c.laplacian);
    o.eigenpairs = c.eigenpairs;
    o.hks = hks_options_from_string(c.times);
    o.field = from_string<FieldMode>(c.field);
    o.time_index = c.time_index;
    o.geodesic = from_string<GeodesicMethod>(c.geodesic);
    o.samples = c.samples;
    o.radii = c.radii;
    o.absolute_radii = c.absolute_radii;
    o.angular_bins = c.angular_bins;
    o.order = from_string<RowOrder>(c.order);
    o.quantiles = c.quantiles;
    o.validate();
  } catch (const InvalidInput& e) {
    throw UsageError(e.what());
  }
  return o;
}

void add_spectral_options(CLI::App& app, SpectralOptions& options, bool allow_auto) {
  add_enum_option(app, "--laplacian", options.laplacian, "Laplace-Beltrami operator");
  auto* k = app.add_option("-k,--eigenpairs", options.k,
                           allow_auto ? "Number of eigenpairs, or auto: the smallest k whose truncation error "
                                        "exp(-lambda_k t_min) at the shortest time is below 1e-6"
                                      : "Number of eigenpairs");
  k->capture_default_str();
  const CLI::Validator positive_int(
      [](std::string& value) {
        int parsed = 0;
        return CLI::detail::lexical_cast(value, parsed) && parsed > 0 ? std::string() : "must be a positive integer";
      },
      "INT");
  if (allow_auto)
    k->check(positive_int | CLI::IsMember({"auto"}));
  else
    k->check(positive_int);
  add_enum_option(app, "--solver", options.solver, "Eigensolver");
}

Spectrum mesh_spectrum(const std::string& path, const TriMesh& mesh, const SpectralOptions& options, double t_min) {
  Spectrum result;
  with_file(path, [&] {
    const Laplacian L = laplacian(mesh, options.laplacian);
    SpectrumOptions spectrum_options;
    spectrum_options.solver = options.solver;
    if (options.k == "auto") {
      result = spectrum_for_hks(L, t_min, spectrum_options);
    } else {
      spectrum_options.k = std::stoi(options.k);
      result = spectrum(L, spectrum_options);
    }
  });
  return result;
}

}  // namespace isc::cli
