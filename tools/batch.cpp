#include "batch.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "isc/core/exceptions.h"
#include "isc/core/parallel.h"
#include "isc/descriptor/describe_file.h"
#include "isc/io/manifest.h"
#include "progress.h"

namespace isc::cli {

namespace fs = std::filesystem;

void add_batch_options(CLI::App& app, BatchOptions& o) {
  CLI::Option* cache =
      app.add_option("--cache", o.cache, "Descriptor cache folder (default: $ISC_CACHE_DIR or ~/.cache/isc)");
  app.add_flag("--no-cache", o.no_cache, "Describe every mesh afresh and store nothing")->excludes(cache);
  app.add_option("--threads", o.threads, "Meshes described at once (0: one per core); results are the same for any")
      ->check(whole_number())
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
}

std::string default_cache_folder() {
  if (const char* dir = std::getenv("ISC_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "isc").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "isc").string();
  return "";
}

BatchResult describe_meshes(const std::vector<std::string>& paths, const MeshOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch, int points) {
  const std::size_t n = paths.size();
  BatchResult result;
  result.descriptors.resize(n);
  result.errors.resize(n);
  result.points.resize(n);
  result.globals.resize(n);
  if (const std::string why = point_rows_unavailable(options, points); !why.empty()) throw UsageError("--" + why);
  const std::string folder = batch.cache.empty() ? default_cache_folder() : batch.cache;
  const bool no_cache = batch.no_cache || folder.empty();
  if (!batch.no_cache && folder.empty())
    warn("no descriptor cache: none of ISC_CACHE_DIR, XDG_CACHE_HOME and HOME is set (give --cache DIR)");
  // Only when used: a cache refuses an unsound secret (descriptor_cache.h).
  std::optional<DescriptorCache> cache;
  if (!no_cache) cache.emplace(folder);

  const int threads = resolve_threads(batch.threads);
  const int workers =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));
  const int chart_threads = threads_per_item(threads, n);

  Progress progress("described", n);
  std::mutex lock;  // guards `result`
  parallel_for(n, workers, [&](std::size_t i) {
    const std::string& path = paths[i];
    std::optional<FileDescriptor> described;
    std::string error;
    try {
      described = describe_file(path, intake, options, cache ? &*cache : nullptr, chart_threads, repair_warnings(path),
                                [](const std::string& why) { warn("cache not written: " + why); });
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
                              const MeshOptions& intake, const DescriptorOptions& options, const BatchOptions& batch,
                              int points) {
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
  const BatchResult described = describe_meshes(paths, intake, options, batch, points);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!described.descriptors[i]) continue;
    set.items.push_back(
        {*described.descriptors[i], labels[i], entries[i].file, described.points[i], described.globals[i]});
    set.truths.push_back(entries[i].label);
  }
  set.listed = entries.size();
  set.failed = described.failed;
  if (set.items.empty() && entries.size() == 1) throw AlreadyReported(described.errors.front());
  if (set.items.empty()) throw Error(manifest + ": every mesh failed");
  return set;
}

std::string default_bank_path() {
  const std::string name = "shrec07-20class.iscbank";
  std::error_code ec;
  if (const char* dir = std::getenv("ISC_TEMPLATES_DIR"); dir && *dir) return (fs::path(dir) / name).string();
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw IoError("cannot find the default bank " + name + " (cannot read /proc/self/exe: " + ec.message() +
                  "); give --bank BANK or set ISC_TEMPLATES_DIR");
  // Installed: PREFIX/bin/isc and PREFIX/share/isc/templates. Build tree:
  // BUILD/isc and BUILD/share/isc/templates (copied there at configure time).
  const fs::path installed = exe.parent_path().parent_path() / "share" / "isc" / "templates" / name;
  const fs::path built = exe.parent_path() / "share" / "isc" / "templates" / name;
  for (const fs::path& candidate : {installed, built})
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  throw IoError("cannot find the default bank " + name + " in " + installed.parent_path().lexically_normal().string() +
                " or " + built.parent_path().string() + "; give --bank BANK or set ISC_TEMPLATES_DIR");
}

bool BatchOptions::was_given(const std::string& name) const {
  return std::find(given.begin(), given.end(), name) != given.end();
}

std::vector<std::string> given_options(const CLI::App& app) {
  std::vector<std::string> given;
  for (const CLI::Option* option : app.get_options())
    if (option->count() > 0 && !option->get_lnames().empty()) given.push_back(option->get_lnames().front());
  return given;
}

void conform_to_bank(const std::string& bank_path, const TemplateBank& bank, const BatchOptions& batch,
                     const DescriptorOptions& descriptor, MeshOptions& intake) {
  const auto have = option_items(bank.options), want = option_items(checked_descriptor_options(descriptor));
  std::string differences;
  for_each_parameter([&](const auto& p) {
    if (!batch.was_given(p.name)) return;
    std::string a, b;
    for (const auto& [n, v] : have)
      if (n == p.name) a = v;
    for (const auto& [n, v] : want)
      if (n == p.name) b = v;
    // A parameter left out of the bank's items has its default there (a bank
    // of the HKS alone names no signature).
    if (a != b && a.empty()) a = parameter_text(bank.options.*p.member);
    if (a != b)
      differences += (differences.empty() ? "" : ", ") + ("--" + std::string(p.name) + " " + b + " (bank: " + a + ")");
  });
  if (!differences.empty())
    throw UsageError(bank_path + ": the bank's templates were described with other parameters: " + differences +
                     "; drop the option or build a bank with it");
  if (batch.was_given("vertices") && intake.vertices != bank.vertices)
    throw UsageError(bank_path + ": the bank's meshes were resampled to " + std::to_string(bank.vertices) +
                     " vertices, not " + std::to_string(intake.vertices));
  intake.vertices = bank.vertices;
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

}  // namespace isc::cli
