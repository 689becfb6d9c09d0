#include "batch.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "isc/core/exceptions.h"
#include "isc/pipeline/bank_conformance.h"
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

BatchResult describe_meshes(const std::vector<std::string>& paths, const MeshOptions& intake,
                            const DescriptorOptions& options, const BatchOptions& batch, int points) {
  ProgressLine line;
  try {
    return isc::describe_meshes(paths, intake, options, batch, line.callbacks(), points);
  } catch (const ParameterError& e) {
    throw UsageError("--" + std::string(e.what()));
  }
}

LabelledSet describe_manifest(const std::string& manifest, const std::vector<std::string>& classes,
                              const MeshOptions& intake, const DescriptorOptions& options, const BatchOptions& batch,
                              int points) {
  ProgressLine line;
  try {
    return isc::describe_manifest(manifest, classes, intake, options, batch, line.callbacks(), points);
  } catch (const ParameterError& e) {
    throw UsageError("--" + std::string(e.what()));
  } catch (const EveryMeshFailed& e) {
    if (e.single) throw AlreadyReported(e.what());
    throw;
  }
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

bool BatchOptions::was_given(const std::string& name) const { return is_given(given, name); }

std::vector<std::string> given_options(const CLI::App& app) {
  std::vector<std::string> given;
  for (const CLI::Option* option : app.get_options())
    if (option->count() > 0 && !option->get_lnames().empty()) given.push_back(option->get_lnames().front());
  return given;
}

void conform_to_bank(const std::string& bank_path, const TemplateBank& bank, const BatchOptions& batch,
                     const DescriptorOptions& descriptor, MeshOptions& intake) {
  try {
    isc::conform_to_bank(bank, batch.given, checked_descriptor_options(descriptor), intake);
  } catch (const BankConformanceError& e) {
    if (e.differences.empty()) throw UsageError(bank_path + ": " + e.what());
    std::string differences;
    for (const ParameterDifference& d : e.differences)
      differences += (differences.empty() ? "" : ", ") + ("--" + d.name + " " + d.wanted + " (bank: " + d.bank + ")");
    throw UsageError(bank_path + ": the bank's templates were described with other parameters: " + differences +
                     "; drop the option or build a bank with it");
  }
}

}  // namespace isc::cli
