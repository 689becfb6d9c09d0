#include "isc/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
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

/// ".<stem>.tmp-<pid>-<n><extension>" in `folder` (beside the target when
/// empty). The stem is shortened (then, were that not enough, the
/// extension's front) so that the name fits in kNameMax whenever the
/// target's own name does.
std::string make_temp_name(const std::string& path, const std::filesystem::path& folder = {}) {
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
  return ((folder.empty() ? target.parent_path() : folder) / ("." + stem + mark + extension)).string();
}

/// Where the bytes of an output named `path` go (atomic_file.h).
struct Destination {
  std::string file;      // the file renamed over, or the device written to
  bool through = false;  // a character device or a FIFO
};

/// The file a dangling link `path` leads to: its targets followed one by
/// one (relative ones from their link's folder), at most 40 deep as the
/// kernel allows. Throws IoError naming `path` for a loop.
std::string follow_dangling_link(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path at(path);
  for (int depth = 0; depth < 40; ++depth) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(at, ec);
    if (ec || status.type() != fs::file_type::symlink) return at.string();
    const fs::path target = fs::read_symlink(at, ec);
    if (ec) throw IoError(path + ": cannot follow the link (" + ec.message() + ")");
    at = target.is_absolute() ? target : at.parent_path() / target;
  }
  throw IoError(path + ": is a link that leads nowhere (too many levels of links)");
}

Destination destination_of(const std::string& path) {
  struct stat target;
  if (::stat(path.c_str(), &target) != 0) {
    const int error = errno;
    if (error == ELOOP) throw IoError(path + ": is a link that leads nowhere (too many levels of links)");
    struct stat link;
    // Nothing there (a new file), or a link to where a file is to be made.
    if (error == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
      return {follow_dangling_link(path), false};
    return {path, false};  // creating the temporary reports what is wrong
  }
  if (S_ISDIR(target.st_mode)) throw IoError(path + ": is a folder, not a file to write");
  if (S_ISBLK(target.st_mode)) throw IoError(path + ": is a block device: isc writes no disk");
  if (S_ISCHR(target.st_mode) || S_ISFIFO(target.st_mode)) return {path, true};  // open() follows links as stat did
  if (!S_ISREG(target.st_mode))
    throw IoError(path + ": is " + (S_ISSOCK(target.st_mode) ? "a socket" : "not a regular file") +
                  ", not a file to write");
  struct stat link;
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    std::error_code ec;
    const std::filesystem::path file = std::filesystem::canonical(path, ec);
    if (ec) throw IoError(path + ": cannot follow the link (" + ec.message() + ")");
    return {file.string(), false};
  }
  return {path, false};
}

/// Writes the bytes of the file `temp` to the device or FIFO `device`.
/// Throws IoError naming `path`.
void write_through(const std::string& temp, const std::string& device, const std::string& path) {
  const auto fail = [&](const char* what, int error) {
    return IoError(path + ": " + what + " (" + std::strerror(error) + ")");
  };
  const int in = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw fail("cannot write file", errno);
  int out;
  do {
    out = ::open(device.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);  // a FIFO waits here for its reader
  } while (out < 0 && errno == EINTR);
  if (out < 0) {
    const int error = errno;
    ::close(in);
    throw fail("cannot open for writing", error);
  }
  char buffer[1 << 16];
  int error = 0;
  for (;;) {
    const ssize_t got = ::read(in, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      if (got < 0) error = errno;
      break;
    }
    for (ssize_t done = 0; done < got && error == 0;) {
      const ssize_t put = ::write(out, buffer + done, static_cast<std::size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put <= 0) {
        error = put < 0 ? errno : EIO;
        break;
      }
      done += put;
    }
    if (error != 0) break;
  }
  if (::close(out) != 0 && error == 0 && errno != EINTR) error = errno;
  ::close(in);
  if (error != 0) throw fail("cannot write file", error);
}

/// `text` with every occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}
}  // namespace

namespace {
/// destination_of(path), once it is known that a file can be made there: a
/// rename cannot replace a folder, and a temporary cannot be made in a
/// folder that does not exist.
Destination checked_destination(const std::string& path) {
  const Destination destination = destination_of(path);
  if (destination.through) return destination;
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(destination.file).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw IoError(path + ": cannot create file (no folder " + parent.string() + ")");
  return destination;
}
}  // namespace

void check_output_path(const std::string& path) { checked_destination(path); }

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
  // In the table before they exist: an interrupt in between finds each
  // either missing or empty.
  for (const std::string& folder : created_) live_.push_back(detail::keep_live_folder(folder));
  try {
    make_output_folder(dir);
  } catch (...) {
    for (int slot : live_) detail::release_live_file(slot);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  for (const std::string& dir : created_)
    if (std::filesystem::is_empty(dir, ignored)) std::filesystem::remove(dir, ignored);
  for (int slot : live_) detail::release_live_file(slot);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // Checked before anything is written: several files commit none then.
  const Destination destination = checked_destination(path_);
  destination_ = destination.file;
  through_ = destination.through;
  if (through_) {
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::temp_directory_path(ec);
    temp_ = make_temp_name(path_, ec ? std::filesystem::path("/tmp") : folder);
  } else {
    temp_ = make_temp_name(destination_);
  }
  live_ = detail::keep_live_file(temp_);
}

void AtomicFile::fill(const std::function<void(const std::string& temp)>& write) const {
  const auto named = [&](const std::exception& e) { return replaced(e.what(), temp_, path_); };
  try {
    write(temp_);
  } catch (const Error& e) {
    throw_same_kind(e, named(e));
  } catch (const std::bad_alloc&) {
    throw Error(path_ + ": out of memory while writing it");
  } catch (const std::exception& e) {
    throw IoError(path_ + ": cannot write file (" + named(e) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
  detail::release_live_file(live_);
}

void AtomicFile::commit() { commit_together({this}); }

void commit_together(const std::vector<AtomicFile*>& files) {
  // Not cut short in this thread; and should another thread take the
  // interrupt meanwhile, the outputs already renamed are in the table too.
  // Devices and FIFOs first, and interruptible (a FIFO may wait for its
  // reader): what reached one cannot be taken back, so should one refuse
  // its bytes no file is renamed.
  for (AtomicFile* f : files) {
    if (f->committed_ || !f->through_) continue;
    write_through(f->temp_, f->destination_, f->path_);
    std::remove(f->temp_.c_str());
    f->committed_ = true;
  }
  const detail::BlockedInterrupts blocked;
  std::vector<int> outputs;
  std::vector<AtomicFile*> renamed;
  const auto undo = [&] {
    for (AtomicFile* f : renamed) std::remove(f->destination_.c_str());
    for (int slot : outputs) detail::release_live_file(slot);
  };
  for (AtomicFile* f : files) {
    if (f->committed_) continue;
    outputs.push_back(detail::keep_live_file(f->destination_));
    if (std::rename(f->temp_.c_str(), f->destination_.c_str()) != 0) {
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

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  AtomicFile file(path);
  write_temporary(file, write, binary);
  file.commit();
}

}  // namespace isc
