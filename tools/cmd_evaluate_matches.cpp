// isc evaluate-matches MANIFEST: how well `isc match` finds true
// correspondences. Within a class of the manifest every mesh shares its
// vertex numbering (TOSCA poses), so vertex i of A truly corresponds to
// vertex i of B. For every unordered same-class pair (A the earlier row),
// A's points are matched to B's, and each match a → b is scored by the
// geodesic distance on B between b and a's true partner, over √area(B):
// the standard cumulative geodesic-error curve, beside the chance level.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.h"
#include "isc/correspondence/correspondence.h"
#include "isc/pipeline/match_evaluation.h"
#include "isc/pipeline/output_check.h"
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

std::string fixed(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

void write_plot(const std::string& path, const MatchEvaluation& p, std::size_t pairs) {
  const cv::Mat image =
      line_chart(p.curve.thresholds,
                 {{"isc match (mean " + fixed(p.curve.mean_fraction, 3) + ")", p.curve.fraction},
                  {"chance: partners shuffled (mean " + fixed(p.chance.mean_fraction, 3) + ")", p.chance.fraction}},
                 "Geodesic error of " + std::to_string(p.curve.count) + " matches, " +
                     std::to_string(pairs - p.failed_pairs) + " pairs",
                 "geodesic error / sqrt(area)", "fraction of matches");
  write_png(path, image);
}

void print_json_report(const EvaluateOptions& o, const MatchEvaluation& p) {
  const std::vector<ManifestEntry>& entries = p.entries;
  const std::vector<PairResult>& results = p.pairs;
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

void print_text_report(const EvaluateOptions& o, const MatchEvaluation& p) {
  const std::vector<ManifestEntry>& entries = p.entries;
  const std::vector<PairResult>& results = p.pairs;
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
  MatchEvaluationOptions run;
  run.seed = o.seed;
  run.threads = o.threads;
  run.error_samples = o.samples;
  ProgressLine line;
  const MatchEvaluation evaluation =
      o.match.method == MatchMethod::FunctionalMap
          ? evaluate_dense_matches(o.manifest, o.intake, o.match.dense, run, line.callbacks())
          : evaluate_point_matches(o.manifest, o.intake, descriptor, o.match.dense_rows, run, line.callbacks());
  if (!o.plot.empty()) write_plot(o.plot, evaluation, evaluation.pairs.size());
  if (o.json)
    print_json_report(o, evaluation);
  else
    print_text_report(o, evaluation);
  // A failed mesh fails (skips) its pairs.
  if (evaluation.failed_pairs > 0)
    throw Error(failure_summary(o.manifest, evaluation.failed_pairs, evaluation.pairs.size(), "pairs"));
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
