#include "isc/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "isc/core/detail/live_files.h"
#include "isc/core/exceptions.h"

namespace isc {

namespace {
std::atomic<unsigned> g_counter{0};

/// Longest file name (one path component) Linux file systems take.
constexpr std::size_t kNameMax = 255;

/// At most `size` leading bytes of `text`, cut before a UTF-8 continuation
/// byte rather than inside a character.
std::string utf8_prefix(const std::string& text, std::size_t size) {
  if (text.size() <= size) return text;
  while (size > 0 && (static_cast<unsigned char>(text[size]) & 0xC0) == 0x80) --size;
  return text.substr(0, size);
}

/// ".<stem>.tmp-<pid>-<n><extension>" beside the target. The stem is
/// shortened (then, were that not enough, the extension's front) so that
/// the name fits in kNameMax whenever the target's own name does.
std::string make_temp_name(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string mark = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter++);
  std::string stem = target.stem().string(), extension = target.extension().string();
  const std::size_t fixed = 1 + mark.size();
  if (fixed + extension.size() > kNameMax) {
    extension = extension.substr(extension.size() - (kNameMax - fixed));  // keep its end (".gz")
    stem.clear();
  } else {
    stem = utf8_prefix(stem, kNameMax - fixed - extension.size());
  }
  return (target.parent_path() / ("." + stem + mark + extension)).string();
}
}  // namespace

void check_output_path(const std::string& path) {
  // A rename cannot replace a folder, and a temporary cannot be made in a
  // folder that does not exist.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path + ": is a folder, not a file to write");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw IoError(path + ": cannot create file (no folder " + parent.string() + ")");
}

void check_output_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // The nearest part of the path that exists must be a folder.
  for (fs::path p = fs::path(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw IoError(
            dir + ": cannot create folder (" +
            (p == fs::path(dir).lexically_normal() ? std::string("a file is in the way") : p.string() + " is a file") +
            ")");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

void make_output_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, ec))
    throw IoError(dir + ": cannot create folder" + (std::filesystem::exists(dir, ec) ? " (a file is in the way)" : ""));
}

OutputFolder::OutputFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path p = fs::path(dir).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  make_output_folder(dir);
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  for (const std::string& dir : created_)
    if (std::filesystem::is_empty(dir, ignored)) std::filesystem::remove(dir, ignored);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temp_(make_temp_name(path_)) {
  check_output_path(path_);  // before anything is written: several files commit none then
  live_ = detail::keep_live_file(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
  detail::release_live_file(live_);
}

void AtomicFile::commit() { commit_together({this}); }

void commit_together(const std::vector<AtomicFile*>& files) {
  // Not cut short in this thread; and should another thread take the
  // interrupt meanwhile, the outputs already renamed are in the table too.
  const detail::BlockedInterrupts blocked;
  std::vector<int> outputs;
  std::vector<AtomicFile*> renamed;
  const auto undo = [&] {
    for (AtomicFile* f : renamed) std::remove(f->path_.c_str());
    for (int slot : outputs) detail::release_live_file(slot);
  };
  for (AtomicFile* f : files) {
    if (f->committed_) continue;
    outputs.push_back(detail::keep_live_file(f->path_));
    if (std::rename(f->temp_.c_str(), f->path_.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      std::remove(f->temp_.c_str());
      undo();
      throw IoError(f->path_ + ": cannot write file (" + why + ")");
    }
    renamed.push_back(f);
  }
  for (AtomicFile* f : renamed) f->committed_ = true;
  for (int slot : outputs) detail::release_live_file(slot);
}

void write_temporary(const AtomicFile& file, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string& path = file.path();
  std::ofstream out(file.temp_path(), binary ? std::ios::out | std::ios::binary : std::ios::out);
  if (!out) throw IoError(path + ": cannot create file (" + std::strerror(errno) + ")");
  errno = 0;
  write(out);
  out.close();  // flushes; a full disk or a quota shows here at the latest
  if (!out) throw IoError(path + ": cannot write file" + (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
}

void write_temporary_file(const AtomicFile& file, const std::function<void(const std::string&)>& write) {
  const auto named = [&](const std::exception& e) {
    std::string what = e.what();
    const std::string& temp = file.temp_path();
    for (std::size_t at = what.find(temp); at != std::string::npos; at = what.find(temp, at + file.path().size()))
      what.replace(at, temp.size(), file.path());
    return what;
  };
  try {
    write(file.temp_path());
  } catch (const InvalidInput& e) {
    throw InvalidInput(named(e));
  } catch (const SolverError& e) {
    throw SolverError(named(e));
  } catch (const IoError& e) {
    throw IoError(named(e));
  } catch (const Error& e) {
    throw Error(named(e));
  }
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  AtomicFile file(path);
  write_temporary(file, write, binary);
  file.commit();
}

}  // namespace isc
