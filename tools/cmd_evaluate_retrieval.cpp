// isc evaluate-retrieval MANIFEST: the all-versus-all distance matrix of a
// labelled set and the SHREC 2007 track's retrieval measures (nearest
// neighbour, first and second tier, E-measure, DCG, the precision–recall
// curve), overall and per class. By default every pair is scored as the
// default `isc classify` scores a query against the shipped bank's
// members, so the NN rate is that classifier's leave-one-out accuracy.

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "batch.h"
#include "isc/classify/distance.h"
#include "isc/classify/retrieval.h"
#include "isc/core/atomic_file.h"
#include "isc/pipeline/output_check.h"
#include "isc/pipeline/scoring.h"
#include "isc/report/curve_plot.h"
#include "isc/report/plot.h"
#include "parameter_options.h"
#include "progress.h"

namespace isc::cli {

namespace {

namespace fs = std::filesystem;

struct RetrievalOptions {
  std::string manifest;
  std::string bank;
  ScoringOptions scoring;  ///< as given (by, normalization and points: the bank's unless given)
  bool json = false;
  std::string distances_csv;
  std::string plot;
  MeshOptions intake;
  DescriptorOptions descriptor;
  BatchOptions batch;
};

/// What the run scores with: the bank's parameters with the options given
/// on the command line put over them.
struct RetrievalSetup {
  std::string bank_path;
  DescriptorOptions descriptor;
  ScoringOptions scoring;
  int points = 0;  ///< per-point rows for matching and fused (0: template scoring)
  std::string description;
};

RetrievalSetup set_up_retrieval(RetrievalOptions& o) {
  RetrievalSetup s;
  s.bank_path = o.bank.empty() ? default_bank_path() : o.bank;
  const TemplateBank bank = read_bank(s.bank_path);
  PairScoring scoring;
  try {
    scoring = pair_scoring(bank, o.batch.given, o.descriptor, o.scoring, o.intake);
  } catch (const ScoringConflict& e) {
    switch (e.kind) {
      case ScoringConflict::Kind::TemplateOnly:
        throw UsageError("--metric and --normalization go with --by template");
      case ScoringConflict::Kind::PointsOnly:
        throw UsageError("--points goes with --by matching or fused");
      case ScoringConflict::Kind::NoPoints:
        throw UsageError("--points must be at least 1 with --by matching or fused");
    }
    throw;
  } catch (const ParameterError& e) {
    throw UsageError(e.what());
  }
  s.descriptor = scoring.descriptor;
  s.scoring = scoring.scoring;
  s.points = scoring.points;
  s.description = s.scoring.by == ScoringMethod::Matching ? "matching on " + std::to_string(s.points) + " points"
                  : s.scoring.by == ScoringMethod::Fused
                      ? "fused (matching on " + std::to_string(s.points) + " points, Shape-DNA, shell harmonics)"
                      : to_string(s.scoring.metric) + ", " + to_string(s.scoring.normalization) + " columns";
  return s;
}

std::string distance_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

struct RetrievalRun {
  std::vector<std::string> classes;
  std::vector<std::string> files;  ///< the items that were described
  std::vector<int> labels;
  Eigen::MatrixXd distances;
  RetrievalEvaluation evaluation;
  std::size_t listed = 0, failed = 0;
};

std::string distances_csv(const RetrievalRun& run) {
  std::ostringstream out;
  out << "file";
  for (const auto& f : run.files) out << ',' << csv(f);
  out << '\n';
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    out << csv(run.files[i]);
    for (std::size_t j = 0; j < run.files.size(); ++j)
      out << ',' << distance_text(run.distances(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    out << '\n';
  }
  return out.str();
}

nlohmann::json scores_json(const RetrievalScores& s) {
  return {{"nn", s.nn},
          {"first_tier", s.first_tier},
          {"second_tier", s.second_tier},
          {"e_measure", s.e_measure},
          {"dcg", s.dcg},
          {"n", s.n}};
}

void print_json_report(const RetrievalRun& run, const RetrievalSetup& setup) {
  const RetrievalEvaluation& e = run.evaluation;
  nlohmann::json out = scores_json(e.overall);
  nlohmann::json classes = nlohmann::json::array();
  for (std::size_t c = 0; c < run.classes.size(); ++c) {
    nlohmann::json entry = {{"class", run.classes[c]}};
    entry.update(scores_json(e.classes[c]));
    classes.push_back(entry);
  }
  nlohmann::json nearest = nlohmann::json::array();
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    const int j = e.nearest[i];
    nearest.push_back(
        {{"file", run.files[i]},
         {"class", run.classes[static_cast<std::size_t>(run.labels[i])]},
         {"nearest", j < 0 ? nlohmann::json(nullptr) : nlohmann::json(run.files[static_cast<std::size_t>(j)])},
         {"nearest_class",
          j < 0 ? nlohmann::json(nullptr)
                : nlohmann::json(run.classes[static_cast<std::size_t>(run.labels[static_cast<std::size_t>(j)])])}});
  }
  out["classes"] = classes;
  out["precision_recall"] = {{"recall", e.recall}, {"precision", e.precision}};
  out["unscored"] = e.unscored;
  out["failed"] = run.failed;
  out["scoring"] = setup.description;
  out["descriptor"] = to_string(setup.descriptor);
  out["items"] = nearest;
  print_json(out);
}

void print_retrieval_text(const RetrievalRun& run, const RetrievalSetup& setup, const std::string& manifest) {
  const RetrievalEvaluation& e = run.evaluation;
  std::cout << "Retrieval on " << manifest << " (n = " << e.overall.n << ", " << run.classes.size() << " classes"
            << (run.failed ? ", " + std::to_string(run.failed) + " failed" : "")
            << (e.unscored ? ", " + std::to_string(e.unscored) + " alone in their class, not scored" : "")
            << "): " << setup.description << "\n\n";
  std::size_t width = 9;
  for (const auto& c : run.classes) width = std::max(width, c.size() + 2);
  const auto w = static_cast<int>(width);
  std::cout << std::left << std::setw(w) << "class" << std::right << std::setw(5) << "n" << std::setw(9) << "NN"
            << std::setw(9) << "1-tier" << std::setw(9) << "2-tier" << std::setw(9) << "E" << std::setw(9) << "DCG"
            << '\n';
  const auto line = [&](const std::string& name, const RetrievalScores& s) {
    std::cout << std::left << std::setw(w) << name << std::right << std::setw(5) << s.n << std::setw(9) << percent(s.nn)
              << std::setw(9) << percent(s.first_tier) << std::setw(9) << percent(s.second_tier) << std::setw(9)
              << percent(s.e_measure) << std::setw(9) << percent(s.dcg) << '\n';
  };
  for (std::size_t c = 0; c < run.classes.size(); ++c) line(run.classes[c], e.classes[c]);
  line("all", e.overall);
}

/// The manifest's meshes described (failures left out of the run).
std::vector<LabelledDescriptor> describe_retrieval_items(const RetrievalOptions& o, const RetrievalSetup& setup,
                                                         RetrievalRun& run) {
  LabelledSet set = describe_manifest(o.manifest, {}, o.intake, setup.descriptor, o.batch, setup.points);
  for (const auto& item : set.items) {
    run.files.push_back(item.source);
    run.labels.push_back(item.label);
  }
  run.classes = std::move(set.classes);
  run.listed = set.listed;
  run.failed = set.failed;
  return std::move(set.items);
}

void run_evaluate_retrieval(RetrievalOptions o) {
  const RetrievalSetup setup = set_up_retrieval(o);
  check_outputs({{"--distances", o.distances_csv}, {"--plot", o.plot}},
                inputs_with_members({setup.bank_path}, {o.manifest}));
  RetrievalRun run;
  const std::vector<LabelledDescriptor> items = describe_retrieval_items(o, setup, run);
  {
    ProgressLine line;
    StageProgress progress(line.callbacks(), "ranked", items.size());
    run.distances = pairwise_distances(items, setup.scoring, o.batch.threads,
                                       [&progress](std::size_t, std::size_t) { progress.finish(); });
  }
  run.evaluation = evaluate_retrieval(run.distances, run.labels, run.classes.size());
  if (o.json)
    print_json_report(run, setup);
  else
    print_retrieval_text(run, setup, o.manifest);
  // The plot and the distances appear together or not at all.
  std::optional<AtomicFile> plot;
  if (!o.plot.empty()) {
    plot.emplace(o.plot);
    const RetrievalEvaluation& e = run.evaluation;
    std::vector<double> recall = {0.0};
    std::vector<double> precision = {e.precision.front()};
    recall.insert(recall.end(), e.recall.begin(), e.recall.end());
    precision.insert(precision.end(), e.precision.begin(), e.precision.end());
    const cv::Mat chart = line_chart(
        recall, {{"isc: " + setup.description, precision}},
        "Precision-recall, " + fs::path(o.manifest).filename().string() + " (n = " + std::to_string(e.overall.n) + ")",
        "recall", "precision (interpolated)");
    plot->fill([&](const std::string& temp) { write_png(temp, chart); });
  }
  std::optional<AtomicFile> distances;
  if (!o.distances_csv.empty()) {
    const std::string text = distances_csv(run);
    distances.emplace(o.distances_csv);
    write_temporary(*distances, [&](std::ostream& out) { out << text; });
  }
  std::vector<AtomicFile*> outputs;
  if (plot) outputs.push_back(&*plot);
  if (distances) outputs.push_back(&*distances);
  commit_together(outputs);
  if (run.failed > 0)
    throw Error(failure_summary(o.manifest, run.failed, run.listed, "meshes", "; the measures cover the others"));
}

}  // namespace

Command make_evaluate_retrieval_command(CLI::App& parent) {
  auto options = std::make_shared<RetrievalOptions>();
  CLI::App* app = parent.add_subcommand(
      "evaluate-retrieval",
      "Retrieval measures of a labelled set (NN, first and second tier, E-measure, DCG, precision-recall), "
      "every mesh scored against every other as classify scores a query against a bank's members");
  app->add_option("manifest", options->manifest, "Labelled manifest (CSV: file,class)")->required();
  app->add_option("--bank", options->bank,
                  "Take the descriptor parameters, vertices and column normalization from this bank (default: the "
                  "shipped 20-class bank); the options below override them one by one");
  Binding scoring;
  scoring.only = {"by", "metric", "normalization", "points"};
  add_parameter_options(*app, options->scoring, scoring);
  app->add_flag("--json", options->json,
                "Print {\"nn\", \"first_tier\", \"second_tier\", \"e_measure\", \"dcg\", \"n\", \"classes\": "
                "[{\"class\", ...}], \"precision_recall\", ...} as JSON");
  app->add_option("--distances", options->distances_csv,
                  "Write the distance matrix to this CSV file (header file,<file 1>,...; lower is more similar)");
  app->add_option("--plot", options->plot, "Write the precision-recall curve to this PNG file");
  add_mesh_options(*app, options->intake);
  add_descriptor_options(*app, options->descriptor);
  add_batch_options(*app, options->batch);
  app->footer(
      "Descriptor options and --vertices left out take the bank's values (not the defaults shown), so that with "
      "no options the scores are those of the default `isc classify`.");
  return {app, [options, app] {
            options->batch.given = given_options(*app);
            run_evaluate_retrieval(*options);
          }};
}

}  // namespace isc::cli
