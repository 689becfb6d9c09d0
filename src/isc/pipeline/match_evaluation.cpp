#include "isc/pipeline/match_evaluation.h"

#include <new>
#include <optional>
#include <utility>

#include "isc/core/parallel.h"
#include "isc/pipeline/describe_batch.h"

namespace isc {

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

/// The manifest's rows and their same-class pairs; none is an InvalidInput.
Pairs read_pairs(const std::string& manifest, MatchEvaluation& run) {
  run.entries = read_manifest(manifest);
  std::vector<std::string> labels;
  for (const auto& entry : run.entries) labels.push_back(entry.label);
  Pairs pairs = same_class_pairs(labels);
  if (pairs.empty()) throw InvalidInput(manifest + ": no two meshes share a class, so nothing to match");
  return pairs;
}

/// The meshes of `entries` that some pair uses, prepared by
/// describe(file, threads per mesh, repairs) on `threads` threads (left-over
/// threads go to each mesh); empty where one failed.
template <typename Shape, typename Describe>
std::vector<std::optional<Shape>> describe_used(const std::vector<ManifestEntry>& entries, const Pairs& pairs,
                                                int threads, const ProgressCallbacks& callbacks,
                                                const Describe& describe) {
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (const auto& p : pairs)
      if (p.first == i || p.second == i) {
        used.push_back(i);
        break;
      }
  std::vector<std::optional<Shape>> shapes(entries.size());
  const int chart_threads = threads_per_item(threads, used.size());
  StageProgress progress(callbacks, "described", used.size());
  parallel_for(used.size(), threads, [&](std::size_t k) {
    const std::string& file = entries[used[k]].file;
    const RepairNotes notes = [&](const std::string& note) { warn_through(callbacks, file + ": " + note); };
    std::string error;
    try {
      shapes[used[k]] = describe(file, chart_threads, notes);
    } catch (const Error& e) {
      error = e.what();
    } catch (const std::bad_alloc&) {
      error = file + ": out of memory while preparing it for matching";
    }
    progress.finish(error);
  });
  return shapes;
}

/// Every pair scored by score(A, B, seed + k) for pair k; a pair whose
/// mesh failed is skipped.
template <typename Shape, typename Score>
std::vector<PairResult> score_pairs(const MatchEvaluation& run, const Pairs& pairs,
                                    const std::vector<std::optional<Shape>>& shapes, const MatchEvaluationOptions& o,
                                    int threads, const ProgressCallbacks& callbacks, const Score& score) {
  std::vector<PairResult> results(pairs.size());
  StageProgress progress(callbacks, "matched pairs:", pairs.size());
  parallel_for(pairs.size(), threads, [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    PairResult& r = results[k];
    r.a = i;
    r.b = j;
    bool skipped = false;
    if (shapes[i] && shapes[j]) {
      try {
        r.score = score(*shapes[i], *shapes[j], o.seed + k);
      } catch (const Error& e) {
        r.error = e.what();
      }
    } else {
      r.error = "skipped: " + (shapes[i] ? run.entries[j].file : run.entries[i].file) + " failed";
      skipped = true;
    }
    progress.finish(skipped ? std::string() : r.error);
  });
  return results;
}

/// The curves over every match of the pairs that worked.
void pool(MatchEvaluation& run, const std::string& manifest) {
  std::vector<double> all, all_chance;
  for (const auto& r : run.pairs) {
    if (!r.error.empty()) {
      ++run.failed_pairs;
      continue;
    }
    all.insert(all.end(), r.score.errors.begin(), r.score.errors.end());
    all_chance.insert(all_chance.end(), r.score.chance.begin(), r.score.chance.end());
  }
  if (all.empty()) throw Error(manifest + ": every pair failed");
  run.curve = error_curve(all);
  run.chance = error_curve(all_chance);
}

}  // namespace

MatchEvaluation evaluate_dense_matches(const std::string& manifest, const IntakeOptions& intake,
                                       const DenseMatchOptions& options, const MatchEvaluationOptions& o,
                                       const ProgressCallbacks& callbacks) {
  MatchEvaluation run;
  const Pairs pairs = read_pairs(manifest, run);
  const int threads = resolve_threads(o.threads);
  const auto shapes = describe_used<DenseShape>(run.entries, pairs, threads, callbacks,
                                                [&](const std::string& file, int, const RepairNotes& notes) {
                                                  return read_dense_shape(file, intake, options, notes);
                                                });
  const int pair_threads = threads_per_item(threads, pairs.size());
  run.pairs =
      score_pairs(run, pairs, shapes, o, threads, callbacks,
                  [&](const DenseShape& a, const DenseShape& b, unsigned long long seed) {
                    return score_dense_map(a, b, dense_match(a, b, options, pair_threads), o.error_samples, seed);
                  });
  pool(run, manifest);
  return run;
}

MatchEvaluation evaluate_point_matches(const std::string& manifest, const IntakeOptions& intake,
                                       const DescriptorOptions& descriptor, bool every_vertex,
                                       const MatchEvaluationOptions& o, const ProgressCallbacks& callbacks) {
  MatchEvaluation run;
  const Pairs pairs = read_pairs(manifest, run);
  const int threads = resolve_threads(o.threads);
  const auto shapes = describe_used<PointShape>(
      run.entries, pairs, threads, callbacks, [&](const std::string& file, int chart, const RepairNotes& notes) {
        return describe_points(file, intake, descriptor, every_vertex, chart, notes);
      });
  run.pairs = score_pairs(run, pairs, shapes, o, threads, callbacks, score_pair);
  pool(run, manifest);
  return run;
}

}  // namespace isc
