#pragma once
// OpenCV FileStorage documents as isc keeps them (descriptor files, template
// banks): a file checked before OpenCV parses it (prefix, size, nesting,
// lines), matrices read with their sizes checked, documents written
// atomically, gzip-compressed by name.

#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <string>

namespace isc {

/// Reads a matrix node as cv::FileStorage writes one (rows, cols, dt, data).
/// Before anything is allocated, checks that rows × cols × channels is the
/// number of values the node holds, so a file cannot make the reader
/// allocate more than its own size warrants. An absent node gives an empty
/// matrix (the caller checks). Throws IoError "<path>: <what> ..." otherwise.
cv::Mat read_matrix(const cv::FileNode& node, const std::string& path, const std::string& what);

/// Largest text a descriptor or bank file may hold, after decompression
/// (1 GiB): OpenCV's FileStorage reads a whole file into memory, so a small
/// .gz that inflates to gigabytes (a "gzip bomb") must be refused before it
/// is parsed. Room enough for banks of some 2 000 meshes in mode all with
/// --points 50 (member sizes in storage.cpp).
constexpr std::uint64_t kMaxStorageBytes = std::uint64_t{1} << 30;

/// Deepest nesting an isc file may have: brackets ('[', '{') open at once,
/// and columns of indentation (leading "- " included) outside brackets. isc
/// writes 1 and 9; OpenCV's parser recurses per level, so deep nesting
/// would overflow its stack.
constexpr std::uint64_t kMaxStorageNesting = 64;
constexpr std::uint64_t kMaxStorageIndent = 256;
/// Longest line an isc file may have (1 MiB). OpenCV wraps long lists and
/// caps a string at 4096 characters, so isc's lines stay under some 8 KiB.
constexpr std::uint64_t kMaxStorageLine = std::uint64_t{1} << 20;

/// Checks a descriptor or bank file before OpenCV's FileStorage parses it,
/// in one streaming pass (little memory, whatever the size): throws IoError
/// "<path>: not <what>" unless its text (after gzip decompression for a name
/// ending in ".gz") begins with `prefix`, IoError naming `path` if that text
/// is longer than `limit` bytes, and IoError "<path>: not <what> (nested
/// more than N deep)" (or "indented more than N columns deep", "a line
/// longer than N bytes") past kMaxStorageNesting, kMaxStorageIndent or
/// kMaxStorageLine; nesting counts outside quoted strings. isc's
/// files begin with "%YAML:1.0\n---\nformat: <kind>\n", so anything else
/// never reaches the parser. A damaged gzip stream past the prefix is left
/// to the parser, which names it.
void check_storage(const std::string& path, const std::string& prefix, const std::string& what,
                   std::uint64_t limit = kMaxStorageBytes);

/// check_storage for YAML text already in memory (e.g. the header of a
/// binary bank): IoError "<path>: not <what>" unless `text` begins with
/// `prefix`, and past the same size, nesting, indentation and line limits.
void check_storage_text(const std::string& text, const std::string& path, const std::string& prefix,
                        const std::string& what, std::uint64_t limit = kMaxStorageBytes);

/// Writes an OpenCV FileStorage (YAML) document to `path`: `fill` puts the
/// nodes into a storage kept in memory, whose text is then written through
/// write_atomically, gzip-compressed when `path` ends in ".gz" (as OpenCV
/// would). Every write is checked, so a full disk or a missing folder is an
/// IoError naming `path` (and `what`, e.g. "bank"), with nothing left
/// behind and nothing logged by OpenCV.
void write_storage(const std::string& path, const std::string& what, const std::function<void(cv::FileStorage&)>& fill);

/// Throws IoError "<path>: cannot open <what>" unless `path` opens for
/// reading: asked before OpenCV is, which logs a line of its own on stderr
/// for a file it cannot open.
void check_readable(const std::string& path, const std::string& what);

/// Opens the FileStorage document at `path` for reading (given `text`: that
/// text, in memory, e.g. from inflate_gzip_file) and runs `read` on it, the
/// reading side of write_storage. Throws IoError "<path>: cannot open <what>"
/// when OpenCV cannot open it, and what `read` and OpenCV throw (the caller
/// words them, detail::with_storage_errors).
void read_storage(const std::string& path, const std::string& what, const std::string* text,
                  const std::function<void(cv::FileStorage&)>& read);

/// Whether `path` ends in ".gz", the name by which OpenCV's FileStorage
/// (and check_storage) inflate a file.
bool gz_name(const std::string& path);

/// The inflated text of a gzip file whose name does not end in ".gz" (which
/// FileStorage would read as it is): counted in a first pass, refused past
/// kMaxStorageBytes, then read into a string of that size. Throws IoError
/// "<path>: cannot open bank file", "<path>: decompresses to more than ..."
/// or "<path>: damaged or truncated gzip stream (<zlib's reason>)".
std::string inflate_gzip_file(const std::string& path);

}  // namespace isc
