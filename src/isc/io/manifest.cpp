#include "isc/io/manifest.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "isc/core/exceptions.h"
#include "isc/core/input_file.h"

namespace isc {

namespace {

namespace fs = std::filesystem;

/// Splits one CSV line; returns false for an unterminated quote.
bool split_csv(const std::string& line, std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return !quoted;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

namespace {

/// Why `path` is not a mesh file one can read: "does not exist", "is a
/// folder", "is a link to nothing" or "is not a regular file" (a device,
/// a FIFO, a socket).
std::string not_a_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || !fs::exists(link)) return "does not exist";
  const fs::file_status target = fs::status(path, ec);
  if (fs::is_symlink(link) && (ec || !fs::exists(target))) return "is a link to nothing";
  if (fs::is_directory(target)) return "is a folder, not a mesh file";
  return "is not a regular file";
}

}  // namespace

std::vector<ManifestEntry> read_manifest(const std::string& path) {
  // Read whole first: a folder, a device or a pipe nobody writes to is
  // refused or ends instead of blocking.
  std::istringstream in(read_input_file(path, kMaxManifestBytes));
  const fs::path folder = fs::path(path).parent_path();
  auto fail = [&](int line, const std::string& what) {
    throw IoError(path + ":" + std::to_string(line) + ": " + what);
  };

  std::string line;
  std::vector<std::string> fields;
  int number = 0, file_column = -1, class_column = -1, header_line = 0;
  std::size_t columns = 0;
  std::vector<ManifestEntry> entries;
  std::map<std::string, int> seen;  // normalized path → line
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    if (line.find('\0') != std::string::npos) fail(number, "not a text file");
    if (trim(line).empty()) continue;
    if (!split_csv(line, fields)) fail(number, "unterminated quote");
    for (auto& f : fields) f = trim(f);
    if (file_column < 0) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "file" && file_column < 0) file_column = static_cast<int>(i);
        if (fields[i] == "class" && class_column < 0) class_column = static_cast<int>(i);
      }
      if (file_column < 0 || class_column < 0)
        fail(number, std::string("the header must name the columns 'file' and 'class' (missing '") +
                         (file_column < 0 ? "file" : "class") + "')");
      columns = fields.size();
      header_line = number;
      continue;
    }
    if (fields.size() < columns)
      fail(number, "expected " + std::to_string(columns) + " fields, found " + std::to_string(fields.size()));
    ManifestEntry e;
    e.line = number;
    const std::string& file = fields[static_cast<std::size_t>(file_column)];
    e.label = fields[static_cast<std::size_t>(class_column)];
    if (file.empty()) fail(number, "empty file name");
    if (e.label.empty()) fail(number, "empty class for '" + file + "'");
    const fs::path resolved = fs::path(file).is_absolute() ? fs::path(file) : folder / file;
    e.file = resolved.string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) fail(number, "mesh file '" + file + "' " + not_a_file(resolved));
    // One file by two names (absolute and relative, or through a link) is
    // still one file.
    fs::path same = fs::weakly_canonical(fs::absolute(resolved, ec), ec);
    if (ec) same = resolved.lexically_normal();
    const std::string key = same.string();
    const auto [it, inserted] = seen.emplace(key, number);
    if (!inserted) fail(number, "'" + file + "' is listed twice (also on line " + std::to_string(it->second) + ")");
    entries.push_back(std::move(e));
  }
  if (file_column < 0) fail(1, "empty manifest (expected the header 'file,class')");
  if (entries.empty()) fail(header_line, "the manifest lists no meshes");
  return entries;
}

std::vector<std::string> manifest_classes(const std::vector<ManifestEntry>& entries) {
  std::vector<std::string> classes;
  for (const auto& e : entries)
    if (std::find(classes.begin(), classes.end(), e.label) == classes.end()) classes.push_back(e.label);
  return classes;
}

}  // namespace isc
