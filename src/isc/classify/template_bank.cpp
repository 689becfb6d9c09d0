#include "isc/classify/template_bank.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include "isc/core/atomic_file.h"
#include "isc/core/detail/hash.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"

namespace isc {

namespace {

/// Index (into `members`) of the medoid: smallest sum of Frobenius
/// distances to the others; ties to the first.
std::size_t medoid(const std::vector<const cv::Mat*>& members) {
  const std::size_t n = members.size();
  std::vector<double> sum(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = cv::norm(*members[i], *members[j], cv::NORM_L2);
      sum[i] += d;
      sum[j] += d;
    }
  std::size_t best = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (sum[i] < sum[best]) best = i;
  return best;
}

/// Checksum over what classification depends on: classes and templates.
std::string bank_checksum(const TemplateBank& bank) {
  Fnv1a64 h;
  h.add(to_string(bank.options));
  h.add(std::to_string(bank.vertices));
  h.add(to_string(bank.settings.mode));
  h.add(to_string(bank.settings.normalization));
  for (const auto& c : bank.classes) h.add(c);
  auto add = [&h](const std::vector<Template>& list) {
    for (const auto& t : list) {
      h.add(std::to_string(t.label));
      h.add(t.source);
      h.add(std::to_string(t.matrix.rows) + "x" + std::to_string(t.matrix.cols));
      for (int r = 0; r < t.matrix.rows; ++r)
        h.add(t.matrix.ptr<float>(r), sizeof(float) * static_cast<std::size_t>(t.matrix.cols));
    }
  };
  add(bank.templates);
  // Only when present, so that banks without point sets keep their checksum.
  if (bank.settings.points > 0) {
    h.add("points " + std::to_string(bank.settings.points));
    add(bank.point_sets);
  }
  return h.hex();
}

}  // namespace

// BankSettings' defaults (mode all, z-scored columns) come from
// leave-one-out runs on the shared SHREC 2007 set (docs/RESULTS.md): every
// exemplar and z-scored columns gave the lowest error; with z-scored columns
// the six metrics rank templates alike.
TemplateBank build_bank(const std::vector<std::string>& classes, const std::vector<LabelledDescriptor>& members,
                        const DescriptorOptions& options, std::size_t vertices, const BankSettings& settings) {
  if (members.empty()) throw InvalidInput("bank: no members");
  if (classes.empty()) throw InvalidInput("bank: no classes");
  if (settings.points < 0) throw InvalidInput("bank: points must be 0 or positive");
  const cv::Size shape = members.front().matrix.size();
  std::vector<std::vector<cv::Mat>> by_class(classes.size());
  std::vector<std::vector<std::string>> sources(classes.size());
  for (const auto& m : members) {
    if (m.label < 0 || m.label >= static_cast<int>(classes.size()))
      throw InvalidInput("bank: label out of range for " + m.source);
    if (m.matrix.type() != CV_32FC1 || m.matrix.size() != shape)
      throw InvalidInput("bank: " + m.source + " has a descriptor of another shape or type");
    by_class[static_cast<std::size_t>(m.label)].push_back(normalize_columns(m.matrix, settings.normalization));
    sources[static_cast<std::size_t>(m.label)].push_back(m.source);
  }
  TemplateBank bank;
  if (settings.points > 0) {
    const int width = members.front().points.cols;
    for (const auto& m : members) {
      if (m.points.type() != CV_32FC1 || m.points.rows != settings.points || m.points.cols != width || width == 0)
        throw InvalidInput("bank: " + m.source + " lacks " + std::to_string(settings.points) +
                           " per-point rows of the others' width");
      bank.point_sets.push_back({m.label, m.points.clone(), m.source});
    }
  }
  bank.options = options;
  bank.vertices = vertices;
  bank.settings = settings;
  bank.classes = classes;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const auto& group = by_class[c];
    if (group.empty()) continue;
    const int label = static_cast<int>(c);
    switch (settings.mode) {
      case BankMode::All:
        for (std::size_t i = 0; i < group.size(); ++i) bank.templates.push_back({label, group[i], sources[c][i]});
        break;
      case BankMode::Exemplar: {
        std::vector<const cv::Mat*> pointers;
        for (const auto& g : group) pointers.push_back(&g);
        const std::size_t m = medoid(pointers);
        bank.templates.push_back({label, group[m], sources[c][m]});
        break;
      }
      case BankMode::Mean: {
        cv::Mat sum = cv::Mat::zeros(shape, CV_64FC1), term;
        for (const auto& g : group) {
          g.convertTo(term, CV_64FC1);
          sum += term;
        }
        cv::Mat mean;
        sum.convertTo(mean, CV_32FC1, 1.0 / static_cast<double>(group.size()));
        bank.templates.push_back({label, mean, "mean of " + std::to_string(group.size()) + " meshes"});
        break;
      }
    }
  }
  return bank;
}

void write_bank(const std::string& path, const TemplateBank& bank) {
  write_storage(path, "bank", [&](cv::FileStorage& fs) {
    fs << "format"
       << "isc-bank-1";
    fs << "vertices" << static_cast<int>(bank.vertices);
    write_descriptor_options(fs, bank.options);
    fs << "mode" << to_string(bank.settings.mode);
    fs << "normalization" << to_string(bank.settings.normalization);
    fs << "classes" << bank.classes;
    auto write_list = [&fs](const std::string& name, const std::vector<Template>& list) {
      fs << name << "[";
      for (const auto& t : list) {
        fs << "{";
        fs << "class" << t.label;
        fs << "source" << t.source;
        fs << "matrix" << t.matrix;
        fs << "}";
      }
      fs << "]";
    };
    write_list("templates", bank.templates);
    if (bank.settings.points > 0) {
      fs << "points" << bank.settings.points;
      write_list("point_sets", bank.point_sets);
    }
    fs << "checksum" << bank_checksum(bank);
  });
}

TemplateBank read_bank(const std::string& path) {
  // Only regular files: opening a named pipe nobody writes to would hang.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw IoError(path + ": not a regular file");
  if (!std::ifstream(path)) throw IoError(path + ": cannot open bank file");
  check_storage(path, "%YAML:1.0\n---\nformat: isc-bank-1\n", "an isc template bank");
  TemplateBank bank;
  std::string checksum;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw IoError(path + ": cannot open bank file");
    const cv::FileNode format = fs["format"];
    if (!format.isString() || format.string() != "isc-bank-1") throw IoError(path + ": not an isc template bank");
    const cv::FileNode vertices = fs["vertices"];
    if (!vertices.isInt() || static_cast<int>(vertices) < 0) throw IoError(path + ": bad or missing 'vertices'");
    bank.vertices = static_cast<std::size_t>(static_cast<int>(vertices));
    bank.options = read_descriptor_options(fs.root(), path);
    const cv::FileNode mode = fs["mode"], normalization = fs["normalization"];
    if (!mode.isString() || !normalization.isString()) throw IoError(path + ": missing 'mode' or 'normalization'");
    bank.settings.mode = from_string<BankMode>(mode.string());
    bank.settings.normalization = from_string<ColumnNormalization>(normalization.string());
    const cv::FileNode classes = fs["classes"];
    if (!classes.isSeq() || classes.size() == 0) throw IoError(path + ": the bank lists no classes");
    for (const auto& c : classes) {
      if (!c.isString() || c.string().empty()) throw IoError(path + ": a class name is not a string");
      bank.classes.push_back(c.string());
    }
    auto read_list = [&](const cv::FileNode& list, std::vector<Template>& into) {
      for (const auto& node : list) {
        Template t;
        const cv::FileNode label = node["class"], source = node["source"];
        if (!label.isInt() || !source.isString()) throw IoError(path + ": a template lacks 'class' or 'source'");
        t.label = static_cast<int>(label);
        t.source = source.string();
        t.matrix = read_matrix(node["matrix"], path, "a template's matrix");
        into.push_back(std::move(t));
      }
    };
    const cv::FileNode templates = fs["templates"];
    if (!templates.isSeq() || templates.size() == 0) throw IoError(path + ": the bank holds no templates");
    read_list(templates, bank.templates);
    if (const cv::FileNode points = fs["points"]; !points.empty()) {
      if (!points.isInt() || static_cast<int>(points) <= 0) throw IoError(path + ": bad 'points'");
      bank.settings.points = static_cast<int>(points);
      const cv::FileNode sets = fs["point_sets"];
      if (!sets.isSeq() || sets.size() == 0) throw IoError(path + ": 'points' without 'point_sets'");
      read_list(sets, bank.point_sets);
    }
    const cv::FileNode sum = fs["checksum"];
    if (!sum.isString()) throw IoError(path + ": missing 'checksum' (truncated?)");
    checksum = sum.string();
  } catch (const cv::Exception& e) {
    throw IoError(path + ": malformed bank file (" + detail::opencv_error_text(e) + ")");
  } catch (const InvalidInput& e) {
    throw IoError(path + ": malformed bank file (" + e.what() + ")");
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // OpenCV's parser lets some standard exceptions out on malformed text
    // (found by fuzzing: std::length_error from a mangled key).
    throw IoError(path + ": malformed bank file (" + e.what() + ")");
  }
  std::set<std::string> names(bank.classes.begin(), bank.classes.end());
  if (names.size() != bank.classes.size()) throw IoError(path + ": a class is listed twice");
  // The options were validated as the command line validates them; what
  // remains is what they imply for the rest of the file, so that a forged
  // bank is refused here, naming it, instead of failing on the query.
  const DescriptorOptions& o = bank.options;
  check_vertices(path, bank.vertices, o);
  if (bank.settings.points > o.samples)
    throw IoError(path + ": 'points' is " + std::to_string(bank.settings.points) + ", more than the " +
                  std::to_string(o.samples) + " samples");
  const std::string shape = std::to_string(o.rows()) + " x " + std::to_string(o.columns());
  for (const auto& t : bank.templates) {
    if (t.label < 0 || t.label >= static_cast<int>(bank.classes.size()))
      throw IoError(path + ": a template's class is out of range");
    if (t.matrix.empty() || t.matrix.type() != CV_32FC1 || t.matrix.rows != o.rows() || t.matrix.cols != o.columns())
      throw IoError(path + ": a template is " + std::to_string(t.matrix.rows) + " x " + std::to_string(t.matrix.cols) +
                    " or not float; the bank's options make " + shape);
    if (!cv::checkRange(t.matrix)) throw IoError(path + ": a template holds a non-finite value");
  }
  for (const auto& t : bank.point_sets) {
    if (t.label < 0 || t.label >= static_cast<int>(bank.classes.size()))
      throw IoError(path + ": a point set's class is out of range");
    if (t.matrix.empty() || t.matrix.type() != CV_32FC1 || t.matrix.rows != bank.settings.points ||
        t.matrix.cols != o.columns())
      throw IoError(path + ": a point set is " + std::to_string(t.matrix.rows) + " x " + std::to_string(t.matrix.cols) +
                    " or not float; 'points' and the options make " + std::to_string(bank.settings.points) + " x " +
                    std::to_string(o.columns()));
    if (!cv::checkRange(t.matrix)) throw IoError(path + ": a point set holds a non-finite value");
  }
  if (checksum != bank_checksum(bank)) throw IoError(path + ": checksum mismatch (the file was modified or damaged)");
  return bank;
}

}  // namespace isc
