#include "isc/classify/template_bank.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <type_traits>
#include <vector>

#include "isc/classify/detail/bank_binary.h"
#include "isc/core/atomic_file.h"
#include "isc/core/detail/hash.h"
#include "isc/core/detail/opencv_error.h"
#include "isc/core/exceptions.h"
#include "isc/descriptor/descriptor_io.h"
#include "isc/io/storage.h"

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
  // Only when present, so that banks without them keep their checksum.
  if (bank.has_global()) {
    h.add("global");
    for (const auto& t : bank.point_sets) {
      h.add(t.global.shape_dna.data(), sizeof(float) * t.global.shape_dna.size());
      h.add("|");
      h.add(t.global.harmonics.data(), sizeof(float) * t.global.harmonics.size());
    }
    for (const auto& s : bank.scales) h.add(s.data(), sizeof(double) * s.size());
    h.add(&bank.unknown_above, sizeof(bank.unknown_above));
  }
  if (bank.settings.points > 0) {
    h.add("points " + std::to_string(bank.settings.points));
    add(bank.point_sets);
  }
  return h.hex();
}

/// A point set's global descriptor: nodes "shape_dna" and "harmonics" (number
/// sequences, both or neither); finite values, at most 10 000 in each.
GlobalDescriptor read_global(const cv::FileNode& node, const std::string& path) {
  const char* names[] = {"shape_dna", "harmonics"};
  GlobalDescriptor g;
  std::vector<float>* lists[] = {&g.shape_dna, &g.harmonics};
  int present = 0;
  for (const char* name : names) present += !node[name].empty();
  if (present == 0) return g;
  for (int k = 0; k < 2; ++k) {
    const cv::FileNode list = node[names[k]];
    if (!list.isSeq() || list.size() == 0 || list.size() > 10000)
      throw IoError(path + ": a point set's 'shape_dna' and 'harmonics' must both be non-empty lists");
    for (const auto& v : list) {
      if (!v.isReal() && !v.isInt()) throw IoError(path + ": a point set's '" + names[k] + "' holds a non-number");
      const auto x = static_cast<float>(static_cast<double>(v));
      if (!std::isfinite(x)) throw IoError(path + ": a point set's '" + names[k] + "' holds a non-finite value");
      lists[k]->push_back(x);
    }
  }
  return g;
}

/// Every member has a global descriptor, all with shell harmonics of one length.
bool all_have_global(const std::vector<LabelledDescriptor>& members) {
  for (const auto& m : members)
    if (!m.global.complete() || m.global.harmonics.size() != members.front().global.harmonics.size()) return false;
  return true;
}

}  // namespace

int default_bank_points(const DescriptorOptions& options) {
  return std::max(0, std::min(BankSettings{}.points, options.samples));
}

BankSettings with_default_points(BankSettings settings, bool points_given, const DescriptorOptions& options) {
  if (!points_given) settings.points = default_bank_points(options);
  return settings;
}

// BankSettings' defaults (mode all, z-scored columns) come from
// leave-one-out runs on the shared SHREC 2007 set (docs/RESULTS.md): every
// exemplar and z-scored columns gave the lowest error; with z-scored columns
// the six metrics rank templates alike.
TemplateBank build_bank(const std::vector<std::string>& classes, const std::vector<LabelledDescriptor>& members,
                        const DescriptorOptions& options, std::size_t vertices, const BankSettings& settings,
                        int threads) {
  if (members.empty()) throw InvalidInput("bank: no members");
  if (classes.empty()) throw InvalidInput("bank: no classes");
  if (settings.points < 0) throw InvalidInput("bank: points must be 0 or positive");
  const cv::Size shape = members.front().matrix.size();
  std::vector<std::vector<cv::Mat>> by_class(classes.size());
  std::vector<std::vector<std::string>> sources(classes.size());
  const bool with_global = settings.points > 0 && all_have_global(members);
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
      bank.point_sets.push_back({m.label, m.points.clone(), m.source, with_global ? m.global : GlobalDescriptor{}});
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
  if (with_global) {
    BankFusion fusion = bank_fusion(bank.point_sets, threads);
    bank.scales = std::move(fusion.scales);
    bank.unknown_above = fusion.unknown_above;
  }
  return bank;
}

BankFusion bank_fusion(const std::vector<Template>& point_sets, int threads) {
  std::vector<cv::Mat> points;
  std::vector<GlobalDescriptor> globals;
  for (const auto& t : point_sets) {
    points.push_back(t.matrix);
    globals.push_back(t.global);
  }
  const FusedSet set = fused_set(points, globals, threads);
  BankFusion fusion;
  fusion.scales = set.scales;
  if (point_sets.size() < 2) return fusion;
  std::vector<double> nearest_of(point_sets.size());
  for (std::size_t i = 0; i < point_sets.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < point_sets.size(); ++j) {
      if (j == i) continue;
      nearest = std::min(nearest, set.fused(i, j));
    }
    nearest_of[i] = nearest;
  }
  std::sort(nearest_of.begin(), nearest_of.end());
  const auto rank = static_cast<std::size_t>(std::ceil(kUnknownQuantile * static_cast<double>(nearest_of.size())));
  fusion.unknown_above = nearest_of[std::clamp<std::size_t>(rank, 1, nearest_of.size()) - 1];
  return fusion;
}

namespace detail {

void write_bank_header(cv::FileStorage& fs, const TemplateBank& bank) {
  fs << "vertices" << static_cast<int>(bank.vertices);
  write_descriptor_options(fs, bank.options);
  for_each_bank_parameter([&](const auto& p) {
    if (p.applies == nullptr) fs << p.key << parameter_text(value_of(bank.settings, p));
  });
  fs << "classes" << bank.classes;
}

void write_bank_settings(cv::FileStorage& fs, const BankSettings& settings) {
  for_each_bank_parameter([&](const auto& p) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value_of(settings, p))>, int>)
      if (p.applies != nullptr && p.applies(settings)) fs << p.key << value_of(settings, p);
  });
}

void read_bank_settings(const cv::FileNode& root, const std::string& path, BankSettings& settings) {
  for_each_bank_parameter([&](const auto& p) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value_of(settings, p))>, int>) {
      const cv::FileNode node = root[p.key];
      if (p.applies == nullptr || node.empty()) return;
      if (!node.isInt() || static_cast<int>(node) <= 0) throw IoError(path + ": bad '" + p.key + "'");
      value_of(settings, p) = static_cast<int>(node);
    }
  });
}

void read_bank_header(const cv::FileNode& root, const std::string& path, TemplateBank& bank) {
  const cv::FileNode vertices = root["vertices"];
  if (!vertices.isInt() || static_cast<int>(vertices) < 0) throw IoError(path + ": bad or missing 'vertices'");
  bank.vertices = static_cast<std::size_t>(static_cast<int>(vertices));
  bank.options = read_descriptor_options(root, path);
  const cv::FileNode mode = root["mode"], normalization = root["normalization"];
  if (!mode.isString() || !normalization.isString()) throw IoError(path + ": missing 'mode' or 'normalization'");
  bank.settings.mode = from_string<BankMode>(mode.string());
  bank.settings.normalization = from_string<ColumnNormalization>(normalization.string());
  bank.settings.points = 0;  // unless the file says otherwise (read_bank_settings)
  const cv::FileNode classes = root["classes"];
  if (!classes.isSeq() || classes.size() == 0) throw IoError(path + ": the bank lists no classes");
  for (const auto& c : classes) {
    if (!c.isString() || c.string().empty()) throw IoError(path + ": a class name is not a string");
    bank.classes.push_back(c.string());
  }
}

}  // namespace detail

namespace {

/// Why a bank of an older format is refused: formats 1 and b1 held D2
/// histograms where shell harmonics are now, 2 and b2 a fused distance
/// over the templates where it is now over the point sets.
constexpr char kOlderBank[] =
    "a bank of an older isc format, whose fused distance this isc does not compute: rebuild it with isc build-bank";
constexpr const char* kOlderYamlFormats[] = {"isc-bank-1", "isc-bank-2"};

void write_yaml_bank(const std::string& path, const TemplateBank& bank) {
  write_storage(path, "bank", [&](cv::FileStorage& fs) {
    fs << "format"
       << "isc-bank-3";
    detail::write_bank_header(fs, bank);
    auto write_list = [&fs](const std::string& name, const std::vector<Template>& list) {
      fs << name << "[";
      for (const auto& t : list) {
        fs << "{";
        fs << "class" << t.label;
        fs << "source" << t.source;
        fs << "matrix" << t.matrix;
        if (!t.global.empty()) fs << "shape_dna" << t.global.shape_dna << "harmonics" << t.global.harmonics;
        fs << "}";
      }
      fs << "]";
    };
    write_list("templates", bank.templates);
    if (bank.settings.points > 0) {
      detail::write_bank_settings(fs, bank.settings);
      write_list("point_sets", bank.point_sets);
    }
    if (bank.has_global()) {
      cv::Mat scales(static_cast<int>(bank.scales.size()), kFusedChannels, CV_64FC1);
      for (std::size_t t = 0; t < bank.scales.size(); ++t)
        for (int c = 0; c < kFusedChannels; ++c)
          scales.at<double>(static_cast<int>(t), c) = bank.scales[t][static_cast<std::size_t>(c)];
      fs << "scales" << scales;
      fs << "unknown_above" << bank.unknown_above;
    }
    fs << "checksum" << bank_checksum(bank);
  });
}

/// Reads a YAML bank: its nodes, then its checksum once check_bank has
/// passed. Returns the bank and the stored checksum. `text`: the inflated
/// text of a gzip file named otherwise (inflate_gzip_file), or null to
/// read the file as FileStorage does.
std::pair<TemplateBank, std::string> read_yaml_bank(const std::string& path, const std::string* text) {
  const auto check = [&](const std::string& prefix) {
    if (text != nullptr)
      check_storage_text(*text, path, prefix, "an isc template bank");
    else
      check_storage(path, prefix, "an isc template bank");
  };
  try {
    check("%YAML:1.0\n---\nformat: isc-bank-3\n");
  } catch (const IoError&) {
    for (const char* format : kOlderYamlFormats) {
      bool older = true;
      try {
        check(std::string("%YAML:1.0\n---\nformat: ") + format + "\n");
      } catch (const IoError&) {
        older = false;
      }
      if (older) throw IoError(path + ": " + kOlderBank);
    }
    throw;
  }
  TemplateBank bank;
  std::string checksum;
  detail::with_storage_errors(path, "bank file", [&] {
    read_storage(path, "bank file", text, [&](cv::FileStorage& fs) {
      const cv::FileNode format = fs["format"];
      if (!format.isString() || format.string() != "isc-bank-3") throw IoError(path + ": not an isc template bank");
      detail::read_bank_header(fs.root(), path, bank);
      auto read_list = [&](const cv::FileNode& list, std::vector<Template>& into) {
        for (const auto& node : list) {
          Template t;
          const cv::FileNode label = node["class"], source = node["source"];
          if (!label.isInt() || !source.isString()) throw IoError(path + ": a template lacks 'class' or 'source'");
          t.label = static_cast<int>(label);
          t.source = source.string();
          t.matrix = read_matrix(node["matrix"], path, "a template's matrix");
          t.global = read_global(node, path);
          into.push_back(std::move(t));
        }
      };
      const cv::FileNode templates = fs["templates"];
      if (!templates.isSeq() || templates.size() == 0) throw IoError(path + ": the bank holds no templates");
      read_list(templates, bank.templates);
      detail::read_bank_settings(fs.root(), path, bank.settings);
      if (bank.settings.points > 0) {
        const cv::FileNode sets = fs["point_sets"];
        if (!sets.isSeq() || sets.size() == 0) throw IoError(path + ": 'points' without 'point_sets'");
        read_list(sets, bank.point_sets);
      }
      if (const cv::FileNode scales = fs["scales"]; !scales.empty()) {
        const cv::Mat m = read_matrix(scales, path, "'scales'");
        if (m.type() != CV_64FC1 || m.cols != kFusedChannels || m.rows != static_cast<int>(bank.point_sets.size()))
          throw IoError(path + ": 'scales' is not a " + std::to_string(bank.point_sets.size()) + " x " +
                        std::to_string(kFusedChannels) + " matrix of doubles");
        for (int t = 0; t < m.rows; ++t) {
          ChannelDistances row{};
          for (int c = 0; c < kFusedChannels; ++c) {
            row[static_cast<std::size_t>(c)] = m.at<double>(t, c);
            if (!std::isfinite(row[static_cast<std::size_t>(c)]) || row[static_cast<std::size_t>(c)] < 0)
              throw IoError(path + ": 'scales' holds a negative or non-finite value");
          }
          bank.scales.push_back(row);
        }
        const cv::FileNode above = fs["unknown_above"];
        if (!above.isReal() || !(static_cast<double>(above) >= 0.0))
          throw IoError(path + ": 'scales' without a non-negative 'unknown_above'");
        bank.unknown_above = static_cast<double>(above);
      }
      const cv::FileNode sum = fs["checksum"];
      if (!sum.isString()) throw IoError(path + ": missing 'checksum' (truncated?)");
      checksum = sum.string();
    });
  });
  return {std::move(bank), checksum};
}

/// What either reader leaves to check: what the options imply for the rest
/// of the file, so that a forged bank is refused here, naming it, instead
/// of failing on the query.
void check_bank(const std::string& path, const TemplateBank& bank) {
  std::set<std::string> names(bank.classes.begin(), bank.classes.end());
  if (names.size() != bank.classes.size()) throw IoError(path + ": a class is listed twice");
  const DescriptorOptions& o = bank.options;
  check_vertices(path, bank.vertices, o);
  if (bank.settings.points > o.samples)
    throw IoError(path + ": 'points' is " + std::to_string(bank.settings.points) + ", more than the " +
                  std::to_string(o.samples) + " samples");
  const std::string shape = std::to_string(o.rows()) + " x " + std::to_string(o.columns());
  for (const auto& t : bank.templates)
    if (!t.global.empty()) throw IoError(path + ": a template holds a global descriptor (only point sets do)");
  for (const auto& t : bank.point_sets)
    if (bank.has_global() != t.global.complete() || (!bank.has_global() && !t.global.empty()) ||
        (bank.has_global() && t.global.harmonics.size() != bank.point_sets.front().global.harmonics.size()))
      throw IoError(path +
                    ": global descriptors and 'scales' must be given for every point set or none, shell harmonics "
                    "of one length");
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
}

}  // namespace

BankFormat bank_format_for(const std::string& path) {
  for (const char* end : {".yml", ".yml.gz", ".yaml", ".yaml.gz"}) {
    const std::string e = end;
    if (path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) return BankFormat::Yaml;
  }
  return BankFormat::Binary;
}

void write_bank(const std::string& path, const TemplateBank& bank) { write_bank(path, bank, bank_format_for(path)); }

void write_bank(const std::string& path, const TemplateBank& bank, BankFormat format) {
  if (format == BankFormat::Yaml) return write_yaml_bank(path, bank);
  const std::string bytes = detail::encode_binary_bank(bank);
  write_atomically(
      path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }, true);
}

namespace {

TemplateBank read_bank_file(const std::string& path) {
  // Only regular files: opening a named pipe nobody writes to would hang.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw IoError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open bank file");
  char magic[detail::kBinaryBankMagicSize] = {};
  in.read(magic, sizeof magic);
  for (const char* old : detail::kOldBinaryBankMagics)
    if (in.gcount() == static_cast<std::streamsize>(sizeof magic) && std::memcmp(magic, old, sizeof magic) == 0)
      throw IoError(path + ": " + kOlderBank);
  if (in.gcount() != static_cast<std::streamsize>(sizeof magic) ||
      std::memcmp(magic, detail::kBinaryBankMagic, sizeof magic) != 0) {
    // Told by content too: a gzip stream (1f 8b) under a name without ".gz".
    const bool gzip = in.gcount() >= 2 && static_cast<unsigned char>(magic[0]) == 0x1f &&
                      static_cast<unsigned char>(magic[1]) == 0x8b && !gz_name(path);
    const std::string text = gzip ? inflate_gzip_file(path) : std::string();
    auto [bank, checksum] = read_yaml_bank(path, gzip ? &text : nullptr);
    check_bank(path, bank);
    if (checksum != bank_checksum(bank)) throw IoError(path + ": checksum mismatch (the file was modified or damaged)");
    return std::move(bank);
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxStorageBytes)
    throw IoError(path + ": holds more than the " + std::to_string(kMaxStorageBytes) + " bytes an isc file may hold");
  std::string bytes(magic, sizeof magic);
  bytes.resize(static_cast<std::size_t>(size));
  if (!in.read(bytes.data() + sizeof magic, static_cast<std::streamsize>(size - sizeof magic)) ||
      in.peek() != std::ifstream::traits_type::eof())
    throw IoError(path + ": changed while it was read");
  TemplateBank bank = detail::decode_binary_bank(bytes, path);
  check_bank(path, bank);
  return bank;
}

}  // namespace

TemplateBank read_bank(const std::string& path) {
  // Named here: "isc: out of memory" alone says neither which input nor
  // what of the run was too large. A bank's sizes are bounded by the file
  // (the readers allocate as the data arrives), so this is a bank that is
  // that large, or a memory limit that small.
  try {
    return read_bank_file(path);
  } catch (const std::bad_alloc&) {
    throw Error(path + ": out of memory reading the bank");
  } catch (const cv::Exception& e) {
    if (e.code != cv::Error::StsNoMem) throw;
    throw Error(path + ": out of memory reading the bank");
  }
}

}  // namespace isc
