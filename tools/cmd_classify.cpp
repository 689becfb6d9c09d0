// isc classify MESH... [--bank BANK] [--by fused|matching|template]
// [--metric NAME|all] [--json]: the class of each mesh against a template
// bank, by the fused distance (the default), by matching cost or by
// cv::matchTemplate.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "batch.h"
#include "flag_names.h"
#include "isc/classify/classify.h"
#include "isc/classify/distance.h"
#include "isc/classify/template_bank.h"
#include "isc/pipeline/scoring.h"
#include "parameter_options.h"
#include "progress.h"

namespace isc::cli {

namespace {

struct ClassifyOptions {
  std::vector<std::string> meshes;
  std::string bank;
  ScoringOptions scoring;  ///< by and metric, as given (by: the bank's default unless given)
  bool json = false;
  MeshOptions intake;
  DescriptorOptions descriptor;
  BatchOptions batch;
};

std::string format_score(double score) {
  std::ostringstream out;
  out << std::setprecision(6) << score;
  return out.str();
}

/// The scoring asked for (query_scoring) with the flags' wording of its errors.
QueryScoring chosen_scoring(const ClassifyOptions& o, const std::string& bank_path, const TemplateBank& bank) {
  std::optional<ScoringMethod> by;
  if (o.batch.was_given("by")) by = o.scoring.by;
  std::optional<std::vector<MatchMetric>> metrics;
  if (o.batch.was_given("metric")) metrics = o.scoring.metrics();
  try {
    return query_scoring(bank, by, metrics);
  } catch (const ScoringConflict&) {
    throw UsageError("--metric goes with --by template");
  } catch (const ScoringUnavailable& e) {
    throw UsageError(bank_path + ": " + e.what());
  }
}

/// Prints each prediction of one mesh (unless --json) and returns them as
/// JSON {"<method>": {"class", "score"}}.
nlohmann::json show_predictions(const ClassifyOptions& o, const TemplateBank& bank, const std::string& mesh,
                                const std::vector<std::pair<std::string, Prediction>>& results) {
  nlohmann::json predictions = nlohmann::json::object();
  for (const auto& [method, p] : results) {
    const std::string& name = bank.classes[static_cast<std::size_t>(p.label)];
    predictions[method] = {{"class", name}, {"score", p.score}};
    if (method == kFusedName) predictions[method]["unknown"] = p.unknown;
    if (o.json) continue;
    const std::string unknown =
        p.unknown ? ", unknown: farther than 95% of the bank's members are from their nearest" : "";
    if (results.size() == 1)
      std::cout << mesh << ": " << name << " (" << method << " " << format_score(p.score) << unknown << ")\n";
    else
      std::cout << mesh << "  " << std::left << std::setw(14) << method << std::setw(12) << name
                << format_score(p.score) << '\n';
  }
  return predictions;
}

void run_classify(ClassifyOptions o) {
  const std::string bank_path = o.bank.empty() ? default_bank_path() : o.bank;
  const TemplateBank bank = read_bank(bank_path);
  // Descriptors are computed with the bank's parameters; an explicit
  // option that disagrees is refused rather than silently ignored.
  conform_to_bank(bank_path, bank, o.batch, o.descriptor, o.intake);
  const QueryScoring scoring = chosen_scoring(o, bank_path, bank);
  const BatchResult described = describe_meshes(o.meshes, o.intake, bank.options, o.batch, scoring.points);
  nlohmann::json report = nlohmann::json::array();
  for (std::size_t i = 0; i < o.meshes.size(); ++i) {
    if (!described.descriptors[i]) {
      report.push_back({{"file", o.meshes[i]}, {"error", with_flags(described.errors[i])}});
      continue;
    }
    const auto results = classify_query(bank, scoring.by, scoring.metrics, *described.descriptors[i],
                                        described.points[i], described.globals[i], o.batch.threads);
    report.push_back({{"file", o.meshes[i]}, {"predictions", show_predictions(o, bank, o.meshes[i], results)}});
  }
  if (o.json) print_json(report);
  if (described.failed > 0 && o.meshes.size() == 1) throw AlreadyReported(described.errors.front());
  if (described.failed > 0) throw Error(failure_summary("", described.failed, o.meshes.size()));
}

}  // namespace

Command make_classify_command(CLI::App& parent) {
  auto options = std::make_shared<ClassifyOptions>();
  CLI::App* app = parent.add_subcommand(
      "classify", "Classify meshes against a template bank (fused distance, matching cost or template matching)");
  app->add_option("meshes", options->meshes, "Mesh files (.off, .ply, .obj, .stl)")->required();
  app->add_option("--bank", options->bank, "Template bank (default: the shipped 20-class SHREC 2007 bank)");
  Binding scoring;
  scoring.only = {"metric", "by"};
  scoring.automatic = true;  // --metric all
  scoring.helps = {{"metric", "cv::matchTemplate metric", ""},
                   {"by", "How the mesh is compared with the templates",
                    " (fused and matching need a bank built with --points). Default: fused when the bank has global "
                    "descriptors, else template; --metric alone means template"}};
  add_parameter_options(*app, options->scoring, scoring);
  app->add_flag("--json", options->json,
                "Print [{\"file\", \"predictions\": {\"<metric>\": {\"class\", \"score\"}}}] as JSON; with --by "
                "fused also \"unknown\": true when the mesh is farther from every member than 95% of the bank's "
                "members are from their nearest other member (\"class\" is then only the nearest)");
  add_mesh_options(*app, options->intake);
  add_descriptor_options(*app, options->descriptor);
  add_batch_options(*app, options->batch);
  return {app, [options, app] {
            options->batch.given = given_options(*app);
            run_classify(*options);
          }};
}

}  // namespace isc::cli
