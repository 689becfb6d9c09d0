#include "isc/classify.h"

#include <algorithm>
#include <exception>
#include <functional>
#include <limits>
#include <thread>
#include <utility>

#include "isc/exceptions.h"

namespace isc {

namespace {

/// Scores per class start at the metric's worst; offer() keeps each class's
/// best template; finished() picks the best class (ties: the first).
struct ClassScores {
  MatchMetric metric;
  Prediction p;
  ClassScores(MatchMetric m, std::size_t classes) : metric(m) { p.class_scores.assign(classes, worst_score(m)); }
  void offer(int label, double s) {
    double& best = p.class_scores[static_cast<std::size_t>(label)];
    if (better_score(metric, s, best)) best = s;
  }
  Prediction finished() {
    p.label = 0;
    for (std::size_t c = 1; c < p.class_scores.size(); ++c)
      if (better_score(metric, p.class_scores[c], p.class_scores[static_cast<std::size_t>(p.label)]))
        p.label = static_cast<int>(c);
    p.score = p.class_scores[static_cast<std::size_t>(p.label)];
    return std::move(p);
  }
};

/// The query already normalized with the bank's normalization.
Prediction classify_normalized(const TemplateBank& bank, const cv::Mat& query, MatchMetric metric) {
  ClassScores scores(metric, bank.classes.size());
  for (const auto& t : bank.templates) scores.offer(t.label, match_score(query, t.matrix, metric));
  return scores.finished();
}

std::vector<Prediction> classify_all_normalized(const TemplateBank& bank, const cv::Mat& query) {
  std::vector<Prediction> out;
  for (auto metric : all_metrics()) out.push_back(classify_normalized(bank, query, metric));
  return out;
}

void check_query_shape(const TemplateBank& bank, const cv::Mat& descriptor) {
  if (bank.templates.empty()) throw InvalidInput("classify: the bank has no templates");
  const cv::Mat& t = bank.templates.front().matrix;
  if (descriptor.type() != CV_32FC1 || descriptor.size() != t.size())
    throw InvalidInput("classify: the descriptor is " + std::to_string(descriptor.rows) + "x" +
                       std::to_string(descriptor.cols) + ", the bank's templates are " + std::to_string(t.rows) +
                       "x" + std::to_string(t.cols));
}

cv::Mat checked_query(const TemplateBank& bank, const cv::Mat& descriptor) {
  check_query_shape(bank, descriptor);
  return normalize_columns(descriptor, bank.settings.normalization);
}

MetricResult empty_result(MatchMetric metric, std::size_t classes) {
  MetricResult r;
  r.metric = metric;
  r.confusion.assign(classes, std::vector<int>(classes, 0));
  return r;
}

void finish(Evaluation& e) {
  for (auto& m : e.metrics) m.error_rate = e.n > 0 ? static_cast<double>(m.errors) / e.n : 0.0;
}

void record(Evaluation& e, int truth, std::vector<Prediction> predictions) {
  for (std::size_t m = 0; m < e.metrics.size(); ++m) {
    const int guess = predictions[m].label;
    ++e.metrics[m].confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(guess)];
    if (guess != truth) ++e.metrics[m].errors;
  }
  e.predictions.push_back(std::move(predictions));
  ++e.n;
}

/// Runs f(i) for i in [0, n) on `threads` threads (0: one per core), item i
/// on thread i mod threads; rethrows the first error by item order.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));
  std::vector<std::exception_ptr> errors(n);
  auto run = [&](std::size_t first) {
    for (std::size_t i = first; i < n; i += static_cast<std::size_t>(threads)) {
      try {
        f(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    run(0);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(run, static_cast<std::size_t>(t));
    for (auto& t : pool) t.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Leave-one-out predictions when every member is a template (BankMode::All):
/// the bank without item i holds exactly the other items, so each pair is
/// matched once per metric and the score serves both directions (for two
/// descriptors of one size every OpenCV metric is symmetric in its
/// arguments). Half the cv::matchTemplate calls of building n banks, and the
/// predictions are those of classify() against each such bank. Row i of the
/// pair triangle runs on thread i mod T, each thread keeps its own best score
/// per (item, class, metric), and the tables merge by the metric's order, so
/// the result does not depend on T; memory is T·n·classes·metrics scores.
std::vector<std::vector<Prediction>> leave_one_out_all(const std::vector<std::string>& classes,
                                                       const std::vector<LabelledDescriptor>& items,
                                                       const std::vector<LabelledDescriptor>& normalized,
                                                       const DescriptorOptions& options, std::size_t vertices,
                                                       const BankSettings& prenormalized, int threads) {
  // The same checks as the banks would make (labels, shapes), once.
  const TemplateBank whole = build_bank(classes, normalized, options, vertices, prenormalized);
  for (const auto& item : items) check_query_shape(whole, item.matrix);
  const std::size_t n = items.size(), C = classes.size();
  const auto& metrics = all_metrics();
  const std::size_t M = metrics.size();
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto T = std::min<std::size_t>(static_cast<std::size_t>(threads), n);
  auto at = [&](std::size_t item, std::size_t label, std::size_t m) { return (item * C + label) * M + m; };
  std::vector<std::vector<double>> tables(T);
  parallel_for(T, static_cast<int>(T), [&](std::size_t t) {
    auto& best = tables[t];
    best.resize(n * C * M);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t m = 0; m < M; ++m) best[at(i, c, m)] = worst_score(metrics[m]);
    for (std::size_t i = t; i < n; i += T)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t m = 0; m < M; ++m) {
          const double s = match_score(normalized[i].matrix, normalized[j].matrix, metrics[m]);
          double& for_i = best[at(i, static_cast<std::size_t>(items[j].label), m)];
          double& for_j = best[at(j, static_cast<std::size_t>(items[i].label), m)];
          if (better_score(metrics[m], s, for_i)) for_i = s;
          if (better_score(metrics[m], s, for_j)) for_j = s;
        }
  });
  std::vector<std::vector<Prediction>> predictions(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t m = 0; m < M; ++m) {
      ClassScores scores(metrics[m], C);
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t t = 0; t < T; ++t) scores.offer(static_cast<int>(c), tables[t][at(i, c, m)]);
      predictions[i].push_back(scores.finished());
    }
  return predictions;
}

Evaluation start(const std::vector<std::string>& classes) {
  Evaluation e;
  e.classes = classes;
  for (auto metric : all_metrics()) e.metrics.push_back(empty_result(metric, classes.size()));
  return e;
}

}  // namespace

Prediction classify(const TemplateBank& bank, const cv::Mat& descriptor, MatchMetric metric) {
  return classify_normalized(bank, checked_query(bank, descriptor), metric);
}

std::vector<Prediction> classify_all(const TemplateBank& bank, const cv::Mat& descriptor) {
  return classify_all_normalized(bank, checked_query(bank, descriptor));
}

Evaluation evaluate(const TemplateBank& bank, const std::vector<LabelledDescriptor>& test, int threads) {
  Evaluation e = start(bank.classes);
  for (const auto& item : test)
    if (item.label < 0 || item.label >= static_cast<int>(bank.classes.size()))
      throw InvalidInput("evaluate: label out of range for " + item.source);
  std::vector<std::vector<Prediction>> predictions(test.size());
  parallel_for(test.size(), threads, [&](std::size_t i) { predictions[i] = classify_all(bank, test[i].matrix); });
  for (std::size_t i = 0; i < test.size(); ++i) record(e, test[i].label, std::move(predictions[i]));
  finish(e);
  return e;
}

Evaluation evaluate_leave_one_out(const std::vector<std::string>& classes,
                                  const std::vector<LabelledDescriptor>& items, const DescriptorOptions& options,
                                  std::size_t vertices, const BankSettings& settings, int threads) {
  if (items.size() < 2) throw InvalidInput("leave-one-out needs at least two meshes");
  Evaluation e = start(classes);
  // Normalization is per descriptor: done once here, not in every bank.
  std::vector<LabelledDescriptor> normalized = items;
  for (auto& item : normalized) item.matrix = normalize_columns(item.matrix, settings.normalization);
  BankSettings prenormalized = settings;
  prenormalized.normalization = ColumnNormalization::None;
  std::vector<std::vector<Prediction>> predictions(items.size());
  if (settings.mode == BankMode::All) {
    predictions = leave_one_out_all(classes, items, normalized, options, vertices, prenormalized, threads);
    for (std::size_t i = 0; i < items.size(); ++i) record(e, items[i].label, std::move(predictions[i]));
    finish(e);
    return e;
  }
  parallel_for(items.size(), threads, [&](std::size_t i) {
    std::vector<LabelledDescriptor> rest;
    rest.reserve(items.size() - 1);
    for (std::size_t j = 0; j < items.size(); ++j)
      if (j != i) rest.push_back(normalized[j]);  // cv::Mat copies share the data
    TemplateBank bank = build_bank(classes, rest, options, vertices, prenormalized);
    bank.settings = settings;
    check_query_shape(bank, items[i].matrix);
    predictions[i] = classify_all_normalized(bank, normalized[i].matrix);
  });
  for (std::size_t i = 0; i < items.size(); ++i) record(e, items[i].label, std::move(predictions[i]));
  finish(e);
  return e;
}

}  // namespace isc
