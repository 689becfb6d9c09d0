// isc compare-metrics --bank BANK --test MANIFEST | --loo MANIFEST: the
// report's Table I (error rate per cv::matchTemplate metric), a confusion
// matrix per metric and the per-mesh predictions; text, Markdown or JSON,
// and pictures with --plot.

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "batch.h"
#include "isc/classify/classify.h"
#include "isc/classify/template_bank.h"
#include "isc/core/atomic_file.h"
#include "isc/pipeline/output_check.h"
#include "isc/report/plot.h"
#include "progress.h"

namespace isc::cli {

namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string bank;
  std::string test;
  std::string loo;
  BankSettings settings;  ///< with --loo; the points, when not given, resolved for the descriptor
  bool markdown = false;
  bool json = false;
  std::string plot_dir;
  std::string predictions_csv;
  MeshOptions intake;
  DescriptorOptions descriptor;
  BatchOptions batch;
};

struct Run {
  Evaluation evaluation;
  std::vector<std::string> files;    ///< per evaluated item
  std::vector<std::string> truths;   ///< per evaluated item
  std::string description;           ///< "leave-one-out on X" / "bank B on X"
  std::vector<std::string> classes;  ///< the bank's, or the manifest's for leave-one-out
  std::size_t listed = 0, failed = 0;
};

std::string predictions_csv(const Run& run) {
  std::ostringstream out;
  out << "file,class";
  for (const auto& m : run.evaluation.metrics) out << ',' << m.name;
  out << '\n';
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    out << csv(run.files[i]) << ',' << csv(run.truths[i]);
    for (const auto& p : run.evaluation.predictions[i])
      out << ',' << csv(run.evaluation.classes[static_cast<std::size_t>(p.label)]);
    out << '\n';
  }
  return out.str();
}

std::size_t best_metric(const Evaluation& e) {
  std::size_t best = 0;
  for (std::size_t m = 1; m < e.metrics.size(); ++m)
    if (e.metrics[m].errors < e.metrics[best].errors) best = m;
  return best;
}

void print_text(const Run& run) {
  const Evaluation& e = run.evaluation;
  std::cout << "Table I: error rate per metric, " << run.description << " (n = " << e.n << ", " << e.classes.size()
            << " classes" << (run.failed ? ", " + std::to_string(run.failed) + " failed" : "") << ")\n\n";
  std::cout << std::left << std::setw(16) << "metric" << std::setw(10) << "errors"
            << "error rate\n";
  for (const auto& m : e.metrics)
    std::cout << std::left << std::setw(16) << m.name << std::setw(10)
              << (std::to_string(m.errors) + "/" + std::to_string(e.n)) << percent(m.error_rate) << '\n';
  const auto& best = e.metrics[best_metric(e)];
  std::cout << "best: " << best.name << " (" << percent(best.error_rate) << ")\n";
  std::size_t width = 9;
  for (const auto& c : e.classes) width = std::max(width, c.size() + 2);
  for (const auto& m : e.metrics) {
    std::cout << "\nConfusion matrix, " << m.name << " (rows: true class, columns: predicted)\n";
    std::cout << std::setw(static_cast<int>(width)) << "";
    for (const auto& c : e.classes) std::cout << std::right << std::setw(static_cast<int>(width)) << c;
    std::cout << '\n';
    for (std::size_t i = 0; i < e.classes.size(); ++i) {
      std::cout << std::left << std::setw(static_cast<int>(width)) << e.classes[i];
      for (int count : m.confusion[i]) std::cout << std::right << std::setw(static_cast<int>(width)) << count;
      std::cout << '\n';
    }
  }
  std::cout << "\nPer-mesh predictions (CSV)\n" << predictions_csv(run);
}

void print_markdown(const Run& run) {
  const Evaluation& e = run.evaluation;
  std::cout << "## Table I: error rate per metric\n\n"
            << run.description << ", n = " << e.n << ", " << e.classes.size() << " classes"
            << (run.failed ? ", " + std::to_string(run.failed) + " failed" : "")
            << "\n\n| metric | errors | error rate |\n|---|---|---|\n";
  const std::size_t best = best_metric(e);
  for (std::size_t k = 0; k < e.metrics.size(); ++k) {
    const auto& m = e.metrics[k];
    const std::string name = k == best ? "**" + m.name + "**" : m.name;
    std::cout << "| " << name << " | " << m.errors << "/" << e.n << " | " << percent(m.error_rate) << " |\n";
  }
  for (const auto& m : e.metrics) {
    std::cout << "\n### Confusion matrix, " << m.name << "\n\nrows: true class, columns: predicted\n\n|  |";
    for (const auto& c : e.classes) std::cout << ' ' << c << " |";
    std::cout << "\n|---|";
    for (std::size_t c = 0; c < e.classes.size(); ++c) std::cout << "---|";
    std::cout << '\n';
    for (std::size_t i = 0; i < e.classes.size(); ++i) {
      std::cout << "| " << e.classes[i] << " |";
      for (int count : m.confusion[i]) std::cout << ' ' << count << " |";
      std::cout << '\n';
    }
  }
  std::cout << "\n### Per-mesh predictions\n\n```csv\n" << predictions_csv(run) << "```\n";
}

void print_run_json(const Run& run) {
  const Evaluation& e = run.evaluation;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& m : e.metrics)
    metrics[m.name] = {{"error_rate", m.error_rate}, {"errors", m.errors}, {"confusion", m.confusion}};
  nlohmann::json predictions = nlohmann::json::array();
  for (std::size_t i = 0; i < run.files.size(); ++i) {
    nlohmann::json per = nlohmann::json::object();
    for (const auto& p : e.predictions[i]) {
      const std::size_t m = static_cast<std::size_t>(&p - e.predictions[i].data());
      per[e.metrics[m].name] = {{"class", e.classes[static_cast<std::size_t>(p.label)]}, {"score", p.score}};
    }
    predictions.push_back({{"file", run.files[i]}, {"class", run.truths[i]}, {"predictions", per}});
  }
  const nlohmann::json out = {
      {"n", e.n},           {"classes", e.classes},      {"failed", run.failed}, {"run", run.description},
      {"metrics", metrics}, {"predictions", predictions}};
  print_json(out);
}

/// The plots, each written to a temporary file in `dir` and left in
/// `pending` to be committed with the run's other outputs.
void write_plots(const Run& run, const std::string& dir, std::vector<std::unique_ptr<AtomicFile>>& pending) {
  const auto stage = [&](const std::string& name, const cv::Mat& image) {
    pending.push_back(std::make_unique<AtomicFile>((fs::path(dir) / name).string()));
    pending.back()->fill([&](const std::string& temp) { write_png(temp, image); });
  };
  const Evaluation& e = run.evaluation;
  std::vector<std::string> names;
  std::vector<double> rates;
  for (const auto& m : e.metrics) {
    names.push_back(m.name);
    rates.push_back(m.error_rate);
  }
  stage("error_rates.png",
        bar_chart(names, rates, "Error rate per metric, " + run.description + " (n = " + std::to_string(e.n) + ")"));
  for (const auto& m : e.metrics)
    stage("confusion_" + m.name + ".png",
          confusion_heatmap(e.classes, m.confusion,
                            m.name + ": error " + percent(m.error_rate) + " (n = " + std::to_string(e.n) + ")"));
}

/// What a run tests: leave-one-out with these settings, or a bank file.
struct Setup {
  DescriptorOptions descriptor;
  BankSettings settings;  ///< leave-one-out's banks
  TemplateBank bank;      ///< --bank: the bank file
};

Setup set_up(CompareOptions& o) {
  if (o.loo.empty() && o.test.empty())
    throw UsageError("compare-metrics needs --loo MANIFEST or --bank BANK --test MANIFEST");
  Setup setup;
  if (!o.loo.empty()) {
    setup.descriptor = checked_descriptor_options(o.descriptor);
    setup.settings = with_default_points(o.settings, o.batch.was_given("points"), setup.descriptor);
    return setup;
  }
  if (o.batch.was_given("mode") || o.batch.was_given("normalization") || o.batch.was_given("points"))
    throw UsageError("--mode, --normalization and --points go with --loo (a bank has its own)");
  setup.bank = read_bank(o.bank);
  conform_to_bank(o.bank, setup.bank, o.batch, o.descriptor, o.intake);
  setup.descriptor = setup.bank.options;
  return setup;
}

/// Describes the manifest's meshes; the run's items are those that worked.
std::vector<LabelledDescriptor> describe_items(const CompareOptions& o, const Setup& setup, const std::string& manifest,
                                               Run& run) {
  LabelledSet set =
      describe_manifest(manifest, o.loo.empty() ? setup.bank.classes : std::vector<std::string>{}, o.intake,
                        setup.descriptor, o.batch, o.loo.empty() ? setup.bank.settings.points : setup.settings.points);
  for (const auto& item : set.items) run.files.push_back(item.source);
  run.truths = std::move(set.truths);
  run.classes = std::move(set.classes);
  run.listed = set.listed;
  run.failed = set.failed;
  return std::move(set.items);
}

void run_compare_metrics(CompareOptions o) {
  const Setup setup = set_up(o);
  // Before any work, and never over an input.
  check_outputs({{"--predictions", o.predictions_csv}}, inputs_with_members({o.bank}, {o.loo, o.test}));
  if (!o.plot_dir.empty()) check_output_folder(o.plot_dir);
  const std::string manifest = o.loo.empty() ? o.test : o.loo;
  Run run;
  const std::vector<LabelledDescriptor> items = describe_items(o, setup, manifest, run);
  if (!o.loo.empty()) {
    if (items.size() < 2) throw Error(manifest + ": leave-one-out needs at least two meshes that work");
    run.evaluation = evaluate_leave_one_out(run.classes, items, setup.descriptor, o.intake.vertices, setup.settings,
                                            o.batch.threads);
    run.description =
        "leave-one-out, bank mode " + to_string(o.settings.mode) + ", " + to_string(o.settings.normalization);
  } else {
    run.evaluation = evaluate(setup.bank, items, o.batch.threads);
    run.description = "bank " + fs::path(o.bank).filename().string() + " (" + to_string(setup.bank.settings.mode) + ")";
  }
  if (o.json)
    print_run_json(run);
  else if (o.markdown)
    print_markdown(run);
  else
    print_text(run);
  // The plots and the predictions appear together or not at all: the plots
  // wait in temporary files until the predictions are written.
  std::optional<OutputFolder> plot_folder;
  std::vector<std::unique_ptr<AtomicFile>> plots;
  if (!o.plot_dir.empty()) {
    plot_folder.emplace(o.plot_dir);
    write_plots(run, o.plot_dir, plots);
  }
  std::vector<AtomicFile*> outputs;
  for (const auto& plot : plots) outputs.push_back(plot.get());
  std::optional<AtomicFile> predictions;
  if (!o.predictions_csv.empty()) {
    const std::string text = predictions_csv(run);
    predictions.emplace(o.predictions_csv);
    write_temporary(*predictions, [&](std::ostream& out) { out << text; });
    outputs.push_back(&*predictions);
  }
  commit_together(outputs);
  if (run.failed > 0)
    throw Error(failure_summary(manifest, run.failed, run.listed, "meshes", "; the table covers the others"));
}

}  // namespace

Command make_compare_metrics_command(CLI::App& parent) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* app = parent.add_subcommand(
      "compare-metrics", "Table I: error rate and confusion matrix per metric, on a test set or leave-one-out");
  CLI::Option* bank = app->add_option("--bank", options->bank, "Template bank to test");
  CLI::Option* test = app->add_option("--test", options->test, "Labelled test manifest (CSV: file,class)");
  CLI::Option* loo = app->add_option("--loo", options->loo,
                                     "Leave-one-out on this manifest: each mesh classified by a bank built "
                                     "without it");
  bank->needs(test);
  test->needs(bank);
  loo->excludes(bank)->excludes(test);
  Binding with_loo;
  with_loo.help_prefix = "With --loo: ";
  // What the settings mean here: the leave-one-out runs' banks, and the table's rows.
  with_loo.helps = {
      {"mode", "With --loo: bank mode", ""},
      {"normalization", "With --loo: column normalization", ""},
      {"points",
       "With --loo: also classify by matching cost and by the fused distance (rows \"matching\" and \"fused\") on "
       "this many farthest-point samples per mesh (0: off; about 0.12 ms per pair of meshes at 30, 1.7 ms "
       "at 100). Default: 30, or every sample when --samples is fewer",
       ""}};
  add_parameter_options(*app, options->settings, with_loo);
  CLI::Option* markdown = app->add_flag("--markdown", options->markdown, "Print Markdown tables");
  CLI::Option* json = app->add_flag("--json", options->json,
                                    "Print {\"n\", \"metrics\": {\"<metric>\": {\"error_rate\", \"confusion\"}}, ...}");
  markdown->excludes(json);
  app->add_option("--plot", options->plot_dir, "Write error_rates.png and confusion_<metric>.png into this folder");
  app->add_option("--predictions", options->predictions_csv, "Also write the per-mesh predictions to this CSV file");
  add_mesh_options(*app, options->intake);
  add_descriptor_options(*app, options->descriptor);
  add_batch_options(*app, options->batch);
  return {app, [options, app] {
            options->batch.given = given_options(*app);
            run_compare_metrics(*options);
          }};
}

}  // namespace isc::cli
