#include "isc/descriptor/detail/cache_secret.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "isc/core/atomic_file.h"
#include "isc/core/exceptions.h"

namespace isc::detail {

namespace {

/// Closes a descriptor when it goes out of scope.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string errno_text() { return std::strerror(errno); }

IoError unsound(const std::string& path, const std::string& why) {
  return IoError(path + ": the descriptor cache's secret " + why +
                 "; remove it to start the cache afresh (its entries are then recomputed)");
}

std::string octal_mode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof(text), "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

}  // namespace

std::string cache_secret_path(const std::string& folder) { return (std::filesystem::path(folder) / "secret").string(); }

std::optional<CacheSecret> read_cache_secret(const std::string& folder) {
  const std::string path = cache_secret_path(folder);
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return std::nullopt;
    throw unsound(path, "cannot be examined (" + errno_text() + ")");
  }
  if (S_ISLNK(st.st_mode)) throw unsound(path, "is a link, not a file of the cache's own");
  if (!S_ISREG(st.st_mode)) throw unsound(path, "is not a regular file");
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) {
    if (errno == ENOENT) return std::nullopt;  // removed since
    throw unsound(path, "cannot be read (" + errno_text() + ")");
  }
  // The checks again on what was opened: it may have been replaced since.
  if (::fstat(file.fd, &st) != 0) throw unsound(path, "cannot be examined (" + errno_text() + ")");
  if (!S_ISREG(st.st_mode)) throw unsound(path, "is not a regular file");
  if (st.st_uid != ::geteuid())
    throw unsound(path, "belongs to user " + std::to_string(st.st_uid) + ", not to this one (" +
                            std::to_string(::geteuid()) + ")");
  if ((st.st_mode & 077) != 0)
    throw unsound(path, "can be read or written by others (mode " + octal_mode(st.st_mode) + ", not 0600)");
  if (st.st_size != static_cast<off_t>(kCacheSecretBytes))
    throw unsound(path, "holds " + std::to_string(st.st_size) + " bytes, not " + std::to_string(kCacheSecretBytes));
  CacheSecret secret{};
  std::size_t got = 0;
  while (got < secret.size()) {
    const ssize_t n = ::read(file.fd, secret.data() + got, secret.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw unsound(path, "cannot be read (" + (n < 0 ? errno_text() : std::string("cut short")) + ")");
    got += static_cast<std::size_t>(n);
  }
  return secret;
}

CacheSecret make_cache_secret(const std::string& folder) {
  if (std::optional<CacheSecret> secret = read_cache_secret(folder)) return *secret;
  const auto fail = [&](const std::string& why) {
    return IoError(folder + ": cannot make the descriptor cache's secret (" + why + ")");
  };
  CacheSecret bytes{};
  for (std::size_t got = 0; got < bytes.size();) {
    const ssize_t n = ::getrandom(bytes.data() + got, bytes.size() - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw fail("getrandom: " + errno_text());
    got += static_cast<std::size_t>(n);
  }
  // A temporary name beside it (".secret.tmp-<pid>-<n>": removed on an
  // interrupt, swept as stale after a SIGKILL), removed when done.
  const std::string path = cache_secret_path(folder);
  const AtomicFile temp(path);
  {
    const Descriptor file{
        ::open(temp.temp_path().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, S_IRUSR | S_IWUSR)};
    if (file.fd < 0) throw fail(errno_text());
    // The umask may have taken the owner's bits away; no other bits are set.
    if (::fchmod(file.fd, S_IRUSR | S_IWUSR) != 0) throw fail(errno_text());
    for (std::size_t put = 0; put < bytes.size();) {
      const ssize_t n = ::write(file.fd, bytes.data() + put, bytes.size() - put);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw fail(n < 0 ? errno_text() : "nothing written");
      put += static_cast<std::size_t>(n);
    }
    if (::fsync(file.fd) != 0) throw fail(errno_text());
  }
  // Into place without replacing: of processes making it at once, the first
  // link wins and all read that one back. A file system without hard links
  // gets the same from a rename that does not replace.
  if (::link(temp.temp_path().c_str(), path.c_str()) != 0 && errno != EEXIST) {
    const std::string link_error = errno_text();
    if (::renameat2(AT_FDCWD, temp.temp_path().c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) != 0 &&
        errno != EEXIST)
      throw fail(link_error);
  }
  std::optional<CacheSecret> secret = read_cache_secret(folder);
  if (!secret) throw fail("it was removed as it was made");
  return *secret;
}

}  // namespace isc::detail
