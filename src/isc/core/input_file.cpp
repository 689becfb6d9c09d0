#include "isc/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "isc/core/exceptions.h"

namespace isc {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw IoError(path + ": " + what); }

/// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

/// Reads up to `n` bytes (fewer only at the end or on error); -1 on error.
long long read_some(int fd, char* buffer, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, buffer + got, n - got);
    if (r == 0) break;
    if (r < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    got += static_cast<std::size_t>(r);
  }
  return static_cast<long long>(got);
}

}  // namespace

std::string read_input_file(const std::string& path, std::uint64_t max_bytes,
                            const std::function<void(std::string_view, std::uint64_t)>& check_head) {
  // O_NONBLOCK: opening a named pipe nobody writes to would otherwise wait
  // forever; without a writer it then reads as empty. Reads block again.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) fail(path, std::string("cannot open file (") + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  if (S_ISDIR(info.st_mode)) fail(path, std::string("cannot read file (") + std::strerror(EISDIR) + ")");
  if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode)) fail(path, "not a regular file or pipe (a device?)");
  ::fcntl(file.fd, F_SETFL, ::fcntl(file.fd, F_GETFL) & ~O_NONBLOCK);
  const std::uint64_t size = S_ISREG(info.st_mode) ? static_cast<std::uint64_t>(info.st_size) : 0;
  auto too_long = [&] {
    fail(path, "longer than " + std::to_string(max_bytes) + " bytes, the most an input may hold");
  };
  if (size > max_bytes) too_long();

  std::string data;
  auto read_into = [&](std::size_t at, std::size_t n) {
    const long long got = read_some(file.fd, data.data() + at, n);
    if (got < 0) fail(path, std::string("cannot read file (") + std::strerror(errno) + ")");
    return static_cast<std::size_t>(got);
  };
  // The head first, then (after check_head) the rest: all of a pipe, or a
  // regular file to its end (it may have grown meanwhile).
  std::size_t have = 0;
  bool ended = false;
  while (!ended) {
    const std::size_t want = have < kInputHeadBytes ? kInputHeadBytes - have
                             : size > have          ? static_cast<std::size_t>(size - have)
                                                    : std::size_t{1} << 20;
    data.resize(have + want);
    const std::size_t got = read_into(have, want);
    ended = got < want;
    const bool head_done = have < kInputHeadBytes && (have + got >= kInputHeadBytes || ended);
    have += got;
    if (have > max_bytes) too_long();
    if (head_done && check_head && have > 0) check_head(std::string_view(data.data(), have), size);
  }
  data.resize(have);
  return data;
}

}  // namespace isc
