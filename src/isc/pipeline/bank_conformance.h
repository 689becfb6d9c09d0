#pragma once
// Preparing queries like a bank's templates: a query must be resampled and
// described with the parameters the bank was built with, so a parameter the
// caller set to something else is refused, by name, rather than ignored.

#include <cstddef>
#include <string>
#include <vector>

#include "isc/classify/template_bank.h"
#include "isc/descriptor/descriptor_options.h"
#include "isc/mesh/intake.h"
#include "isc/pipeline/errors.h"

namespace isc {

/// A descriptor parameter the caller set that differs from the bank's.
struct ParameterDifference {
  std::string name;    ///< the parameter's name (DescriptorParameter::name: "samples")
  std::string wanted;  ///< the caller's value, as option_items() spells it
  std::string bank;    ///< the bank's
};

/// Queries could not be prepared like the bank's templates. Either the
/// descriptor parameters in `differences` (in for_each_parameter order)
/// differ, or (no differences) the vertex count: `vertices` the caller's,
/// `bank_vertices` the bank's. what(): "the bank's templates were described
/// with other parameters: samples 10 (bank: 500), ...", or "the bank's
/// meshes were resampled to 2000 vertices, not 1000".
class BankConformanceError : public ParameterError {
 public:
  explicit BankConformanceError(std::vector<ParameterDifference> found);
  BankConformanceError(std::size_t wanted, std::size_t bank);
  std::vector<ParameterDifference> differences;
  std::size_t vertices = 0, bank_vertices = 0;
};

/// Makes queries be prepared like the bank's templates: refuses
/// (BankConformanceError) a descriptor parameter among `given` (the names
/// the caller set, as DescriptorParameter::name spells them, and
/// "vertices") whose value in `descriptor` (validated) differs from the
/// bank's, then a given intake.vertices other than the bank's; then sets
/// intake.vertices to the bank's. Parameters not given are not compared:
/// the bank's are used.
void conform_to_bank(const TemplateBank& bank, const std::vector<std::string>& given,
                     const DescriptorOptions& descriptor, IntakeOptions& intake);

/// intake.vertices the bank's unless "vertices" is among `given`: the one
/// rule of a bank's resampling target, which conform_to_bank applies after
/// refusing another count, and pair_scoring (a set measured with the
/// bank's parameters, where another count is a choice) as it is.
void take_bank_vertices(const TemplateBank& bank, const std::vector<std::string>& given, IntakeOptions& intake);

/// Whether `name` is among `given`.
bool is_given(const std::vector<std::string>& given, const std::string& name);

}  // namespace isc
