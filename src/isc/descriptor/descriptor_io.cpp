#include "isc/descriptor/descriptor_io.h"

#include <type_traits>
#include <vector>

#include "isc/core/detail/hash.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"
#include "isc/io/storage.h"
#include "isc/mesh/resample.h"

namespace isc {

namespace {

template <typename T>
T read_node(const cv::FileNode& node, const std::string& path, const char* name) {
  if (node.empty() || node.isNone()) throw IoError(path + ": missing entry '" + std::string(name) + "'");
  T value{};
  node >> value;
  return value;
}

std::vector<double> read_doubles(const cv::FileNode& node, const std::string& path, const char* name) {
  if (!node.isSeq()) throw IoError(path + ": missing list '" + std::string(name) + "'");
  std::vector<double> values;
  for (const auto& item : node) {
    if (!item.isReal() && !item.isInt()) throw IoError(path + ": '" + name + "' holds a non-number");
    values.push_back(static_cast<double>(item));
  }
  return values;
}

/// Checksum of what a descriptor file carries besides its parameters.
std::string descriptor_checksum(const DescriptorRecord& r) {
  Fnv1a64 h;
  h.add(to_string(r.options));
  h.add(std::to_string(r.vertices));
  h.add(r.source);
  const auto& samples = r.descriptor.samples;
  h.add(samples.data(), samples.size() * sizeof(int));
  const cv::Mat& m = r.descriptor.matrix;
  h.add(std::to_string(m.rows) + "x" + std::to_string(m.cols) + ":" + std::to_string(m.type()));
  if (m.type() == CV_32FC1)
    for (int row = 0; row < m.rows; ++row) h.add(m.ptr<float>(row), sizeof(float) * static_cast<std::size_t>(m.cols));
  return h.hex();
}

}  // namespace

void check_vertices(const std::string& path, std::size_t vertices, const DescriptorOptions& options) {
  if (vertices != 0 && (vertices < 4 || vertices > kMaxResampleVertices))
    throw IoError(path + ": 'vertices' is " + std::to_string(vertices) + ", not 0 or between 4 and " +
                  std::to_string(kMaxResampleVertices));
  if (vertices != 0 && static_cast<std::size_t>(options.samples) > vertices)
    throw IoError(path + ": " + std::to_string(options.samples) + " samples on meshes of " + std::to_string(vertices) +
                  " vertices");
}

namespace {

// A parameter's nodes (DescriptorParameter::key): numbers as numbers, a flag
// as 0 or 1, an enum by its name, the HKS times as preset, count and list,
// the signatures as their names joined by '+'.
void write_value(cv::FileStorage& fs, const std::string& key, int value) { fs << key << value; }
void write_value(cv::FileStorage& fs, const std::string& key, bool value) { fs << key << static_cast<int>(value); }
void write_value(cv::FileStorage& fs, const std::string& key, const std::vector<double>& values) {
  fs << key << values;
}
void write_value(cv::FileStorage& fs, const std::string& key, const HksOptions& hks) {
  fs << key + "_preset" << to_string(hks.preset);
  fs << key + "_count" << hks.count;
  fs << key + "_times" << hks.times;
}
void write_value(cv::FileStorage& fs, const std::string& key, const std::vector<SignatureKind>& kinds) {
  fs << key << parameter_text(kinds);
}
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
void write_value(cv::FileStorage& fs, const std::string& key, E value) {
  fs << key << to_string(value);
}

void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, int& value) {
  value = read_node<int>(root[key], path, key.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, bool& value) {
  value = read_node<int>(root[key], path, key.c_str()) != 0;
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path,
                std::vector<double>& values) {
  values = read_doubles(root[key], path, key.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, HksOptions& hks) {
  const std::string preset = key + "_preset", count = key + "_count", times = key + "_times";
  hks.preset = from_string<HksPreset>(read_node<std::string>(root[preset], path, preset.c_str()));
  hks.count = read_node<int>(root[count], path, count.c_str());
  if (hks.preset == HksPreset::Explicit) hks.times = read_doubles(root[times], path, times.c_str());
}
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path,
                std::vector<SignatureKind>& kinds) {
  kinds = signatures_from_string(read_node<std::string>(root[key], path, key.c_str()));
}
template <typename E, typename = std::enable_if_t<has_enum_table<E>>>
void read_value(const cv::FileNode& root, const std::string& key, const std::string& path, E& value) {
  value = from_string<E>(read_node<std::string>(root[key], path, key.c_str()));
}

}  // namespace

void write_descriptor_options(cv::FileStorage& fs, const DescriptorOptions& o) {
  for_each_parameter([&](const auto& p) {
    if (!p.optional_node || p.applies == nullptr || p.applies(o)) write_value(fs, p.key, o.*p.member);
  });
}

DescriptorOptions read_descriptor_options(const cv::FileNode& root, const std::string& path) {
  DescriptorOptions o;
  try {
    for_each_parameter([&](const auto& p) {
      const cv::FileNode node = root[p.key];
      if (!p.optional_node || !(node.empty() || node.isNone())) read_value(root, p.key, path, o.*p.member);
    });
    o.validate();
  } catch (const InvalidInput& e) {
    throw IoError(path + ": malformed parameters (" + e.what() + ")");
  }
  return o;
}

void write_descriptor(const std::string& path, const DescriptorRecord& record) {
  write_storage(path, "descriptor", [&](cv::FileStorage& fs) {
    fs << "format"
       << "isc-descriptor-1";
    fs << "source" << record.source;
    fs << "vertices" << static_cast<int>(record.vertices);
    write_descriptor_options(fs, record.options);
    fs << "samples" << record.descriptor.samples;
    fs << "descriptor" << record.descriptor.matrix;
    fs << "checksum" << descriptor_checksum(record);
  });
}

DescriptorRecord read_descriptor(const std::string& path) {
  DescriptorRecord r;
  std::string checksum;
  check_readable(path, "descriptor file");  // first: OpenCV logs its own line for a file it cannot open
  check_storage(path, "%YAML:1.0\n---\nformat: isc-descriptor-1\n", "an isc descriptor file");
  detail::with_storage_errors(path, "descriptor file", [&] {
    read_storage(path, "descriptor file", nullptr, [&](cv::FileStorage& fs) {
      if (read_node<std::string>(fs["format"], path, "format") != "isc-descriptor-1")
        throw IoError(path + ": not an isc descriptor file");
      r.source = read_node<std::string>(fs["source"], path, "source");
      r.vertices = static_cast<std::size_t>(read_node<int>(fs["vertices"], path, "vertices"));
      r.options = read_descriptor_options(fs.root(), path);
      fs["samples"] >> r.descriptor.samples;
      r.descriptor.matrix = read_matrix(fs["descriptor"], path, "descriptor matrix");
      const cv::FileNode sum = fs["checksum"];
      if (!sum.isString()) throw IoError(path + ": missing 'checksum' (truncated or an old format)");
      checksum = sum.string();
    });
  });
  check_vertices(path, r.vertices, r.options);
  const cv::Mat& m = r.descriptor.matrix;
  if (m.empty() || m.type() != CV_32FC1 || m.rows != r.options.rows() || m.cols != r.options.columns())
    throw IoError(path + ": descriptor matrix is missing, not float or not the " + std::to_string(r.options.rows()) +
                  " x " + std::to_string(r.options.columns()) + " its options make");
  if (!cv::checkRange(m)) throw IoError(path + ": descriptor matrix holds a non-finite value");
  if (r.descriptor.samples.size() != static_cast<std::size_t>(r.options.samples))
    throw IoError(path + ": descriptor file has " + std::to_string(r.descriptor.samples.size()) +
                  " sample vertices for " + std::to_string(r.options.samples) + " samples");
  if (checksum != descriptor_checksum(r))
    throw IoError(path + ": checksum mismatch (the file was modified or damaged)");
  return r;
}

}  // namespace isc
