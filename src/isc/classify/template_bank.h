#pragma once
// A bank of class templates for classification by template matching: per
// class one or more descriptor images, with every parameter that produced
// them so that queries are described alike.

#include <array>
#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "isc/classify/fused_distance.h"
#include "isc/classify/matching.h"
#include "isc/core/enum_table.h"
#include "isc/descriptor/descriptor.h"
#include "isc/mesh/intake.h"

namespace isc {

enum class BankMode {
  /// One template per class: its medoid, the member whose descriptor has the
  /// smallest sum of Euclidean (Frobenius) distances to the other members'
  /// (after column normalization; ties: the first in input order). The
  /// report's one exemplar per class, chosen by a rule instead of by hand.
  Exemplar,
  /// One template per class: the element-wise mean of its members'
  /// (normalized) descriptors.
  Mean,
  /// Every member is a template; a class scores as its best-matching member
  /// (nearest exemplar).
  All,
};
template <>
struct EnumTable<BankMode> {
  static constexpr const char* what = "bank mode";
  static constexpr EnumEntry<BankMode> entries[] = {
      {BankMode::Exemplar, "exemplar", "the class medoid"},
      {BankMode::Mean, "mean", "element-wise mean"},
      {BankMode::All, "all", "every member; nearest exemplar wins"},
  };
};

/// The share of a bank's members whose leave-one-out nearest distance
/// TemplateBank::unknown_above covers. On the shared SHREC set the 5% of
/// members beyond it are half misclassified (6 of 12) against one in
/// sixteen overall (15 of 240; docs/RESULTS.md).
constexpr double kUnknownQuantile = 0.95;

/// How a bank is built. The defaults were chosen by leave-one-out
/// (docs/RESULTS.md; details in template_bank.cpp).
struct BankSettings {
  BankMode mode = BankMode::All;
  ColumnNormalization normalization = ColumnNormalization::ZScore;
  /// Per-point descriptors kept per member for classification by matching
  /// cost and by the fused distance (classify.h): the first `points` rows
  /// of each member's sampling-order descriptor, i.e. its `points`-point
  /// farthest-point sampling. 30 by leave-one-out on the shared SHREC set
  /// (the fused distance with 30, 50 and 100 points: 93.8, 93.3 and 92.9%,
  /// docs/RESULTS.md), and the cheapest of the three to match. 0: none; the
  /// bank matches templates only. Costs `points` × R·A·T floats per member
  /// in the file.
  int points = 30;
};

/// The points a bank keeps by default for descriptors of `options`:
/// BankSettings' 30, or every sample when options.samples is fewer. The one
/// place the default of the points parameter is resolved: a front end
/// that was not given it asks here.
int default_bank_points(const DescriptorOptions& options);

/// `settings`, its points, unless `points_given`, default_bank_points(options).
BankSettings with_default_points(BankSettings settings, bool points_given, const DescriptorOptions& options);

/// One parameter of BankSettings (parameter.h): an enum or int. Its key is
/// its node in bank files.
template <typename T>
using BankParameter = Parameter<BankSettings, T>;

/// Calls visit(parameter) for each parameter of BankSettings, in the
/// command line's order.
template <typename Visit>
void for_each_bank_parameter(Visit&& visit) {
  using O = BankSettings;
  visit(BankParameter<BankMode>{"mode", "mode", "Templates per class", &O::mode});
  visit(BankParameter<ColumnNormalization>{"normalization", "normalization", "Per-column normalization before matching",
                                           &O::normalization});
  visit(BankParameter<int>{
      "points", "points",
      "Keep this many farthest-point samples' descriptor rows per member, for classify --by fused (the default) and "
      "--by matching (0: none; the bank then classifies by template only). Default: 30, or every sample when "
      "--samples is fewer",
      &O::points, 0, kMaxSamples, [](const O& o) { return o.points > 0; }});
}

template <>
struct ParameterTable<BankSettings> {
  template <typename Visit>
  static void for_each(Visit&& visit) {
    for_each_bank_parameter(visit);
  }
};

/// One labelled descriptor: a bank member or a test item.
struct LabelledDescriptor {
  cv::Mat matrix;      ///< CV_32FC1, as describe() returns it (not normalized)
  int label = 0;       ///< index into the class list
  std::string source;  ///< mesh file, for reports
  /// Per-point rows for matching (see BankSettings::points): CV_32FC1, one
  /// row per point; empty when matching is not asked for.
  cv::Mat points = cv::Mat();
  /// The shape's global descriptor (descriptor.h, Descriptor::global);
  /// empty when not computed. A bank keeps its members' only when every
  /// member has one.
  GlobalDescriptor global = {};
};

struct Template {
  int label = 0;       ///< index into TemplateBank::classes
  cv::Mat matrix;      ///< CV_32FC1, already column-normalized
  std::string source;  ///< member mesh (exemplar, all) or "mean of N meshes"
  /// A point set's (TemplateBank::point_sets): the member's global
  /// descriptor, empty in a bank without them. A template's: empty.
  GlobalDescriptor global = {};
};

struct TemplateBank {
  DescriptorOptions options;                        ///< how every template (and every query) is described
  std::size_t vertices = IntakeOptions{}.vertices;  ///< resampling target of the meshes (0: kept as is)
  BankSettings settings;
  std::vector<std::string> classes;  ///< class names; Template::label indexes this
  std::vector<Template> templates;   ///< grouped by class, classes in order
  /// settings.points > 0: every member's per-point rows (matrix: points ×
  /// R·A·T, not normalized) and, when every member had one, its global
  /// descriptor, in member order; else empty. The members that the fused
  /// distance compares a query with, whatever the mode.
  std::vector<Template> point_sets;
  /// With global descriptors: per point set, its local scale in each
  /// channel of the fused distance (fused_distance.h), measured among the
  /// point sets when the bank was built; else empty.
  std::vector<std::array<double, kFusedChannels>> scales;
  /// With global descriptors: the kUnknownQuantile quantile (nearest rank)
  /// of the fused distances of the members to their nearest other member
  /// (each classified leave-one-out within the bank). A query whose
  /// nearest member is farther than this lies beyond what nearly all the
  /// bank's own members saw: it is reported as unknown
  /// (Prediction::unknown). +inf without global descriptors or with a
  /// single member.
  double unknown_above = std::numeric_limits<double>::infinity();

  /// True when every point set has a global descriptor (and the bank its
  /// scales): classification by the fused distance is possible.
  bool has_global() const { return !scales.empty(); }
};

/// Builds a bank from labelled descriptors (all of one shape). A class
/// without members gets no template (it can never be predicted). With
/// settings.points > 0 every member must carry that many point rows (of one
/// width), and when every member also has a global descriptor the point
/// sets keep theirs and the bank its local scales and unknown_above
/// (bank_fusion, on `threads` threads: N²/2 matchings of N members).
/// Throws InvalidInput for no members, a label out of range, differing
/// shapes or missing point rows.
TemplateBank build_bank(const std::vector<std::string>& classes, const std::vector<LabelledDescriptor>& members,
                        const DescriptorOptions& options, std::size_t vertices, const BankSettings& settings,
                        int threads = 1);

/// What build_bank measures among the point sets of a bank whose point sets
/// all have global descriptors: each one's local scales (fused_distance.h)
/// and TemplateBank::unknown_above; the pairs are measured on `threads`
/// threads.
struct BankFusion {
  std::vector<ChannelDistances> scales;
  double unknown_above = std::numeric_limits<double>::infinity();
};
BankFusion bank_fusion(const std::vector<Template>& point_sets, int threads = 1);

/// How a bank file is written. Both hold the same bank, bit for bit.
enum class BankFormat {
  /// Versioned, checksummed and zlib-compressed (detail/bank_binary.h): what
  /// classify reads fastest, and a third the size of the YAML.
  Binary,
  /// OpenCV FileStorage (YAML, gzip when the name ends in .gz): format
  /// "isc-bank-3", the parameters, the class names, the templates and,
  /// with settings.points > 0, nodes "points" and "point_sets" (with
  /// global descriptors: each point set also "shape_dna" and "harmonics",
  /// and the bank nodes "scales", point sets × kFusedChannels, and
  /// "unknown_above"). For reading by eye or by other programs.
  Yaml,
};
template <>
struct EnumTable<BankFormat> {
  static constexpr const char* what = "bank format";
  static constexpr EnumEntry<BankFormat> entries[] = {
      {BankFormat::Binary, "binary", "compact and fast to read"},
      {BankFormat::Yaml, "yaml", "OpenCV YAML, gzip for a name ending .gz"},
  };
};

/// The format a bank file's name asks for: YAML for a name ending in .yml,
/// .yml.gz, .yaml or .yaml.gz, binary for any other.
BankFormat bank_format_for(const std::string& path);

/// Writes the bank in `format`. Atomic; throws IoError naming the path.
void write_bank(const std::string& path, const TemplateBank& bank, BankFormat format);
/// Writes the bank in the format its name asks for (bank_format_for).
void write_bank(const std::string& path, const TemplateBank& bank);

/// Reads what write_bank wrote, in either format (told apart by the first
/// bytes, not the name; a gzip stream, 1f 8b, is inflated whatever the
/// name), and checks it (shapes, labels, parameters). Throws
/// IoError naming the path for a missing, truncated, tampered or otherwise
/// malformed file, and for a bank of an older format, which must be rebuilt:
/// isc-bank-1 and b1 (D2 histograms where shell harmonics are now),
/// isc-bank-2 and b2 (a fused distance over the templates' images where it
/// is now over the point sets' matching cost). Memory follows what the file
/// holds, not what it claims: a binary bank's payload size is refused
/// beyond what its compressed bytes can inflate to (zlib: 1032 to 1), and
/// the payload is inflated into a buffer that grows with the stream.
/// Running out of memory all the same throws Error "<path>: out of memory
/// reading the bank".
TemplateBank read_bank(const std::string& path);

}  // namespace isc
