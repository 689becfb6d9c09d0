// isc evaluate-matches MANIFEST: how well `isc match` finds true
// correspondences. Within a class of the manifest every mesh shares its
// vertex numbering (TOSCA poses), so vertex i of A truly corresponds to
// vertex i of B. For every unordered same-class pair (A the earlier row),
// A's points are matched to B's, and each match a → b is scored by the
// geodesic distance on B between b and a's true partner, over √area(B):
// the standard cumulative geodesic-error curve, beside the chance level.

#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "common.h"
#include "isc/core/parallel.h"
#include "isc/correspondence/correspondence.h"
#include "isc/io/manifest.h"
#include "isc/report/curve_plot.h"
#include "isc/report/plot.h"
#include "match_common.h"
#include "progress.h"

namespace isc::cli {

namespace {

struct EvaluateOptions {
  std::string manifest;
  bool json = false;
  std::string plot;
  unsigned long long seed = 1;
  int threads = 0;
  std::size_t samples = 0;
  MeshOptions intake;
  MatchOptions match;
};

struct PairResult {
  std::size_t a = 0, b = 0;  ///< manifest rows
  PairScore score;
  std::string error;  ///< non-empty when the pair failed
};

std::string fixed(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

/// The meshes of `entries` that some pair uses, prepared by
/// describe(file, threads per mesh) on `threads` threads (left-over
/// threads go to each mesh); empty where one failed (reported as it
/// happens).
template <typename Shape, typename Describe>
std::vector<std::optional<Shape>> describe_used(const std::vector<ManifestEntry>& entries,
                                                const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                                int threads, const Describe& describe) {
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (const auto& p : pairs)
      if (p.first == i || p.second == i) {
        used.push_back(i);
        break;
      }
  std::vector<std::optional<Shape>> shapes(entries.size());
  const int chart_threads = threads_per_item(threads, used.size());
  Progress progress("described", used.size());
  parallel_for(used.size(), threads, [&](std::size_t k) {
    const std::size_t i = used[k];
    std::string error;
    try {
      shapes[i] = describe(entries[i].file, chart_threads);
    } catch (const Error& e) {
      error = e.what();
    } catch (const std::bad_alloc&) {
      error = entries[i].file + ": out of memory while preparing it for matching";
    }
    progress.finish(error);
  });
  return shapes;
}

/// Every pair scored by score(A, B, seed + k) for pair k; a pair whose
/// mesh failed is "skipped", one that fails itself is reported as it
/// happens.
template <typename Shape, typename Score>
std::vector<PairResult> score_pairs(const EvaluateOptions& o, const std::vector<ManifestEntry>& entries,
                                    const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                    const std::vector<std::optional<Shape>>& shapes, int threads, const Score& score) {
  std::vector<PairResult> results(pairs.size());
  Progress progress("matched pairs:", pairs.size());
  parallel_for(pairs.size(), threads, [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    PairResult& r = results[k];
    r.a = i;
    r.b = j;
    if (shapes[i] && shapes[j]) {
      try {
        r.score = score(*shapes[i], *shapes[j], o.seed + k);
      } catch (const Error& e) {
        r.error = e.what();
      }
    } else {
      r.error = "skipped: " + (shapes[i] ? entries[j].file : entries[i].file) + " failed";
    }
    progress.finish(r.error.rfind("skipped", 0) == 0 ? std::string() : r.error);
  });
  return results;
}

/// The curves over every match of the pairs that worked.
struct Pooled {
  ErrorCurve curve, chance;
  std::size_t failed_pairs = 0;
};

Pooled pool(const std::vector<PairResult>& results, const std::string& manifest) {
  std::vector<double> all, all_chance;
  Pooled pooled;
  for (const auto& r : results) {
    if (!r.error.empty()) {
      ++pooled.failed_pairs;
      continue;
    }
    all.insert(all.end(), r.score.errors.begin(), r.score.errors.end());
    all_chance.insert(all_chance.end(), r.score.chance.begin(), r.score.chance.end());
  }
  if (all.empty()) throw Error(manifest + ": every pair failed");
  pooled.curve = error_curve(all);
  pooled.chance = error_curve(all_chance);
  return pooled;
}

void write_plot(const std::string& path, const Pooled& p, std::size_t pairs) {
  const cv::Mat image =
      line_chart(p.curve.thresholds,
                 {{"isc match (mean " + fixed(p.curve.mean_fraction, 3) + ")", p.curve.fraction},
                  {"chance: partners shuffled (mean " + fixed(p.chance.mean_fraction, 3) + ")", p.chance.fraction}},
                 "Geodesic error of " + std::to_string(p.curve.count) + " matches, " +
                     std::to_string(pairs - p.failed_pairs) + " pairs",
                 "geodesic error / sqrt(area)", "fraction of matches");
  write_png(path, image);
}

void print_json_report(const EvaluateOptions& o, const std::vector<ManifestEntry>& entries,
                       const std::vector<PairResult>& results, const Pooled& p) {
  nlohmann::json per_pair = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json item = {{"a", entries[r.a].file}, {"b", entries[r.b].file}, {"class", entries[r.a].label}};
    if (!r.error.empty()) {
      item["error"] = r.error;
    } else {
      const ErrorCurve c = error_curve(r.score.errors), h = error_curve(r.score.chance);
      item["matches"] = c.count;
      item["curve"] = c.fraction;
      item["mean"] = c.mean_fraction;
      item["mean_error"] = c.mean_error;
      item["chance_mean"] = h.mean_fraction;
    }
    per_pair.push_back(item);
  }
  const nlohmann::json report = {{"manifest", o.manifest},
                                 {"method", to_string(o.match.method)},
                                 {"settings", match_settings(o.match)},
                                 {"vertices", o.intake.vertices},
                                 {"dense", o.match.dense_rows},
                                 {"error_samples", o.samples},
                                 {"thresholds", p.curve.thresholds},
                                 {"curve", p.curve.fraction},
                                 {"chance", p.chance.fraction},
                                 {"mean", p.curve.mean_fraction},
                                 {"chance_mean", p.chance.mean_fraction},
                                 {"mean_error", p.curve.mean_error},
                                 {"chance_mean_error", p.chance.mean_error},
                                 {"matches", p.curve.count},
                                 {"pairs", per_pair}};
  print_json(report);
}

void print_text_report(const EvaluateOptions& o, const std::vector<ManifestEntry>& entries,
                       const std::vector<PairResult>& results, const Pooled& p) {
  const ErrorCurve &curve = p.curve, &chance = p.chance;
  std::cout << "# " << results.size() - p.failed_pairs << " unordered same-class pairs (A the earlier manifest row), "
            << curve.count << " matches; error = geodesic distance on resampled B / sqrt(area B)\n";
  std::cout << "# " << match_settings(o.match) << " vertices=" << o.intake.vertices << "\n";
  std::cout << "pair\twithin 0.25\tmean\tmean error\tchance mean\n";
  for (const auto& r : results) {
    std::cout << entries[r.a].file << " -> " << entries[r.b].file;
    if (!r.error.empty()) {
      std::cout << "\tfailed: " << r.error << '\n';
      continue;
    }
    const ErrorCurve c = error_curve(r.score.errors), h = error_curve(r.score.chance);
    std::cout << '\t' << fixed(c.fraction.back(), 3) << '\t' << fixed(c.mean_fraction, 3) << '\t'
              << fixed(c.mean_error, 3) << '\t' << fixed(h.mean_fraction, 3) << '\n';
  }
  std::cout << "\nerror\tmatches\tchance\n";
  for (std::size_t k = 0; k < curve.thresholds.size(); ++k)
    std::cout << fixed(curve.thresholds[k], 2) << '\t' << fixed(curve.fraction[k], 3) << '\t'
              << fixed(chance.fraction[k], 3) << '\n';
  std::cout << "mean\t" << fixed(curve.mean_fraction, 3) << '\t' << fixed(chance.mean_fraction, 3) << '\n';
  std::cout << "mean error\t" << fixed(curve.mean_error, 3) << '\t' << fixed(chance.mean_error, 3) << '\n';
}

void run_evaluate_matches(const EvaluateOptions& o) {
  const DescriptorOptions descriptor = checked_match_options(o.match);
  check_outputs({{"--plot", o.plot}}, inputs_with_members({}, {o.manifest}));
  const std::vector<ManifestEntry> entries = read_manifest(o.manifest);
  std::vector<std::string> labels;
  for (const auto& entry : entries) labels.push_back(entry.label);
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = same_class_pairs(labels);
  if (pairs.empty()) throw InvalidInput(o.manifest + ": no two meshes share a class, so nothing to match");

  const int threads = resolve_threads(o.threads);
  std::vector<PairResult> results;
  if (o.match.method == MatchMethod::FunctionalMap) {
    const auto shapes = describe_used<DenseShape>(entries, pairs, threads, [&](const std::string& file, int) {
      return read_dense_shape(file, o.intake, o.match.dense, repair_warnings(file));
    });
    const int pair_threads = threads_per_item(threads, pairs.size());
    results = score_pairs(
        o, entries, pairs, shapes, threads, [&](const DenseShape& a, const DenseShape& b, unsigned long long seed) {
          return score_dense_map(a, b, dense_match(a, b, o.match.dense, pair_threads), o.samples, seed);
        });
  } else {
    const auto shapes = describe_used<PointShape>(entries, pairs, threads, [&](const std::string& file, int chart) {
      return describe_points(file, o.intake, descriptor, o.match.dense_rows, chart, repair_warnings(file));
    });
    results = score_pairs(o, entries, pairs, shapes, threads, score_pair);
  }
  const Pooled pooled = pool(results, o.manifest);
  if (!o.plot.empty()) write_plot(o.plot, pooled, pairs.size());
  if (o.json)
    print_json_report(o, entries, results, pooled);
  else
    print_text_report(o, entries, results, pooled);
  // A failed mesh fails (skips) its pairs.
  if (pooled.failed_pairs > 0) throw Error(failure_summary(o.manifest, pooled.failed_pairs, pairs.size(), "pairs"));
}

}  // namespace

Command make_evaluate_matches_command(CLI::App& parent) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* app = parent.add_subcommand(
      "evaluate-matches",
      "Geodesic-error curve of `isc match` on a manifest whose classes share vertex numbering (TOSCA): every "
      "unordered same-class pair, A (earlier row) matched to B, error = geodesic distance on B (heat method, "
      "resampled B) from the match to the true partner, over sqrt(area); with the chance level (partners shuffled)");
  app->add_option("manifest", options->manifest, "CSV with header file,class (paths relative to it)")->required();
  app->add_flag("--json", options->json,
                "Print {\"method\", \"thresholds\", \"curve\", \"chance\", \"mean\", \"chance_mean\", \"mean_error\", "
                "\"chance_mean_error\", \"matches\", \"pairs\": [...]} as JSON");
  app->add_option("--plot", options->plot, "Write the curves as a PNG line chart");
  app->add_option("--seed", options->seed, "Seed of the chance level's shuffles (pair k uses seed + k)")
      ->capture_default_str();
  app->add_option("--threads", options->threads,
                  "Meshes described, and pairs scored, at once (0: one per core); results are the same for any")
      ->check(whole_number())
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  app->add_option("--error-samples", options->samples,
                  "fmap: score this many input vertices of A per pair, drawn with --seed (0: every vertex)")
      ->capture_default_str();
  add_mesh_options(*app, options->intake);
  add_match_options(*app, options->match);
  return {app, [options] { run_evaluate_matches(*options); }};
}

}  // namespace isc::cli
