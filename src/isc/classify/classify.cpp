#include "isc/classify/classify.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <utility>

#include "isc/classify/distance.h"
#include "isc/classify/fused_distance.h"
#include "isc/classify/template_products.h"
#include "isc/core/cancel.h"
#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/point_cost.h"

namespace isc {

namespace {

/// Scores per class start at the worst value; offer() keeps each class's
/// best template; finished() picks the best class (ties: the first).
struct ClassScores {
  bool lower;  ///< lower scores are better
  Prediction p;
  ClassScores(bool lower_is_better, std::size_t classes) : lower(lower_is_better) {
    p.class_scores.assign(classes, worst(lower));
  }
  static double worst(bool lower) {
    return lower ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  }
  static bool better(bool lower, double a, double b) { return lower ? a < b : a > b; }
  void offer(int label, double s) {
    double& best = p.class_scores[static_cast<std::size_t>(label)];
    if (better(lower, s, best)) best = s;
  }
  Prediction finished() {
    p.label = 0;
    for (std::size_t c = 1; c < p.class_scores.size(); ++c)
      if (better(lower, p.class_scores[c], p.class_scores[static_cast<std::size_t>(p.label)]))
        p.label = static_cast<int>(c);
    p.score = p.class_scores[static_cast<std::size_t>(p.label)];
    return std::move(p);
  }
};

/// A query's score against template t of the bank under a metric.
using TemplateScore = std::function<double(std::size_t t, MatchMetric metric)>;

Prediction classify_scored(const TemplateBank& bank, MatchMetric metric, const TemplateScore& score) {
  ClassScores scores(lower_is_better(metric), bank.classes.size());
  for (std::size_t t = 0; t < bank.templates.size(); ++t) scores.offer(bank.templates[t].label, score(t, metric));
  return scores.finished();
}

/// The query already normalized with the bank's normalization.
Prediction classify_normalized(const TemplateBank& bank, const cv::Mat& query, MatchMetric metric) {
  return classify_scored(bank, metric,
                         [&](std::size_t t, MatchMetric m) { return match_score(query, bank.templates[t].matrix, m); });
}

std::vector<Prediction> classify_all_scored(const TemplateBank& bank, const TemplateScore& score) {
  std::vector<Prediction> out;
  for (auto metric : all_metrics()) out.push_back(classify_scored(bank, metric, score));
  return out;
}

std::vector<Prediction> classify_all_normalized(const TemplateBank& bank, const cv::Mat& query) {
  return classify_all_scored(
      bank, [&](std::size_t t, MatchMetric m) { return match_score(query, bank.templates[t].matrix, m); });
}

/// The fused prediction of a query given its matching costs to each of the
/// bank's point sets.
Prediction fused_scored(const TemplateBank& bank, const GlobalDescriptor& global, const std::vector<double>& costs) {
  std::vector<ChannelDistances> d;
  d.reserve(bank.point_sets.size());
  for (std::size_t k = 0; k < bank.point_sets.size(); ++k)
    d.push_back(channel_distances(costs[k], global, bank.point_sets[k].global));
  ChannelDistances scale{};
  std::vector<double> column;
  for (std::size_t c = 0; c < scale.size(); ++c) {
    column.clear();
    for (const auto& row : d) column.push_back(row[c]);
    scale[c] = local_scale(column);
  }
  ClassScores scores(true, bank.classes.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    scores.offer(bank.point_sets[k].label, fused_distance(d[k], scale, bank.scales[k]));
  Prediction p = scores.finished();
  p.unknown = p.score > bank.unknown_above;
  return p;
}

/// Each of the bank's point sets as point_histograms, computed once for
/// every query matched against them.
std::vector<cv::Mat> point_set_histograms(const TemplateBank& bank) {
  std::vector<cv::Mat> out;
  out.reserve(bank.point_sets.size());
  for (const auto& t : bank.point_sets) out.push_back(point_histograms(t.matrix));
  return out;
}

/// The query's matching cost to each of the bank's point sets (`members`:
/// their point_set_histograms; empty: computed here), on `threads` threads;
/// `what` begins the error messages.
std::vector<double> matching_costs(const TemplateBank& bank, const std::vector<cv::Mat>& members, const cv::Mat& points,
                                   int threads, const std::string& what = "classify by matching") {
  if (bank.point_sets.empty())
    throw InvalidInput(what + ": the bank holds no per-point descriptors (build it with points=N)");
  const cv::Mat& first = bank.point_sets.front().matrix;
  if (points.type() != CV_32FC1 || points.rows < 1 || points.cols != first.cols)
    throw InvalidInput(what + ": the query has " + std::to_string(points.cols) + " columns per point, the bank's " +
                       "point sets " + std::to_string(first.cols));
  const std::vector<cv::Mat> own = members.empty() ? point_set_histograms(bank) : std::vector<cv::Mat>();
  const std::vector<cv::Mat>& sets = members.empty() ? own : members;
  const cv::Mat query = point_histograms(points);
  std::vector<double> costs(bank.point_sets.size());
  parallel_for(costs.size(), threads, [&](std::size_t k) { costs[k] = histogram_matching_cost(query, sets[k]); });
  return costs;
}

Prediction matching_scored(const TemplateBank& bank, const std::vector<double>& costs) {
  ClassScores scores(true, bank.classes.size());
  for (std::size_t k = 0; k < costs.size(); ++k) scores.offer(bank.point_sets[k].label, costs[k]);
  return scores.finished();
}

void check_query_shape(const TemplateBank& bank, const cv::Mat& descriptor) {
  if (bank.templates.empty()) throw InvalidInput("classify: the bank has no templates");
  const cv::Mat& t = bank.templates.front().matrix;
  if (descriptor.type() != CV_32FC1 || descriptor.size() != t.size())
    throw InvalidInput("classify: the descriptor is " + std::to_string(descriptor.rows) + "x" +
                       std::to_string(descriptor.cols) + ", the bank's templates are " + std::to_string(t.rows) + "x" +
                       std::to_string(t.cols));
}

cv::Mat checked_query(const TemplateBank& bank, const cv::Mat& descriptor) {
  check_query_shape(bank, descriptor);
  return normalize_columns(descriptor, bank.settings.normalization);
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

/// One way of scoring a pair of items, symmetric in the two.
struct PairScorer {
  bool lower;  ///< lower scores are better
  std::function<double(std::size_t, std::size_t)> score;
};

/// Leave-one-out by nearest member: for each item i and scorer k, the
/// prediction from the best score per class over the items j ≠ i — what a
/// bank of every other item gives. Each unordered pair is scored once (the
/// earlier item first) and serves both directions. Row i of the pair
/// triangle runs on thread i mod T, each thread keeps its own best score per
/// (item, class, scorer), and the tables merge by the scorer's order, so the
/// result does not depend on T; memory is T·n·classes·scorers values.
std::vector<std::vector<Prediction>> nearest_member(const std::vector<int>& labels, std::size_t C,
                                                    const std::vector<PairScorer>& scorers, int threads) {
  const std::size_t n = labels.size(), K = scorers.size();
  if (K == 0 || n == 0) return std::vector<std::vector<Prediction>>(n);
  const auto T = std::min<std::size_t>(static_cast<std::size_t>(resolve_threads(threads)), n);
  auto at = [&](std::size_t item, std::size_t label, std::size_t k) { return (item * C + label) * K + k; };
  std::vector<std::vector<double>> tables(T);
  run_threads(static_cast<int>(T), [&](int thread, int) {
    const auto t = static_cast<std::size_t>(thread);
    auto& best = tables[t];
    best.resize(n * C * K);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t k = 0; k < K; ++k) best[at(i, c, k)] = ClassScores::worst(scorers[k].lower);
    for (std::size_t i = t; i < n; i += T) {
      check_cancelled();  // a row of the pair triangle
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = 0; k < K; ++k) {
          const double s = scorers[k].score(i, j);
          double& for_i = best[at(i, static_cast<std::size_t>(labels[j]), k)];
          double& for_j = best[at(j, static_cast<std::size_t>(labels[i]), k)];
          if (ClassScores::better(scorers[k].lower, s, for_i)) for_i = s;
          if (ClassScores::better(scorers[k].lower, s, for_j)) for_j = s;
        }
    }
  });
  std::vector<std::vector<Prediction>> predictions(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < K; ++k) {
      ClassScores scores(scorers[k].lower, C);
      for (std::size_t c = 0; c < C; ++c)
        for (std::size_t t = 0; t < T; ++t) scores.offer(static_cast<int>(c), tables[t][at(i, c, k)]);
      predictions[i].push_back(scores.finished());
    }
  return predictions;
}

MetricResult empty_result(const std::string& name, std::size_t classes) {
  MetricResult r;
  r.name = name;
  r.confusion.assign(classes, std::vector<int>(classes, 0));
  return r;
}

Evaluation start(const std::vector<std::string>& classes, bool with_matching, bool with_fused) {
  Evaluation e;
  e.classes = classes;
  for (auto metric : all_metrics()) {
    e.metrics.push_back(empty_result(to_string(metric), classes.size()));
    e.metrics.back().metric = metric;
  }
  if (with_matching) e.metrics.push_back(empty_result(kMatchingName, classes.size()));
  if (with_fused) e.metrics.push_back(empty_result(kFusedName, classes.size()));
  return e;
}

bool every_item_has_global(const std::vector<LabelledDescriptor>& items) {
  for (const auto& item : items)
    if (!item.global.complete()) return false;
  return !items.empty();
}

/// Every item's point rows: `rows` of them, all of one width.
void check_points(const std::vector<LabelledDescriptor>& items, int rows, int cols) {
  for (const auto& item : items)
    if (item.points.type() != CV_32FC1 || item.points.rows != rows || item.points.cols != cols || cols == 0)
      throw InvalidInput("matching: " + item.source + " lacks " + std::to_string(rows) + " per-point rows of width " +
                         std::to_string(cols));
}

void check_fused_query(const TemplateBank& bank, const GlobalDescriptor& global) {
  if (!bank.has_global())
    throw InvalidInput("classify fused: the bank holds no global descriptors (rebuild it with this version of isc)");
  const GlobalDescriptor& first = bank.point_sets.front().global;
  if (global.shape_dna.empty() || global.harmonics.size() != first.harmonics.size())
    throw InvalidInput("classify fused: the query's global descriptor does not fit the bank's");
}

}  // namespace

Prediction classify(const TemplateBank& bank, const cv::Mat& descriptor, MatchMetric metric) {
  return classify_normalized(bank, checked_query(bank, descriptor), metric);
}

std::vector<Prediction> classify_all(const TemplateBank& bank, const cv::Mat& descriptor) {
  return classify_all_normalized(bank, checked_query(bank, descriptor));
}

Prediction classify_by_matching(const TemplateBank& bank, const cv::Mat& points, int threads) {
  return matching_scored(bank, matching_costs(bank, {}, points, threads));
}

Prediction classify_fused(const TemplateBank& bank, const cv::Mat& points, const GlobalDescriptor& global,
                          int threads) {
  check_fused_query(bank, global);
  return fused_scored(bank, global, matching_costs(bank, {}, points, threads, "classify fused"));
}

std::string scoring_unavailable(const TemplateBank& bank, ScoringMethod by) {
  if (by == ScoringMethod::Matching && bank.point_sets.empty())
    return "the bank holds no per-point descriptors for by='matching' (build it with points=N)";
  if (by == ScoringMethod::Fused && bank.point_sets.empty())
    return "the bank holds no per-point descriptors for by='fused' (build it with points=N)";
  if (by == ScoringMethod::Fused && !bank.has_global())
    return "the bank holds no global descriptors for by='fused' (rebuild it)";
  return "";
}

std::vector<std::pair<std::string, Prediction>> classify_query(const TemplateBank& bank, ScoringMethod by,
                                                               const std::vector<MatchMetric>& metrics,
                                                               const cv::Mat& descriptor, const cv::Mat& points,
                                                               const GlobalDescriptor& global, int threads) {
  if (const std::string why = scoring_unavailable(bank, by); !why.empty()) throw InvalidInput(why);
  std::vector<std::pair<std::string, Prediction>> results;
  switch (by) {
    case ScoringMethod::Matching:
      results.emplace_back(kMatchingName, classify_by_matching(bank, points, threads));
      break;
    case ScoringMethod::Fused:
      results.emplace_back(kFusedName, classify_fused(bank, points, global, threads));
      break;
    case ScoringMethod::Template: {
      if (metrics.empty()) throw InvalidInput("classify by template: no metric given");
      const std::vector<Prediction> all = classify_all(bank, descriptor);
      for (MatchMetric m : metrics) results.emplace_back(to_string(m), all[static_cast<std::size_t>(m)]);
      break;
    }
  }
  return results;
}

Evaluation evaluate(const TemplateBank& bank, const std::vector<LabelledDescriptor>& test, int threads,
                    std::size_t batched_from) {
  const bool with_matching = !bank.point_sets.empty();
  const bool with_fused = bank.has_global() && every_item_has_global(test);
  Evaluation e = start(bank.classes, with_matching, with_fused);
  for (const auto& item : test)
    if (item.label < 0 || item.label >= static_cast<int>(bank.classes.size()))
      throw InvalidInput("evaluate: label out of range for " + item.source);
  if (with_matching) check_points(test, bank.settings.points, bank.point_sets.front().matrix.cols);
  std::optional<TemplateProducts> products;
  if (!test.empty() && test.size() * bank.templates.size() >= batched_from) {
    std::vector<cv::Mat> queries, templates;
    for (const auto& item : test) queries.push_back(checked_query(bank, item.matrix));
    for (const auto& t : bank.templates) templates.push_back(t.matrix);
    products.emplace(queries, templates, threads);
  }
  const std::vector<cv::Mat> members = with_matching ? point_set_histograms(bank) : std::vector<cv::Mat>();
  std::vector<std::vector<Prediction>> predictions(test.size());
  parallel_for(test.size(), threads, [&](std::size_t i) {
    const cv::Mat query = products ? cv::Mat() : checked_query(bank, test[i].matrix);
    const TemplateScore score = [&](std::size_t t, MatchMetric metric) {
      return products ? products->score(i, t, metric) : match_score(query, bank.templates[t].matrix, metric);
    };
    predictions[i] = classify_all_scored(bank, score);
    if (!with_matching) return;
    const std::vector<double> costs = matching_costs(bank, members, test[i].points, 1);
    predictions[i].push_back(matching_scored(bank, costs));
    if (with_fused) {
      check_fused_query(bank, test[i].global);
      predictions[i].push_back(fused_scored(bank, test[i].global, costs));
    }
  });
  for (std::size_t i = 0; i < test.size(); ++i) record(e, test[i].label, std::move(predictions[i]));
  finish(e);
  return e;
}

Evaluation evaluate_leave_one_out(const std::vector<std::string>& classes, const std::vector<LabelledDescriptor>& items,
                                  const DescriptorOptions& options, std::size_t vertices, const BankSettings& settings,
                                  int threads, std::size_t batched_from) {
  if (items.size() < 2) throw InvalidInput("leave-one-out needs at least two meshes");
  const bool with_matching = settings.points > 0;
  const bool with_fused = with_matching && every_item_has_global(items);
  Evaluation e = start(classes, with_matching, with_fused);
  // Normalization is per descriptor: done once here, not in every bank.
  std::vector<LabelledDescriptor> normalized = items;
  for (auto& item : normalized) {
    item.matrix = normalize_columns(item.matrix, settings.normalization);
    item.points = cv::Mat();  // the banks below need no point sets: matching is scored pairwise
    item.global = {};         // nor scales: the fused distance is scored pairwise too
  }
  BankSettings prenormalized = settings;
  prenormalized.normalization = ColumnNormalization::None;
  prenormalized.points = 0;
  // The same checks as the banks would make (labels, shapes), once.
  const TemplateBank whole = build_bank(classes, normalized, options, vertices, prenormalized);
  for (const auto& item : items) check_query_shape(whole, item.matrix);
  if (with_matching) check_points(items, settings.points, items.front().points.cols);

  std::vector<int> labels;
  for (const auto& item : items) labels.push_back(item.label);
  std::vector<PairScorer> scorers;
  std::optional<TemplateProducts> products;
  if (settings.mode == BankMode::All) {
    // The bank without item i holds exactly the other items, and for two
    // descriptors of one size every OpenCV metric is symmetric.
    if (items.size() * (items.size() - 1) / 2 >= batched_from) {
      std::vector<cv::Mat> matrices;
      for (const auto& item : normalized) matrices.push_back(item.matrix);
      products.emplace(matrices, matrices, threads);
    }
    for (MatchMetric metric : all_metrics())
      scorers.push_back({lower_is_better(metric), [&normalized, &products, metric](std::size_t i, std::size_t j) {
                           return products ? products->score(i, j, metric)
                                           : match_score(normalized[i].matrix, normalized[j].matrix, metric);
                         }});
  }
  std::optional<FusedSet> fused;
  if (with_fused) {
    std::vector<cv::Mat> points;
    std::vector<GlobalDescriptor> globals;
    for (const auto& item : items) {
      points.push_back(item.points);
      globals.push_back(item.global);
    }
    fused = fused_set(points, globals, threads);
  }
  std::vector<cv::Mat> histograms;  // the matching scorer's own, without a fused set
  if (with_matching && !fused)
    for (const auto& item : items) histograms.push_back(point_histograms(item.points));
  if (with_matching) {
    // The fused set's first channel is the matching cost of every pair.
    const FusedSet* f = fused ? &*fused : nullptr;
    scorers.push_back({true, [&histograms, f](std::size_t i, std::size_t j) {
                         return f ? f->channels[0](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))
                                  : histogram_matching_cost(histograms[i], histograms[j]);
                       }});
  }
  if (with_fused) {
    const FusedSet& f = *fused;
    scorers.push_back({true, [&f](std::size_t i, std::size_t j) { return f.fused(i, j); }});
  }
  std::vector<std::vector<Prediction>> predictions = nearest_member(labels, classes.size(), scorers, threads);
  if (settings.mode != BankMode::All) {
    // Mean and exemplar templates depend on who is left out: one bank per item.
    std::vector<std::vector<Prediction>> by_bank(items.size());
    parallel_for(items.size(), threads, [&](std::size_t i) {
      std::vector<LabelledDescriptor> rest;
      rest.reserve(items.size() - 1);
      for (std::size_t j = 0; j < items.size(); ++j)
        if (j != i) rest.push_back(normalized[j]);  // cv::Mat copies share the data
      TemplateBank bank = build_bank(classes, rest, options, vertices, prenormalized);
      bank.settings = settings;
      by_bank[i] = classify_all_normalized(bank, normalized[i].matrix);
    });
    for (std::size_t i = 0; i < items.size(); ++i)
      predictions[i].insert(predictions[i].begin(), by_bank[i].begin(), by_bank[i].end());
  }
  for (std::size_t i = 0; i < items.size(); ++i) record(e, items[i].label, std::move(predictions[i]));
  finish(e);
  return e;
}

}  // namespace isc
