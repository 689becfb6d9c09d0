#pragma once
// build-bank's protocol once a manifest's meshes are described (here or on
// a cluster): which failures still give a bank, and the bank of the meshes
// that worked.

#include <cstddef>
#include <string>
#include <vector>

#include "isc/classify/template_bank.h"
#include "isc/io/manifest.h"
#include "isc/pipeline/describe_batch.h"
#include "isc/pipeline/errors.h"
#include "isc/pipeline/progress.h"

namespace isc {

/// Some of a manifest's meshes failed and a bank short of them was not
/// asked for. what(): "<manifest>: <failed> of <listed> meshes failed; no
/// bank written".
class SomeMeshesFailed : public Error {
 public:
  SomeMeshesFailed(const std::string& manifest, std::size_t failures, std::size_t rows, std::string first);
  std::size_t failed, listed;
  std::string first_error;
};

/// A manifest's meshes, described: the bank's members and the failures.
struct BankMembers {
  std::vector<std::string> classes;         ///< manifest_classes: the labels index these
  std::vector<LabelledDescriptor> members;  ///< the meshes that worked, in manifest order
  std::vector<std::string> errors;          ///< the failures, in manifest order
  std::size_t listed = 0;                   ///< rows of the manifest
};

/// The members of `entries` from their describe_meshes result (in the
/// same order).
BankMembers bank_members(const std::vector<ManifestEntry>& entries, const BatchResult& described);

/// Whether a bank may be built from `members`: throws EveryMeshFailed
/// (single when the manifest lists one mesh: what() is its error; else
/// "<manifest>: every mesh failed; no bank written"), and, unless
/// `skip_failed`, SomeMeshesFailed when any failed. A bank short of some
/// members is a different bank (a class may be missing altogether): only
/// on request.
void check_bank_members(const std::string& manifest, const BankMembers& members, bool skip_failed);

/// build_bank of the members; each class left without a template (all its
/// meshes failed) is a warning "class '<name>' has no template: all its
/// meshes failed".
TemplateBank assemble_bank(const BankMembers& members, const DescriptorOptions& options, std::size_t vertices,
                           const BankSettings& settings, int threads, const ProgressCallbacks& callbacks = {});

}  // namespace isc
