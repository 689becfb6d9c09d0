#include "isc/pipeline/scoring.h"

#include "isc/classify/classify.h"
#include "isc/pipeline/bank_conformance.h"

namespace isc {

namespace {

const char* conflict_text(ScoringConflict::Kind kind) {
  switch (kind) {
    case ScoringConflict::Kind::TemplateOnly:
      return "metric goes with by template";
    case ScoringConflict::Kind::PointsOnly:
      return "points goes with by matching or fused";
    case ScoringConflict::Kind::NoPoints:
      return "points must be at least 1 with by matching or fused";
  }
  return "";
}

bool by_points(ScoringMethod by) { return by == ScoringMethod::Matching || by == ScoringMethod::Fused; }

}  // namespace

ScoringConflict::ScoringConflict(Kind which) : ParameterError(conflict_text(which)), kind(which) {}

QueryScoring query_scoring(const TemplateBank& bank, std::optional<ScoringMethod> by,
                           const std::optional<std::vector<MatchMetric>>& metrics) {
  QueryScoring s;
  // A metric alone asks for template matching under that metric.
  s.by = by ? *by : metrics ? ScoringMethod::Template : default_scoring(bank);
  if (s.by != ScoringMethod::Template && metrics) throw ScoringConflict(ScoringConflict::Kind::TemplateOnly);
  if (const std::string why = scoring_unavailable(bank, s.by); !why.empty()) throw ScoringUnavailable(why);
  if (s.by == ScoringMethod::Template)
    s.metrics = metrics ? *metrics : std::vector<MatchMetric>{MatchMetric::CCoeffNormed};
  if (by_points(s.by)) s.points = bank.settings.points;  // both match point sets
  return s;
}

PairScoring pair_scoring(const TemplateBank& bank, const std::vector<std::string>& given,
                         const DescriptorOptions& descriptor, const ScoringOptions& scoring, IntakeOptions& intake) {
  PairScoring s;
  s.descriptor = bank.options;
  for_each_parameter([&](const auto& p) {
    if (is_given(given, p.name)) s.descriptor.*p.member = descriptor.*p.member;
  });
  // Another row order than the bank's sorted one keeps a row per sample
  // unless quantiles says otherwise.
  if (is_given(given, "order") && !is_given(given, "quantiles") && s.descriptor.order != RowOrder::ColumnSorted)
    s.descriptor.quantiles = 0;
  try {
    s.descriptor.validate();
  } catch (const InvalidInput& e) {
    throw ParameterError(e.what());
  }
  take_bank_vertices(bank, given, intake);
  try {
    scoring.validate();
  } catch (const InvalidInput& e) {
    throw ParameterError(e.what());
  }
  s.scoring = scoring;
  if (!is_given(given, "normalization")) s.scoring.normalization = bank.settings.normalization;
  // A metric alone asks for template matching under that metric.
  if (!is_given(given, "by"))
    s.scoring.by = is_given(given, "metric") ? ScoringMethod::Template : default_scoring(bank);
  const bool matches_points = by_points(s.scoring.by);
  if (matches_points && (is_given(given, "metric") || is_given(given, "normalization")))
    throw ScoringConflict(ScoringConflict::Kind::TemplateOnly);
  if (!matches_points && is_given(given, "points")) throw ScoringConflict(ScoringConflict::Kind::PointsOnly);
  if (matches_points)
    s.points = is_given(given, "points")  ? scoring.points
               : bank.settings.points > 0 ? bank.settings.points
                                          : default_bank_points(s.descriptor);
  if (matches_points && s.points < 1) throw ScoringConflict(ScoringConflict::Kind::NoPoints);
  return s;
}

}  // namespace isc
