#include "isc/pipeline/output_check.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "isc/core/atomic_file.h"
#include "isc/io/manifest.h"

namespace isc {

namespace fs = std::filesystem;

namespace {

std::string conflict_text(OutputConflict::Kind kind, const std::string& name, const std::string& other,
                          const std::string& path) {
  if (kind == OutputConflict::Kind::IsInput) return name + " " + path + " is an input: it would be overwritten";
  return other + " and " + name + " name the same file " + path;
}

/// Where `path` leads once its links are resolved (as far as they exist).
fs::path where(const std::string& path) {
  std::error_code ec;
  fs::path same = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path(path).lexically_normal() : same;
}

/// A file by where its links lead and by its inode (hard links).
struct FileIdentity {
  fs::path at;
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
};

FileIdentity identify(const std::string& path) {
  FileIdentity id{where(path)};
  struct stat s;
  if (::stat(path.c_str(), &s) == 0) id = {id.at, true, s.st_dev, s.st_ino};
  return id;
}

bool same_file(const FileIdentity& a, const FileIdentity& b) {
  return a.at == b.at || (a.exists && b.exists && a.device == b.device && a.inode == b.inode);
}

}  // namespace

OutputConflict::OutputConflict(Kind which, std::string output, std::string other_output, std::string output_path)
    : ParameterError(conflict_text(which, output, other_output, output_path)),
      kind(which),
      name(std::move(output)),
      other(std::move(other_output)),
      path(std::move(output_path)) {}

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs) {
  std::vector<FileIdentity> read;
  if (std::any_of(outputs.begin(), outputs.end(), [](const auto& o) { return !o.second.empty(); }))
    for (const std::string& input : inputs)
      if (!input.empty()) read.push_back(identify(input));
  std::vector<std::pair<std::string, fs::path>> seen;
  for (const auto& [name, path] : outputs) {
    if (path.empty()) continue;
    const FileIdentity out = identify(path);
    for (const FileIdentity& in : read)
      if (same_file(in, out)) throw OutputConflict(OutputConflict::Kind::IsInput, name, "", path);
    check_output_path(path);
    const fs::path here = where(path);
    for (const auto& [other, at] : seen)
      if (at == here) throw OutputConflict(OutputConflict::Kind::Twice, name, other, path);
    seen.emplace_back(name, here);
  }
}

std::vector<std::string> inputs_with_members(std::vector<std::string> inputs,
                                             const std::vector<std::string>& manifests) {
  for (const std::string& manifest : manifests) {
    if (manifest.empty()) continue;
    inputs.push_back(manifest);
    try {
      for (const ManifestEntry& entry : read_manifest(manifest)) inputs.push_back(entry.file);
    } catch (const Error&) {
      // The run reports it when it reads the manifest, before any output.
    }
  }
  return inputs;
}

}  // namespace isc
