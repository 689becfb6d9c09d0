// The four format readers. Each walks the whole file in memory and hands
// vertices and faces to a MeshBuilder, with the face's location for messages.

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <optional>
#include <unordered_map>

#include "isc/io/detail/mesh_io_detail.h"

namespace isc::mesh_io_detail {

namespace {

[[noreturn]] void truncated(const std::string& path, const std::string& expected, std::uint64_t got) {
  fail(path, "truncated: expected " + expected + ", file ends after " + std::to_string(got));
}

/// Rejects a header count that the rest of the file cannot possibly hold,
/// before anything is reserved for it.
void check_capacity(const std::string& path, std::uint64_t claimed, std::uint64_t capacity, const std::string& what,
                    std::size_t file_size) {
  if (claimed > capacity)
    fail(path, "truncated or corrupt: header claims " + what + ", more than a " + std::to_string(file_size) +
                   "-byte file can hold");
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;  // b is lower case
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------
// OFF

namespace {

/// Whether `word` is "OFF" with only the prefixes that add per-vertex data
/// we skip (ST texture coordinates, C colours, N normals).
/// OFF, COFF, NOFF, NCOFF, STOFF, ... in upper case, or all in lower case
/// (as some writers spell it).
bool is_off_keyword(std::string_view word) {
  std::string upper(word);
  const bool lower = upper.find_first_not_of("stcnof") == std::string::npos;
  if (lower)
    for (char& c : upper) c = static_cast<char>(c - 'a' + 'A');
  if (upper.size() < 3 || upper.substr(upper.size() - 3) != "OFF") return false;
  return upper.substr(0, upper.size() - 3).find_first_not_of("STCN") == std::string::npos;
}

/// The text without a UTF-8 byte-order mark in front (some editors write
/// one): the file's first token is its keyword.
std::string_view without_bom(std::string_view data) {
  return data.substr(0, 3) == "\xEF\xBB\xBF" ? data.substr(3) : data;
}

long long off_count(TextCursor& cur, std::string_view token, const char* what) {
  if (token.empty()) cur.fail(std::string("bad header: missing ") + what + " count");
  const long long n = cur.to_integer(token);
  if (n < 0) cur.fail(std::string("bad header: negative ") + what + " count " + std::to_string(n));
  return n;
}

}  // namespace

TriMesh read_off(const std::string& path, std::string_view data) {
  reject_nul(path, data);
  TextCursor cur(path, without_bom(data), '#');
  const std::string_view keyword = cur.token();
  if (keyword.empty()) fail(path, "empty file (only whitespace and comments)");
  if (!is_off_keyword(keyword)) {
    if (keyword.size() > 3 && keyword.substr(keyword.size() - 3) == "OFF")
      fail(path, "unsupported OFF variant " + quote(keyword) + " (only 3-D OFF is read)");
    fail(path, "bad header: expected OFF, COFF, NOFF or NCOFF, found " + quote(keyword));
  }
  // The counts follow on the header line or on the next one.
  std::string_view token = cur.token_on_line();
  if (token == "BINARY") fail(path, "binary OFF is not supported");
  if (token.empty()) token = cur.token();
  const long long nv = off_count(cur, token, "vertex");
  const long long nf = off_count(cur, cur.token(), "face");
  if (const std::string_view edges = cur.token_on_line(); !edges.empty()) cur.to_integer(edges);  // unused
  cur.next_line();

  // Every number takes at least a character and a separator; a vertex has
  // three of them, a face at least its corner count.
  const std::uint64_t tokens = (cur.remaining() + 1) / 2;
  const auto unv = static_cast<std::uint64_t>(nv), unf = static_cast<std::uint64_t>(nf);
  check_capacity(path, unv, tokens / 3, count_of(unv, "vertex", "vertices"), data.size());
  check_capacity(path, unf, tokens - 3 * unv, count_of(unf, "face", "faces"), data.size());

  MeshBuilder mesh(path);
  mesh.declare_vertices(unv);
  // The most values after x y z on one vertex line: colours, normals and
  // texture coordinates are skipped, and so would be further vertices on the
  // same line, which a truncation then explains.
  std::size_t most_extra = 0;
  const auto explain = [&](const std::string& message) {
    if (most_extra < 3) return message;
    return message + " (a vertex line holds " + std::to_string(3 + most_extra) +
           " numbers: OFF takes one vertex per line and skips the rest of it)";
  };
  for (long long i = 0; i < nv; ++i) {
    double p[3];
    for (double& x : p) {
      const std::string_view t = cur.token();
      if (t.empty())
        fail(path, explain("truncated: expected " + count_of(unv, "vertex", "vertices") + ", file ends after " +
                           std::to_string(i)));
      x = cur.to_double(t);
    }
    mesh.add_vertex(p[0], p[1], p[2]);
    std::size_t extra = 0;
    while (!cur.token_on_line().empty()) ++extra;
    most_extra = std::max(most_extra, extra);
    cur.next_line();
  }

  mesh.reserve_triangles(std::min(unf, tokens - 3 * unv));
  std::vector<long long> corners;
  for (long long k = 0; k < nf; ++k) {
    const std::string_view t = cur.token();
    if (t.empty())
      fail(path,
           explain("truncated: expected " + count_of(unf, "face", "faces") + ", file ends after " + std::to_string(k)));
    const std::size_t line = cur.line();
    const long long n = cur.to_integer(t);
    if (n < 0) cur.fail("face " + std::to_string(k) + " has a negative corner count " + std::to_string(n));
    // A face is one line, so a short one cannot swallow the next face.
    corners.clear();
    for (long long j = 0; j < n; ++j) {
      const std::string_view index = cur.token_on_line();
      if (index.empty()) {
        if (cur.at_end()) truncated(path, count_of(unf, "face", "faces"), static_cast<std::uint64_t>(k));
        cur.fail("face " + std::to_string(k) + " lists " + std::to_string(j) + " of its " + std::to_string(n) +
                 " corners");
      }
      corners.push_back(cur.to_integer(index));
    }
    mesh.add_polygon(corners.data(), corners.size(), {static_cast<std::uint64_t>(k), line});
    cur.next_line();  // per-face colour
  }
  return mesh.finish();
}

// ---------------------------------------------------------------------------
// PLY

namespace {

struct PlyProperty {
  std::string name;
  Scalar type = Scalar::F32;  ///< of the value, or of each list item
  bool is_list = false;
  Scalar count_type = Scalar::U8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  ///< first byte after "end_header\n"
  std::size_t body_line = 0;    ///< line number of that byte
};

std::optional<Scalar> ply_scalar(std::string_view name) {
  struct Entry {
    const char* name;
    Scalar type;
  };
  static constexpr Entry kTypes[] = {
      {"char", Scalar::I8},   {"int8", Scalar::I8},     {"uchar", Scalar::U8},   {"uint8", Scalar::U8},
      {"short", Scalar::I16}, {"int16", Scalar::I16},   {"ushort", Scalar::U16}, {"uint16", Scalar::U16},
      {"int", Scalar::I32},   {"int32", Scalar::I32},   {"uint", Scalar::U32},   {"uint32", Scalar::U32},
      {"float", Scalar::F32}, {"float32", Scalar::F32}, {"double", Scalar::F64}, {"float64", Scalar::F64}};
  for (const Entry& e : kTypes)
    if (name == e.name) return e.type;
  return std::nullopt;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t pos = 0;
  while (true) {
    pos = line.find_first_not_of(" \t\r", pos);
    if (pos == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t\r", pos), line.size());
    words.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  return words;
}

PlyHeader read_ply_header(const std::string& path, std::string_view data) {
  if (data.substr(0, 4) != "ply\n" && data.substr(0, 5) != "ply\r\n")
    fail(path, "not a PLY file (it does not start with a 'ply' line)");
  PlyHeader header;
  bool has_format = false;
  std::size_t pos = data.find('\n') + 1, line_no = 1;
  while (true) {
    const std::size_t nl = data.find('\n', pos);
    if (nl == std::string_view::npos) fail(path, "truncated header: no 'end_header' line");
    const std::string_view line = data.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const auto bad = [&](const std::string& what) { fail(path, "line " + std::to_string(line_no) + ": " + what); };
    const auto type_of = [&](std::string_view name) {
      const std::optional<Scalar> type = ply_scalar(name);
      if (!type) bad("unknown property type " + quote(name));
      return *type;
    };

    const std::vector<std::string_view> w = split_words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3) bad("bad format line " + quote(line));
      if (w[1] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (w[1] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (w[1] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else
        bad("unsupported PLY format " + quote(w[1]));
      has_format = true;
    } else if (w[0] == "element") {
      long long count = 0;
      if (w.size() != 3) bad("bad element line " + quote(line));
      if (parse_integer(w[2], count) != ParseStatus::Ok || count < 0)
        bad("element " + quote(w[1]) + " has a bad count " + quote(w[2]));
      header.elements.push_back({std::string(w[1]), static_cast<std::uint64_t>(count), {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) bad("property before any element");
      PlyProperty property;
      if (w.size() == 5 && w[1] == "list") {
        property.is_list = true;
        property.count_type = type_of(w[2]);
        property.type = type_of(w[3]);
        property.name = std::string(w[4]);
        if (!is_integer(property.count_type)) bad("list " + quote(w[4]) + " has a non-integer count type");
      } else if (w.size() == 3) {
        property.type = type_of(w[1]);
        property.name = std::string(w[2]);
      } else {
        bad("bad property line " + quote(line));
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      bad("unknown PLY header keyword " + quote(w[0]));
    }
  }
  if (!has_format) fail(path, "bad header: no 'format' line");
  header.body_offset = pos;
  header.body_line = line_no + 1;
  return header;
}

/// What a property contributes to the mesh.
enum class Role : std::uint8_t { Skip, X, Y, Z, Corners };

/// One PLY element with the role of each of its properties.
struct PlyReadPlan {
  const PlyElement& element;
  std::vector<Role> roles;
  bool is_vertex = false, is_face = false;

  std::string count(std::uint64_t n) const {
    if (is_vertex) return count_of(n, "vertex", "vertices");
    if (is_face) return count_of(n, "face", "faces");
    const std::string name = "'" + element.name + "' element";
    return count_of(n, name.c_str(), (name + "s").c_str());
  }
  std::string item(std::uint64_t i) const {
    return (is_vertex ? "vertex " : is_face ? "face " : "'" + element.name + "' element ") + std::to_string(i);
  }
};

std::vector<PlyReadPlan> plan_ply(const std::string& path, const PlyHeader& header) {
  std::vector<PlyReadPlan> plans;
  const PlyReadPlan* vertex = nullptr;
  const PlyReadPlan* face = nullptr;
  plans.reserve(header.elements.size());
  for (const PlyElement& e : header.elements) {
    plans.push_back({e, std::vector<Role>(e.properties.size(), Role::Skip)});
    PlyReadPlan& plan = plans.back();
    const auto find = [&](std::string_view name) {
      for (std::size_t p = 0; p < e.properties.size(); ++p)
        if (e.properties[p].name == name) return static_cast<int>(p);
      return -1;
    };
    if (e.name == "vertex" && !vertex) {
      plan.is_vertex = true;
      vertex = &plan;
      for (const char* axis : {"x", "y", "z"}) {
        const int p = find(axis);
        if (p < 0) fail(path, std::string("vertex element has no '") + axis + "' property");
        if (e.properties[p].is_list) fail(path, std::string("vertex property '") + axis + "' is a list");
        plan.roles[p] = static_cast<Role>(static_cast<int>(Role::X) + (axis[0] - 'x'));
      }
    } else if (e.name == "face" && !face) {
      plan.is_face = true;
      face = &plan;
      int p = find("vertex_indices");
      if (p < 0) p = find("vertex_index");
      if (p < 0) fail(path, "face element has no 'vertex_indices' property");
      if (!e.properties[p].is_list) fail(path, "face property '" + e.properties[p].name + "' is not a list");
      if (!is_integer(e.properties[p].type))
        fail(path, "face property '" + e.properties[p].name + "' has a non-integer index type");
      plan.roles[p] = Role::Corners;
    }
  }
  if (!vertex) fail(path, "no vertex element");
  if (!face) fail(path, "no faces (no face element)");
  return plans;
}

void read_binary_element(const std::string& path, const PlyReadPlan& plan, ByteCursor& cur, MeshBuilder& mesh) {
  const std::vector<PlyProperty>& properties = plan.element.properties;
  if (properties.empty()) return;  // occupies no bytes, however many there are
  std::vector<long long> corners;
  for (std::uint64_t i = 0; i < plan.element.count; ++i) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t p = 0; p < properties.size(); ++p) {
      const PlyProperty& property = properties[p];
      const Role role = plan.roles[p];
      const std::size_t size = scalar_size(property.type);
      if (!property.is_list) {
        const bool ok = role == Role::Skip ? cur.skip(size) : cur.read(property.type, xyz[static_cast<int>(role) - 1]);
        if (!ok) truncated(path, plan.count(plan.element.count), i);
        continue;
      }
      long long n = 0;
      if (!cur.read(property.count_type, n)) truncated(path, plan.count(plan.element.count), i);
      if (n < 0) fail(path, plan.item(i) + " has a negative list length " + std::to_string(n));
      if (static_cast<std::uint64_t>(n) > cur.remaining() / size) truncated(path, plan.count(plan.element.count), i);
      if (role != Role::Corners) {
        cur.skip(static_cast<std::size_t>(n) * size);
        continue;
      }
      corners.resize(static_cast<std::size_t>(n));
      for (long long& index : corners) cur.read(property.type, index);
    }
    if (plan.is_vertex) mesh.add_vertex(xyz[0], xyz[1], xyz[2]);
    if (plan.is_face) mesh.add_polygon(corners.data(), corners.size(), {i, 0});
  }
}

void read_ascii_element(const std::string& path, const PlyReadPlan& plan, TextCursor& cur, MeshBuilder& mesh) {
  const std::vector<PlyProperty>& properties = plan.element.properties;
  if (properties.empty()) return;
  std::vector<long long> corners;
  const auto next = [&](std::uint64_t i) {
    const std::string_view t = cur.token();
    if (t.empty()) truncated(path, plan.count(plan.element.count), i);
    return t;
  };
  for (std::uint64_t i = 0; i < plan.element.count; ++i) {
    double xyz[3] = {0, 0, 0};
    std::size_t line = 0;
    for (std::size_t p = 0; p < properties.size(); ++p) {
      const Role role = plan.roles[p];
      const std::string_view t = next(i);
      if (p == 0) line = cur.line();
      if (!properties[p].is_list) {
        if (role != Role::Skip) xyz[static_cast<int>(role) - 1] = cur.to_double(t);
        continue;
      }
      const long long n = cur.to_integer(t);
      if (n < 0) cur.fail(plan.item(i) + " has a negative list length " + std::to_string(n));
      if (role == Role::Corners) corners.clear();
      for (long long j = 0; j < n; ++j) {
        const std::string_view item = next(i);
        if (role == Role::Corners) corners.push_back(cur.to_integer(item));
      }
    }
    if (plan.is_vertex) mesh.add_vertex(xyz[0], xyz[1], xyz[2]);
    if (plan.is_face) mesh.add_polygon(corners.data(), corners.size(), {i, line});
  }
}

}  // namespace

TriMesh read_ply(const std::string& path, std::string_view data) {
  const PlyHeader header = read_ply_header(path, data);
  const std::vector<PlyReadPlan> plans = plan_ply(path, header);
  const std::string_view body = data.substr(header.body_offset);
  const bool ascii = header.format == PlyFormat::Ascii;
  if (ascii) reject_nul(path, data);

  // Each item takes at least its fixed-size bytes (binary) or one token of
  // two bytes per property (ascii): bound the counts before reserving.
  const std::uint64_t capacity = ascii ? (body.size() + 1) / 2 : body.size();
  std::uint64_t needed = 0;
  for (const PlyReadPlan& plan : plans) {
    std::uint64_t per_item = 0;
    for (const PlyProperty& property : plan.element.properties)
      per_item += ascii ? 1 : scalar_size(property.is_list ? property.count_type : property.type);
    if (per_item == 0) continue;
    check_capacity(path, plan.element.count, (capacity - needed) / per_item, plan.count(plan.element.count),
                   data.size());
    needed += plan.element.count * per_item;
  }

  MeshBuilder mesh(path);
  for (const PlyReadPlan& plan : plans) {
    if (plan.is_vertex) mesh.declare_vertices(plan.element.count);
    if (plan.is_face) mesh.reserve_triangles(plan.element.count);
  }
  if (ascii) {
    TextCursor cur(path, body, 0, header.body_line);
    for (const PlyReadPlan& plan : plans) read_ascii_element(path, plan, cur, mesh);
  } else {
    ByteCursor cur(body, header.format == PlyFormat::BinaryBigEndian);
    for (const PlyReadPlan& plan : plans) read_binary_element(path, plan, cur, mesh);
  }
  return mesh.finish();
}

// ---------------------------------------------------------------------------
// OBJ

namespace {

bool empty_or_integer(std::string_view part) {
  long long unused = 0;
  return part.empty() || parse_integer(part, unused) == ParseStatus::Ok;
}

/// The 0-based vertex index of a face corner "v", "v/t", "v//n" or "v/t/n";
/// negative v counts back from the `nv` vertices read so far.
long long obj_corner(const TextCursor& cur, std::string_view corner, long long nv) {
  const std::size_t slash = corner.find('/');
  const std::string_view vertex = corner.substr(0, slash);
  if (slash != std::string_view::npos) {
    const std::string_view rest = corner.substr(slash + 1);
    const std::size_t second = rest.find('/');
    const std::string_view texture = rest.substr(0, second);
    const std::string_view normal = second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
    if (!empty_or_integer(texture) || !empty_or_integer(normal)) cur.fail("malformed face corner " + quote(corner));
  }
  if (vertex.empty()) cur.fail("malformed face corner " + quote(corner));
  const long long i = cur.to_integer(vertex);
  if (i > 0) return i - 1;
  if (i == 0) cur.fail("face corner " + quote(corner) + " has index 0 (OBJ indices start at 1)");
  if (i < -nv)
    cur.fail("relative index " + std::to_string(i) + " reaches before the first vertex (" +
             count_of(static_cast<std::uint64_t>(nv), "vertex", "vertices") + " so far)");
  return nv + i;
}

}  // namespace

TriMesh read_obj(const std::string& path, std::string_view data) {
  reject_nul(path, data);
  TextCursor cur(path, without_bom(data), '#');
  MeshBuilder mesh(path, 1);
  std::vector<long long> corners;
  std::uint64_t faces = 0;
  while (!cur.at_end()) {
    const std::string_view keyword = cur.token_on_line();
    if (keyword == "v") {
      double p[3];
      for (int c = 0; c < 3; ++c) {
        const std::string_view t = cur.token_on_line();
        if (t.empty()) cur.fail("vertex has " + count_of(c, "coordinate", "coordinates") + " (3 needed)");
        p[c] = cur.to_double(t);
      }
      mesh.add_vertex(p[0], p[1], p[2]);  // an optional w or colour follows: ignored
    } else if (keyword == "f") {
      const auto nv = static_cast<long long>(mesh.num_vertices());
      corners.clear();
      for (std::string_view t = cur.token_on_line(); !t.empty(); t = cur.token_on_line())
        corners.push_back(obj_corner(cur, t, nv));
      mesh.add_polygon(corners.data(), corners.size(), {faces++, cur.line()});
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p and unknown records carry nothing we keep.
    cur.next_line();
  }
  return mesh.finish();
}

// ---------------------------------------------------------------------------
// STL

namespace {

/// Gives corners at exactly the same position one vertex, numbered in order
/// of first appearance (so the result does not depend on hashing).
class VertexMerger {
 public:
  VertexMerger(MeshBuilder& mesh, std::size_t expected) : mesh_(mesh) { index_.reserve(expected); }

  long long index_of(double x, double y, double z) {
    const auto next = static_cast<long long>(mesh_.num_vertices());
    if (std::isnan(x) || std::isnan(y) || std::isnan(z)) {  // equal to nothing, not even itself
      mesh_.add_vertex(x, y, z);
      return next;
    }
    const auto [it, inserted] = index_.try_emplace(Key{bits(x), bits(y), bits(z)}, next);
    if (inserted) mesh_.add_vertex(x, y, z);
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (const std::uint64_t v : k) {  // splitmix64-style mixing of each coordinate
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h ^= h >> 31;
        h *= 0xBF58476D1CE4E5B9ull;
      }
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  /// Bit pattern with -0 folded into +0: equal values, equal keys.
  static std::uint64_t bits(double v) {
    if (v == 0) v = 0;
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }

  MeshBuilder& mesh_;
  std::unordered_map<Key, long long, Hash> index_;
};

TriMesh read_binary_stl(const std::string& path, std::string_view data, std::uint64_t triangles) {
  constexpr std::size_t kHeader = 84, kRecord = 50;
  const std::uint64_t whole = (data.size() - kHeader) / kRecord;
  if (triangles > whole) truncated(path, count_of(triangles, "triangle", "triangles"), whole);
  if (triangles == 0) fail(path, "no faces (binary STL with 0 triangles)");
  MeshBuilder mesh(path);
  mesh.reserve_triangles(triangles);
  VertexMerger merger(mesh, triangles);
  ByteCursor cur(data.substr(kHeader), false);
  for (std::uint64_t t = 0; t < triangles; ++t) {
    cur.skip(12);  // the normal: the corner order defines the orientation
    long long corners[3];
    for (long long& corner : corners) {
      double p[3];
      for (double& x : p) cur.read(Scalar::F32, x);
      corner = merger.index_of(p[0], p[1], p[2]);
    }
    cur.skip(2);  // attribute byte count
    mesh.add_polygon(corners, 3, {t, 0});
  }
  return mesh.finish();
}

TriMesh read_ascii_stl(const std::string& path, std::string_view data) {
  TextCursor cur(path, data);
  MeshBuilder mesh(path);
  VertexMerger merger(mesh, data.size() / 256);
  std::vector<long long> corners;
  std::uint64_t facets = 0;
  const auto next = [&] {
    const std::string_view t = cur.token();
    if (t.empty()) fail(path, "truncated: file ends inside facet " + std::to_string(facets));
    return t;
  };
  const auto expect = [&](const char* word) {
    const std::string_view t = next();
    if (!iequals(t, word)) cur.fail(std::string("expected '") + word + "', found " + quote(t));
  };
  const auto number = [&] { return cur.to_double(next()); };

  for (std::string_view t = cur.token(); !t.empty(); t = cur.token()) {
    if (iequals(t, "solid") || iequals(t, "endsolid")) {
      cur.next_line();  // the solid's name
      continue;
    }
    if (!iequals(t, "facet")) cur.fail("expected 'facet' or 'endsolid', found " + quote(t));
    const std::size_t line = cur.line();
    expect("normal");
    for (int c = 0; c < 3; ++c) number();  // unused: the corner order defines the orientation
    expect("outer");
    expect("loop");
    corners.clear();
    for (std::string_view w = next(); !iequals(w, "endloop"); w = next()) {
      if (!iequals(w, "vertex")) cur.fail("expected 'vertex' or 'endloop', found " + quote(w));
      const double x = number(), y = number(), z = number();
      corners.push_back(merger.index_of(x, y, z));
    }
    expect("endfacet");
    mesh.add_polygon(corners.data(), corners.size(), {facets++, line});
  }
  if (facets == 0) fail(path, "no faces (no facets)");
  return mesh.finish();
}

bool starts_with_solid(std::string_view data) {
  const std::size_t start = data.find_first_not_of(" \t\r\n");
  if (start == std::string_view::npos) return false;
  const std::string_view rest = data.substr(start);
  return rest.size() >= 5 && iequals(rest.substr(0, 5), "solid") &&
         (rest.size() == 5 || std::strchr(" \t\r\n", rest[5]) != nullptr);
}

}  // namespace

TriMesh read_stl(const std::string& path, std::string_view data) {
  // Binary files may start with "solid" too; ascii ones never hold NUL bytes
  // and a binary file's size is fixed by its triangle count.
  const bool ascii = starts_with_solid(data) && data.find('\0') == std::string_view::npos;
  if (data.size() >= 84) {
    long long triangles = 0;
    ByteCursor(data.substr(80, 4), false).read(Scalar::U32, triangles);
    const auto n = static_cast<std::uint64_t>(triangles);
    if (data.size() == 84 + 50 * n || !ascii) return read_binary_stl(path, data, n);
  }
  if (ascii) return read_ascii_stl(path, data);
  fail(path, "not an STL file (" + std::to_string(data.size()) +
                 " bytes: too short for binary STL and no ascii 'solid' header)");
}

}  // namespace isc::mesh_io_detail
