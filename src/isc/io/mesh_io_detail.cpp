#include "isc/io/detail/mesh_io_detail.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>

#include "isc/core/exceptions.h"

namespace isc::mesh_io_detail {

void fail(const std::string& path, const std::string& what) { throw IoError(path + ": " + what); }

std::string quote(std::string_view text) {
  constexpr std::size_t kMax = 32;
  static const char* const kHex = "0123456789ABCDEF";
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

std::string count_of(std::uint64_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

void reject_nul(const std::string& path, std::string_view text) {
  const auto* nul = static_cast<const char*>(std::memchr(text.data(), 0, text.size()));
  if (nul == nullptr) return;
  const auto line = 1 + std::count(text.data(), nul, '\n');
  fail(path, "line " + std::to_string(line) + ": unexpected NUL byte (binary data in a text file?)");
}

namespace {
// from_chars takes no leading '+', which some writers emit.
bool strip_plus(const char*& first, const char* last) {
  if (first == last || *first != '+') return true;
  ++first;
  return first != last && *first != '+' && *first != '-';
}
}  // namespace

ParseStatus parse_double(std::string_view token, double& value) {
  const char* first = token.data();
  const char* const last = first + token.size();
  if (!strip_plus(first, last) || first == last) return ParseStatus::Malformed;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ptr != last) return ParseStatus::Malformed;
  if (ec == std::errc::result_out_of_range) {
    // A well-formed number beyond double range: keep what strtod would give
    // (±inf for overflow, ±0 for underflow) rather than reject the file.
    // Underflow shows as a negative exponent or a leading "0."/".".
    const std::string_view digits = token.substr(token.find_first_not_of("+-"));
    const std::size_t e = digits.find_first_of("eE");
    const std::size_t lead = digits.find_first_not_of('0');
    const bool underflow = e != std::string_view::npos ? (e + 1 < digits.size() && digits[e + 1] == '-')
                                                       : (lead == std::string_view::npos || digits[lead] == '.');
    const double magnitude = underflow ? 0.0 : std::numeric_limits<double>::infinity();
    value = token.find('-') == 0 ? -magnitude : magnitude;
    return ParseStatus::Ok;
  }
  return ec == std::errc() ? ParseStatus::Ok : ParseStatus::Malformed;
}

ParseStatus parse_integer(std::string_view token, long long& value) {
  const char* first = token.data();
  const char* const last = first + token.size();
  if (!strip_plus(first, last) || first == last) return ParseStatus::Malformed;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ptr != last) return ParseStatus::Malformed;
  if (ec == std::errc::result_out_of_range) return ParseStatus::OutOfRange;
  return ec == std::errc() ? ParseStatus::Ok : ParseStatus::Malformed;
}

// ---------------------------------------------------------------------------
// TextCursor

TextCursor::TextCursor(const std::string& path, std::string_view text, char comment, std::size_t first_line)
    : path_(path), text_(text), line_(first_line), comment_(comment), has_comment_(comment != 0) {}

std::string_view TextCursor::take_token() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_]) && !is_comment(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

void TextCursor::skip_comment() {
  const std::size_t nl = text_.find('\n', pos_);
  pos_ = nl == std::string_view::npos ? text_.size() : nl;  // the line break itself stays
}

std::string_view TextCursor::token() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_space(c)) {
      ++pos_;
    } else if (is_comment(c)) {
      skip_comment();
    } else {
      break;
    }
  }
  return take_token();
}

std::string_view TextCursor::token_on_line() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') return {};
    if (is_comment(c)) {
      skip_comment();
      return {};
    }
    if (!is_space(c)) break;
    ++pos_;
  }
  return take_token();
}

void TextCursor::next_line() {
  const std::size_t nl = text_.find('\n', pos_);
  if (nl == std::string_view::npos) {
    pos_ = text_.size();
  } else {
    pos_ = nl + 1;
    ++line_;
  }
}

void TextCursor::fail(const std::string& what) const {
  mesh_io_detail::fail(path_, "line " + std::to_string(line_) + ": " + what);
}

double TextCursor::to_double(std::string_view token) const {
  double value = 0;
  if (parse_double(token, value) != ParseStatus::Ok) fail("malformed number " + quote(token));
  return value;
}

long long TextCursor::to_integer(std::string_view token) const {
  long long value = 0;
  switch (parse_integer(token, value)) {
    case ParseStatus::Ok:
      return value;
    case ParseStatus::OutOfRange:
      fail("integer out of range " + quote(token));
    case ParseStatus::Malformed:
      break;
  }
  fail("malformed integer " + quote(token));
}

// ---------------------------------------------------------------------------
// ByteCursor

std::size_t scalar_size(Scalar type) {
  switch (type) {
    case Scalar::I8:
    case Scalar::U8:
      return 1;
    case Scalar::I16:
    case Scalar::U16:
      return 2;
    case Scalar::I32:
    case Scalar::U32:
    case Scalar::F32:
      return 4;
    case Scalar::F64:
      return 8;
  }
  return 1;
}

bool is_integer(Scalar type) { return type != Scalar::F32 && type != Scalar::F64; }

namespace {
// Reinterprets the low sizeof(To) bytes of `bits` (no UB for any bit pattern).
template <class To, class From>
To bit_cast_to(std::uint64_t bits) {
  const auto narrow = static_cast<From>(bits);
  To value;
  static_assert(sizeof(To) == sizeof(From));
  std::memcpy(&value, &narrow, sizeof(To));
  return value;
}
}  // namespace

std::uint64_t ByteCursor::load(std::size_t n) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + pos_);
  std::uint64_t value = 0;
  if (big_endian_) {
    for (std::size_t i = 0; i < n; ++i) value = value << 8 | p[i];
  } else {
    for (std::size_t i = n; i-- > 0;) value = value << 8 | p[i];
  }
  pos_ += n;
  return value;
}

bool ByteCursor::skip(std::size_t n) {
  if (remaining() < n) return false;
  pos_ += n;
  return true;
}

long long ByteCursor::as_integer(Scalar type, std::uint64_t bits) {
  switch (type) {
    case Scalar::I8:
      return bit_cast_to<std::int8_t, std::uint8_t>(bits);
    case Scalar::I16:
      return bit_cast_to<std::int16_t, std::uint16_t>(bits);
    case Scalar::I32:
      return bit_cast_to<std::int32_t, std::uint32_t>(bits);
    default:  // unsigned: at most 32 bits, so it fits
      return static_cast<long long>(bits);
  }
}

bool ByteCursor::read(Scalar type, double& value) {
  if (remaining() < scalar_size(type)) return false;
  const std::uint64_t bits = load(scalar_size(type));
  if (type == Scalar::F32) {
    value = bit_cast_to<float, std::uint32_t>(bits);
  } else if (type == Scalar::F64) {
    value = bit_cast_to<double, std::uint64_t>(bits);
  } else {
    value = static_cast<double>(as_integer(type, bits));
  }
  return true;
}

bool ByteCursor::read(Scalar type, long long& value) {
  if (remaining() < scalar_size(type)) return false;
  value = as_integer(type, load(scalar_size(type)));
  return true;
}

// ---------------------------------------------------------------------------
// Triangulation

namespace {
/// Twice the signed area of triangle abc (> 0: counter-clockwise).
template <class P>
double orient(const P& a, const P& b, const P& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
template <class P>
bool same(const P& a, const P& b) {
  return a.x == b.x && a.y == b.y;
}
void emit(const int* poly, std::size_t a, std::size_t b, std::size_t c, std::vector<int>& tris) {
  tris.push_back(poly[a]);
  tris.push_back(poly[b]);
  tris.push_back(poly[c]);
}
}  // namespace

void Triangulator::triangulate(const int* poly, std::size_t n, std::vector<int>& tris) {
  if (n == 3) return emit(poly, 0, 1, 2, tris);
  budget_ += 64 * n;
  if (!project(poly, n)) return fan(poly, n, 0, n, tris);
  // Starting at corner 1 makes a small convex polygon come out as the fan
  // from corner 0, the split most tools make. A large one would then give
  // corner 0 a valence of n, which makes the edge collapse in resample()
  // quadratic in n (CGAL re-evaluates every edge of a vertex next to each
  // collapse); so past kMaxFanCorners the search skips the corner after each
  // ear, clipping every other corner per lap: a convex polygon then splits
  // like a balanced binary tree, no corner getting more than about
  // 2·log2(n) edges.
  const bool balanced = n > kMaxFanCorners;
  std::size_t m = n, i = 1, misses = 0;
  while (m > 3) {
    const std::size_t a = prev_[i], b = next_[i];
    if (is_ear(a, i, b)) {
      emit(poly, a, i, b, tris);
      next_[a] = b;
      prev_[b] = a;
      --m;
      misses = 0;
      i = balanced && m > 3 ? next_[b] : b;
      continue;
    }
    if (++misses > m || budget_ == 0) return fan(poly, n, i, m, tris);  // degenerate polygon (or budget spent)
    i = b;
  }
  emit(poly, prev_[i], i, next_[i], tris);
}

/// Projects the polygon to 2-D in its Newell plane, oriented so that it runs
/// counter-clockwise, and links its corners in a ring. False if it has no
/// well-defined plane.
bool Triangulator::project(const int* poly, std::size_t n) {
  const auto position = [&](std::size_t i) {
    const double* p = &xyz_[3 * static_cast<std::size_t>(poly[i])];
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) centre += position(i);
  centre /= static_cast<double>(n);
  // The sum of edge cross products is Newell's normal, robust for non-planar
  // and non-convex polygons; taken about the centre for accuracy.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) normal += (position(i) - centre).cross(position((i + 1) % n) - centre);
  const double length = normal.norm();
  if (!(length > 0) || !std::isfinite(length)) return false;
  normal /= length;
  Eigen::Index axis = 0;
  normal.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d u = normal.cross(Eigen::Vector3d::Unit(axis)).normalized();
  const Eigen::Vector3d w = normal.cross(u);  // (u, w, normal) is right-handed
  points_.resize(n);
  prev_.resize(n);
  next_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = position(i) - centre;
    points_[i] = {d.dot(u), d.dot(w)};
    prev_[i] = (i + n - 1) % n;
    next_[i] = (i + 1) % n;
  }
  return true;
}

/// Whether corner i, between a and b, is convex with no other remaining
/// corner inside or on its triangle (corners at the very same spot, as in
/// polygons with bridged holes, do not count).
bool Triangulator::is_ear(std::size_t a, std::size_t i, std::size_t b) {
  if (budget_ == 0) return false;
  --budget_;
  const Point2 &pa = points_[a], &pi = points_[i], &pb = points_[b];
  if (!(orient(pa, pi, pb) > 0)) return false;
  for (std::size_t j = next_[b]; j != a; j = next_[j]) {
    if (budget_ == 0) return false;
    --budget_;
    const Point2& q = points_[j];
    if (same(q, pa) || same(q, pi) || same(q, pb)) continue;
    if (orient(pa, pi, q) >= 0 && orient(pi, pb, q) >= 0 && orient(pb, pa, q) >= 0) return false;
  }
  return true;
}

/// Fans the m corners left, starting at `start`: around the ring once
/// clipping has begun, else (m == n, ring maybe not set up) in order.
/// Polygons of more than kMaxFanCorners corners get the balanced split
/// instead: triangles (r0, r1, r2), (r2, r3, r4), ... around the ring, then the
/// same on the ring of the corners kept, so that no corner gets more than
/// about 2·log2(m) edges (see triangulate()).
void Triangulator::fan(const int* poly, std::size_t n, std::size_t start, std::size_t m, std::vector<int>& tris) const {
  if (n > kMaxFanCorners) {
    std::vector<std::size_t> ring(m), kept;
    ring[0] = start;
    for (std::size_t k = 1; k < m; ++k) ring[k] = m == n ? (start + k) % n : next_[ring[k - 1]];
    while (ring.size() > 3) {
      kept.clear();
      std::size_t k = 0;
      for (; k + 2 < ring.size(); k += 2) {
        emit(poly, ring[k], ring[k + 1], ring[k + 2], tris);
        kept.push_back(ring[k]);
      }
      for (; k < ring.size(); ++k) kept.push_back(ring[k]);  // the last one or two corners go on
      ring.swap(kept);
    }
    emit(poly, ring[0], ring[1], ring[2], tris);
    return;
  }
  if (m == n) {
    for (std::size_t k = 1; k + 1 < n; ++k) emit(poly, start, (start + k) % n, (start + k + 1) % n, tris);
    return;
  }
  std::size_t v = next_[start];
  for (std::size_t k = 0; k + 2 < m; ++k, v = next_[v]) emit(poly, start, v, next_[v], tris);
}

// ---------------------------------------------------------------------------
// MeshBuilder

std::string FaceRef::str() const {
  return (line ? "line " + std::to_string(line) + ": " : std::string()) + "face " + std::to_string(face);
}

void MeshBuilder::declare_vertices(std::uint64_t n) {
  if (n > static_cast<std::uint64_t>(INT_MAX))
    fail(path_, "too many vertices (" + std::to_string(n) + ", at most " + std::to_string(INT_MAX) + ")");
  declared_ = true;
  declared_vertices_ = n;
  xyz_.reserve(3 * n);
}

void MeshBuilder::out_of_range(const FaceRef& where, long long index, std::uint64_t vertices) const {
  fail(path_, where.str() + " has index " + std::to_string(index + index_base_) + " out of range (" +
                  count_of(vertices, "vertex", "vertices") + ")");
}

void MeshBuilder::add_polygon(const long long* corners, std::size_t n, const FaceRef& where) {
  if (n < 3) fail(path_, where.str() + " has " + count_of(n, "corner", "corners") + " (at least 3 needed)");
  const std::uint64_t limit = declared_ ? declared_vertices_ : static_cast<std::uint64_t>(INT_MAX);
  const std::size_t have = num_vertices();
  bool positions_known = true;
  poly_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const long long index = corners[c];
    if (index < 0 || static_cast<std::uint64_t>(index) >= limit)
      out_of_range(where, index, declared_ ? declared_vertices_ : have);
    if (static_cast<std::size_t>(index) >= have) {
      positions_known = false;
      if (!declared_) forward_.push_back({where, index});
    }
    poly_[c] = static_cast<int>(index);
  }
  ++faces_;
  if (n == 3 || positions_known) return triangulator_.triangulate(poly_.data(), n, tris_);
  pending_.push_back({tris_.size(), pending_corners_.size(), pending_corners_.size() + n});
  pending_corners_.insert(pending_corners_.end(), poly_.begin(), poly_.end());
}

TriMesh MeshBuilder::finish() {
  const std::size_t nv = num_vertices();
  if (nv == 0) fail(path_, "no vertices");
  if (faces_ == 0) fail(path_, "no faces");
  if (nv > static_cast<std::size_t>(INT_MAX))
    fail(path_, "too many vertices (" + std::to_string(nv) + ", at most " + std::to_string(INT_MAX) + ")");
  for (const ForwardRef& ref : forward_)
    if (static_cast<std::size_t>(ref.index) >= nv) out_of_range(ref.where, ref.index, nv);

  if (!pending_.empty()) {  // splice the late polygons' triangles in, keeping file order
    std::vector<int> all;
    all.reserve(tris_.size() + 3 * pending_corners_.size());
    std::size_t from = 0;
    for (const Pending& p : pending_) {
      all.insert(all.end(), tris_.begin() + static_cast<std::ptrdiff_t>(from),
                 tris_.begin() + static_cast<std::ptrdiff_t>(p.at));
      triangulator_.triangulate(&pending_corners_[p.begin], p.end - p.begin, all);
      from = p.at;
    }
    all.insert(all.end(), tris_.begin() + static_cast<std::ptrdiff_t>(from), tris_.end());
    tris_.swap(all);
  }

  using RowMajorV = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  using RowMajorF = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
  TriMesh mesh;
  mesh.V = Eigen::Map<const RowMajorV>(xyz_.data(), static_cast<Eigen::Index>(nv), 3);
  mesh.F = Eigen::Map<const RowMajorF>(tris_.data(), static_cast<Eigen::Index>(tris_.size() / 3), 3);
  return mesh;
}

}  // namespace isc::mesh_io_detail
