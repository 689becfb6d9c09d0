#include "isc/pipeline/describe_batch.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <new>

#include "isc/core/parallel.h"
#include "isc/descriptor/describe_file.h"
#include "isc/io/manifest.h"

namespace isc {

namespace fs = std::filesystem;

std::string default_cache_folder() {
  if (const char* dir = std::getenv("ISC_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "isc").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "isc").string();
  return "";
}

int threads_per_item(int threads, std::size_t items) {
  const std::size_t busy = std::min(std::max<std::size_t>(items, 1), static_cast<std::size_t>(std::max(threads, 1)));
  return std::max(1, threads / static_cast<int>(busy));
}

BatchResult describe_meshes(const std::vector<std::string>& paths, const IntakeOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch,
                            const ProgressCallbacks& callbacks, int points) {
  const std::size_t n = paths.size();
  BatchResult result;
  result.descriptors.resize(n);
  result.errors.resize(n);
  result.points.resize(n);
  result.globals.resize(n);
  if (const std::string why = point_rows_unavailable(options, points); !why.empty()) throw ParameterError(why);
  const std::string folder = batch.cache.empty() ? default_cache_folder() : batch.cache;
  const bool no_cache = batch.no_cache || folder.empty();
  if (!batch.no_cache && folder.empty()) warn_through(callbacks, kNoCacheWarning);
  // Only when used: a cache refuses an unsound secret (descriptor_cache.h).
  std::optional<DescriptorCache> cache;
  if (!no_cache) cache.emplace(folder);

  const int threads = resolve_threads(batch.threads);
  const int workers =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));
  const int chart_threads = threads_per_item(threads, n);

  StageProgress progress(callbacks, "described", n);
  std::mutex lock;  // guards `result`
  parallel_for(n, workers, [&](std::size_t i) {
    const std::string& path = paths[i];
    std::optional<FileDescriptor> described;
    std::string error;
    try {
      described = describe_file(
          path, intake, options, cache ? &*cache : nullptr, chart_threads,
          [&](const std::string& note) { warn_through(callbacks, path + ": " + note); },
          [&](const std::string& why) { warn_through(callbacks, "cache not written: " + why); });
    } catch (const Error& e) {
      error = e.what();
    } catch (const std::bad_alloc&) {
      error = path + ": out of memory while describing it";
    }
    {
      std::lock_guard<std::mutex> guard(lock);
      if (described) {
        result.descriptors[i] = std::move(described->descriptor.matrix);
        if (points > 0) result.points[i] = matching_rows(described->sampling_rows, points);
        result.globals[i] = std::move(described->descriptor.global);
      } else {
        result.errors[i] = error;
        ++result.failed;
      }
    }
    progress.finish(error);
  });
  return result;
}

LabelledSet describe_manifest(const std::string& manifest, const std::vector<std::string>& classes,
                              const IntakeOptions& intake, const DescriptorOptions& options, const BatchOptions& batch,
                              const ProgressCallbacks& callbacks, int points) {
  const std::vector<ManifestEntry> entries = read_manifest(manifest);
  LabelledSet set;
  set.classes = classes.empty() ? manifest_classes(entries) : classes;
  std::vector<std::string> names, where, paths;
  for (const auto& e : entries) {
    names.push_back(e.label);
    where.push_back(manifest + ":" + std::to_string(e.line));
    paths.push_back(e.file);
  }
  const std::vector<int> labels = labels_in(set.classes, names, where);
  const BatchResult described = describe_meshes(paths, intake, options, batch, callbacks, points);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!described.descriptors[i]) continue;
    set.items.push_back(
        {*described.descriptors[i], labels[i], entries[i].file, described.points[i], described.globals[i]});
    set.truths.push_back(entries[i].label);
  }
  set.listed = entries.size();
  set.failed = described.failed;
  if (set.items.empty() && entries.size() == 1)
    throw EveryMeshFailed(described.errors.front(), true, described.errors.front());
  if (set.items.empty()) throw EveryMeshFailed(manifest + ": every mesh failed", false, described.errors.front());
  return set;
}

std::vector<int> labels_in(const std::vector<std::string>& classes, const std::vector<std::string>& names,
                           const std::vector<std::string>& where) {
  std::vector<int> labels;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = std::find(classes.begin(), classes.end(), names[i]);
    if (it == classes.end()) throw InvalidInput(where[i] + ": class '" + names[i] + "' is not in the bank");
    labels.push_back(static_cast<int>(it - classes.begin()));
  }
  return labels;
}

}  // namespace isc
