#pragma once
// How to score, from a bank and what the caller asked for: a query against
// the bank's templates (classify), or every pair of a labelled set
// (evaluate-retrieval), with the bank's defaults for what was not asked.

#include <optional>
#include <string>
#include <vector>

#include "isc/classify/distance.h"
#include "isc/classify/matching.h"
#include "isc/classify/template_bank.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/pipeline/errors.h"

namespace isc {

/// Parameters asked for that do not go with the way of scoring chosen.
/// what() is the library's wording of `kind`.
class ScoringConflict : public ParameterError {
 public:
  enum class Kind {
    TemplateOnly,  ///< metric (or normalization) with by matching or fused: "metric goes with by template"
    PointsOnly,    ///< points with by template: "points goes with by matching or fused"
    NoPoints,      ///< by matching or fused with 0 points: "points must be at least 1 with by matching or fused"
  };
  explicit ScoringConflict(Kind which);
  Kind kind;
};

/// The bank cannot be scored the way asked (scoring_unavailable): what()
/// is that reason.
class ScoringUnavailable : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

/// How a query is compared with a bank's templates.
struct QueryScoring {
  ScoringMethod by = ScoringMethod::Template;
  std::vector<MatchMetric> metrics;  ///< Template: the metrics, in order; else none
  int points = 0;                    ///< Matching and Fused: the query's per-point rows (the bank's); else 0
};

/// The scoring of a query against `bank`: `by` if given, else Template when
/// `metrics` are given (a metric alone asks for template matching), else
/// default_scoring(bank); for Template the `metrics` given, else
/// ccoeff_normed. Throws ScoringConflict (TemplateOnly) for metrics with
/// another method, ScoringUnavailable when the bank cannot be scored so.
QueryScoring query_scoring(const TemplateBank& bank, std::optional<ScoringMethod> by,
                           const std::optional<std::vector<MatchMetric>>& metrics);

/// How every pair of a set is scored, from a bank's parameters with those
/// the caller set put over them.
struct PairScoring {
  DescriptorOptions descriptor;  ///< validated
  ScoringOptions scoring;
  int points = 0;  ///< per-point rows per mesh for Matching and Fused (0: Template)
};

/// evaluate-retrieval's scoring: the bank's descriptor parameters with each
/// one named in `given` (DescriptorParameter::name) taken from
/// `descriptor` (a row order other than sorted given without quantiles
/// keeps a row per sample: quantiles 0), validated (ParameterError with
/// validate()'s message); intake.vertices the bank's unless "vertices" is
/// given; `scoring` with the bank's normalization unless "normalization" is
/// given and the method of query_scoring unless "by" is given (a "metric"
/// alone: Template); for Matching and Fused scoring.points if "points" is
/// given, else the bank's, else default_bank_points. Throws ParameterError
/// for `scoring` out of its table's ranges (validate()), ScoringConflict for
/// metric or normalization given with Matching or Fused (TemplateOnly),
/// points given with Template (PointsOnly), fewer than 1 point (NoPoints).
PairScoring pair_scoring(const TemplateBank& bank, const std::vector<std::string>& given,
                         const DescriptorOptions& descriptor, const ScoringOptions& scoring, IntakeOptions& intake);

}  // namespace isc
