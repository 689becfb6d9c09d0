#include "isc/descriptor_io.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "isc/atomic_file.h"
#include "isc/exceptions.h"

namespace isc {

namespace {

template <typename T>
T read_node(const cv::FileNode& node, const std::string& path, const char* name) {
  if (node.empty() || node.isNone()) throw IoError(path + ": descriptor file has no '" + name + "'");
  T value{};
  node >> value;
  return value;
}

std::vector<double> read_doubles(const cv::FileNode& node, const std::string& path, const char* name) {
  if (!node.isSeq()) throw IoError(path + ": descriptor file has no list '" + name + "'");
  std::vector<double> values;
  for (const auto& item : node) {
    if (!item.isReal() && !item.isInt()) throw IoError(path + ": '" + name + "' holds a non-number");
    values.push_back(static_cast<double>(item));
  }
  return values;
}

}  // namespace

void write_descriptor(const std::string& path, const DescriptorRecord& record) {
  const DescriptorOptions& o = record.options;
  AtomicFile file(path);
  try {
    cv::FileStorage fs(file.temp_path(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw IoError(path + ": cannot create file");
    fs << "format" << "isc-descriptor-1";
    fs << "source" << record.source;
    fs << "vertices" << static_cast<int>(record.vertices);
    fs << "laplacian" << to_string(o.laplacian);
    fs << "eigenpairs" << o.eigenpairs;
    fs << "hks_preset" << to_string(o.hks.preset);
    fs << "hks_count" << o.hks.count;
    fs << "hks_times" << o.hks.times;
    fs << "field" << to_string(o.field);
    fs << "time_index" << o.time_index;
    fs << "geodesic" << to_string(o.geodesic);
    fs << "samples_count" << o.samples;
    fs << "radii" << o.radii;
    fs << "absolute_radii" << static_cast<int>(o.absolute_radii);
    fs << "angular_bins" << o.angular_bins;
    fs << "row_order" << to_string(o.order);
    fs << "samples" << record.descriptor.samples;
    fs << "descriptor" << record.descriptor.matrix;
    fs.release();
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot write descriptor (" + e.msg + ")");
  }
  file.commit();
}

DescriptorRecord read_descriptor(const std::string& path) {
  DescriptorRecord r;
  // Checked first: OpenCV logs its own line on stderr for a file it cannot open.
  if (!std::ifstream(path)) throw IoError(path + ": cannot open descriptor file");
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw IoError(path + ": cannot open descriptor file");
    if (read_node<std::string>(fs["format"], path, "format") != "isc-descriptor-1")
      throw IoError(path + ": not an isc descriptor file");
    r.source = read_node<std::string>(fs["source"], path, "source");
    r.vertices = static_cast<std::size_t>(read_node<int>(fs["vertices"], path, "vertices"));
    DescriptorOptions& o = r.options;
    o.laplacian = laplacian_kind_from_string(read_node<std::string>(fs["laplacian"], path, "laplacian"));
    o.eigenpairs = read_node<int>(fs["eigenpairs"], path, "eigenpairs");
    o.hks.preset = hks_preset_from_string(read_node<std::string>(fs["hks_preset"], path, "hks_preset"));
    o.hks.count = read_node<int>(fs["hks_count"], path, "hks_count");
    if (o.hks.preset == HksPreset::Explicit) o.hks.times = read_doubles(fs["hks_times"], path, "hks_times");
    o.field = field_mode_from_string(read_node<std::string>(fs["field"], path, "field"));
    o.time_index = read_node<int>(fs["time_index"], path, "time_index");
    o.geodesic = geodesic_method_from_string(read_node<std::string>(fs["geodesic"], path, "geodesic"));
    o.samples = read_node<int>(fs["samples_count"], path, "samples_count");
    o.radii = read_doubles(fs["radii"], path, "radii");
    o.absolute_radii = read_node<int>(fs["absolute_radii"], path, "absolute_radii") != 0;
    o.angular_bins = read_node<int>(fs["angular_bins"], path, "angular_bins");
    o.order = row_order_from_string(read_node<std::string>(fs["row_order"], path, "row_order"));
    fs["samples"] >> r.descriptor.samples;
    fs["descriptor"] >> r.descriptor.matrix;
  } catch (const cv::Exception& e) {
    throw IoError(path + ": malformed descriptor file (" + e.msg + ")");
  } catch (const InvalidInput& e) {
    throw IoError(path + ": malformed descriptor file (" + e.what() + ")");
  }
  const cv::Mat& m = r.descriptor.matrix;
  if (m.empty() || m.type() != CV_32FC1 || m.rows != r.options.samples)
    throw IoError(path + ": descriptor matrix is missing or has the wrong shape or type");
  return r;
}

void write_descriptor_png(const std::string& path, const cv::Mat& matrix, int cell_width, int cell_height) {
  if (matrix.empty() || matrix.channels() != 1) throw InvalidInput(path + ": cannot draw an empty descriptor");
  if (cell_width < 1 || cell_height < 1) throw InvalidInput(path + ": cell size must be positive");
  // Each column on its own scale: the |DFT| harmonics are far smaller than
  // the mean (k = 0) columns and would all look alike on one shared scale.
  cv::Mat scaled(matrix.size(), CV_32F), gray, colour, big;
  for (int c = 0; c < matrix.cols; ++c) {
    cv::Mat column = scaled.col(c);
    cv::normalize(matrix.col(c), column, 0.0, 255.0, cv::NORM_MINMAX, CV_32F);
  }
  scaled.convertTo(gray, CV_8U);
  cv::applyColorMap(gray, colour, cv::COLORMAP_JET);
  cv::resize(colour, big, cv::Size(matrix.cols * cell_width, matrix.rows * cell_height), 0, 0, cv::INTER_NEAREST);
  AtomicFile file(path);
  bool ok = false;
  try {
    ok = cv::imwrite(file.temp_path(), big);
  } catch (const cv::Exception& e) {
    throw IoError(path + ": cannot write image (" + e.msg + ")");
  }
  if (!ok) throw IoError(path + ": cannot write image");
  file.commit();
}

}  // namespace isc
