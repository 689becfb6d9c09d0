#pragma once
// Internals of mesh_io shared by the format readers: error reporting,
// bounds-checked number parsing, a text tokenizer, a binary byte cursor and
// the builder every reader fills and that makes the TriMesh.
// Not part of the public API.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "isc/core/mesh.h"

namespace isc::mesh_io_detail {

/// Throws IoError "<path>: <what>".
[[noreturn]] void fail(const std::string& path, const std::string& what);

/// `text` in single quotes for an error message: cut to 32 characters, bytes
/// outside printable ASCII shown as \xHH, so a message stays one clean line.
std::string quote(std::string_view text);

/// "1 vertex" / "5 vertices"; used to phrase counts in messages.
std::string count_of(std::uint64_t n, const char* singular, const char* plural);

/// Throws "line L: unexpected NUL byte ..." if `text` contains a NUL byte:
/// text formats never do, so it means binary data or corruption.
void reject_nul(const std::string& path, std::string_view text);

enum class ParseStatus { Ok, Malformed, OutOfRange };

/// The whole token as a double ("nan", "inf", a leading '+' accepted). A
/// magnitude beyond double range reads as ±inf or 0, like strtod.
ParseStatus parse_double(std::string_view token, double& value);
/// The whole token as a decimal integer (a leading '+' accepted).
ParseStatus parse_integer(std::string_view token, long long& value);

/// Whitespace-separated tokens of a text file, with line tracking for error
/// messages and optional comments running from `comment` to the line end.
class TextCursor {
 public:
  /// `first_line` numbers the first line of `text` (when it starts mid-file).
  TextCursor(const std::string& path, std::string_view text, char comment = 0, std::size_t first_line = 1);

  /// The next token, crossing line breaks and comments; empty at the end.
  std::string_view token();
  /// The next token on the current line; empty at the line's end.
  std::string_view token_on_line();
  /// Skips the rest of the current line, line break included.
  void next_line();

  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t remaining() const { return text_.size() - pos_; }
  /// 1-based line of the cursor (of the token just returned).
  std::size_t line() const { return line_; }

  /// Throws IoError "<path>: line L: <what>".
  [[noreturn]] void fail(const std::string& what) const;
  /// `token` parsed as a number; throws a "malformed number" error otherwise.
  double to_double(std::string_view token) const;
  long long to_integer(std::string_view token) const;

 private:
  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  bool is_comment(char c) const { return has_comment_ && c == comment_; }
  std::string_view take_token();
  void skip_comment();

  const std::string& path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  char comment_;
  bool has_comment_;
};

/// Binary scalar types (PLY's; STL uses F32).
enum class Scalar : std::uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };
std::size_t scalar_size(Scalar type);
bool is_integer(Scalar type);

/// Reads binary scalars of either byte order; every read is bounds-checked
/// and returns false (consuming nothing) when the data runs out.
class ByteCursor {
 public:
  ByteCursor(std::string_view bytes, bool big_endian) : bytes_(bytes), big_endian_(big_endian) {}

  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool skip(std::size_t n);
  bool read(Scalar type, double& value);
  /// Integer types only (the caller checks is_integer).
  bool read(Scalar type, long long& value);

 private:
  /// The next n bytes as an unsigned integer in the file's byte order.
  std::uint64_t load(std::size_t n);
  /// The value of an integer type's bits, sign-extended where signed.
  static long long as_integer(Scalar type, std::uint64_t bits);

  std::string_view bytes_;
  std::size_t pos_ = 0;
  bool big_endian_;
};

/// Names a face in error messages: "line 7: face 3", or "face 3" for
/// binary formats.
struct FaceRef {
  std::uint64_t face = 0;
  std::size_t line = 0;  ///< 0: no line
  std::string str() const;
};

/// Splits polygons into triangles that keep the polygon's winding: ear
/// clipping in the polygon's Newell plane, a fan when that fails.
///
/// Ear clipping is quadratic to cubic in the corner count, so all polygons of
/// one file share a work budget that grows with their corners (generous for
/// any real mesh); a hostile file with huge polygons gets fans once it is
/// spent instead of stalling the reader.
class Triangulator {
 public:
  /// Polygons with at most this many corners are clipped ear by ear from
  /// corner 1 (a convex one becomes the fan from corner 0); larger ones skip
  /// a corner after each ear (a convex one then splits like a balanced
  /// binary tree, no corner getting more than about 2·log2(n) edges).
  static constexpr std::size_t kMaxFanCorners = 12;
  /// Positions are read from `xyz` (3 per vertex) when triangulating.
  explicit Triangulator(const std::vector<double>& xyz) : xyz_(xyz) {}
  /// Appends the triangles of polygon `poly` (n >= 3 valid indices) to `tris`.
  void triangulate(const int* poly, std::size_t n, std::vector<int>& tris);

 private:
  struct Point2 {
    double x, y;
  };
  bool project(const int* poly, std::size_t n);
  bool is_ear(std::size_t a, std::size_t i, std::size_t b);
  void fan(const int* poly, std::size_t n, std::size_t start, std::size_t m, std::vector<int>& tris) const;

  const std::vector<double>& xyz_;
  std::size_t budget_ = 50'000'000;
  std::vector<Point2> points_;
  std::vector<std::size_t> prev_, next_;
};

/// Collects what a reader finds, checks each face where the reader still
/// knows its location, triangulates, and makes the TriMesh. Only vertices
/// and final triangles are stored, in file order.
class MeshBuilder {
 public:
  /// `index_base` is added to indices shown in messages (1 for OBJ).
  explicit MeshBuilder(const std::string& path, int index_base = 0)
      : path_(path), index_base_(index_base), triangulator_(xyz_) {}

  /// The header said how many vertices there are (OFF, PLY), so indices are
  /// range-checked as faces arrive; otherwise (OBJ) indices beyond the
  /// vertices read so far are checked by finish().
  void declare_vertices(std::uint64_t n);
  /// Room for n triangles (already bounded by the file size).
  void reserve_triangles(std::uint64_t n) { tris_.reserve(3 * n); }

  void add_vertex(double x, double y, double z) {
    xyz_.push_back(x);
    xyz_.push_back(y);
    xyz_.push_back(z);
  }
  std::size_t num_vertices() const { return xyz_.size() / 3; }

  /// Adds a polygon of n 0-based indices. Throws IoError naming `where` for
  /// fewer than 3 corners or an index out of range.
  void add_polygon(const long long* corners, std::size_t n, const FaceRef& where);

  /// Throws IoError for no vertices, no faces or a forward index that never
  /// got its vertex.
  TriMesh finish();

 private:
  [[noreturn]] void out_of_range(const FaceRef& where, long long index, std::uint64_t vertices) const;

  /// A polygon that referred to vertices not read yet: triangulated by
  /// finish(), its triangles go before tris_[at].
  struct Pending {
    std::size_t at, begin, end;  ///< corners are pending_corners_[begin, end)
  };
  struct ForwardRef {
    FaceRef where;
    long long index;
  };

  const std::string& path_;
  int index_base_;
  bool declared_ = false;
  std::uint64_t declared_vertices_ = 0;
  std::uint64_t faces_ = 0;
  std::vector<double> xyz_;
  std::vector<int> tris_;
  std::vector<int> poly_;
  std::vector<Pending> pending_;
  std::vector<int> pending_corners_;
  std::vector<ForwardRef> forward_;
  Triangulator triangulator_;
};

// One reader per format; `data` is the whole file, known to be non-empty.
TriMesh read_off(const std::string& path, std::string_view data);
TriMesh read_ply(const std::string& path, std::string_view data);
TriMesh read_obj(const std::string& path, std::string_view data);
TriMesh read_stl(const std::string& path, std::string_view data);

}  // namespace isc::mesh_io_detail
