#pragma once
// Reading a file the user named, whatever it turns out to be: a regular
// file, a pipe, a folder, a device. Meshes and manifests come through here.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace isc {

/// How many bytes read_input_file hands to its `check_head` before reading
/// the rest.
constexpr std::size_t kInputHeadBytes = 64 * 1024;

/// The whole content of `path`: a regular file, or a pipe read to its end (a
/// named pipe nobody writes to reads as empty, without waiting). Throws
/// IoError "<path>: <problem>" for a file that cannot be opened, a folder, a
/// device (/dev/zero would never end), content beyond `max_bytes`, or a read
/// error; an empty file is the caller's to judge. `check_head`, when given, sees the first
/// kInputHeadBytes (or all, if shorter) before the rest is read, and the
/// file's size when known (else 0), so that a header that cannot be right
/// stops a huge read early; it throws to refuse.
std::string read_input_file(const std::string& path, std::uint64_t max_bytes,
                            const std::function<void(std::string_view head, std::uint64_t size)>& check_head = {});

}  // namespace isc
