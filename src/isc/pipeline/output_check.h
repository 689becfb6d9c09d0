#pragma once
// A run's outputs checked before it computes: each must be writable, no two
// may name one file, and none may be one of the run's inputs, by any path
// or link, so that no input is ever overwritten.

#include <string>
#include <utility>
#include <vector>

#include "isc/pipeline/errors.h"

namespace isc {

/// An output that names an input (IsInput) or the file another output names
/// (Twice). `name` is the output's (the front end's name for it: "-o",
/// "out"), `other` the other output's (Twice only), `path` the output's path.
/// what(): "<name> <path> is an input: it would be overwritten", or
/// "<other> and <name> name the same file <path>".
class OutputConflict : public ParameterError {
 public:
  enum class Kind { IsInput, Twice };
  OutputConflict(Kind which, std::string output, std::string other_output, std::string output_path);
  Kind kind;
  std::string name, other, path;
};

/// Checks `outputs` ({name, path}; empty paths are none) in order: that
/// none is one of `inputs` (the same path once links are resolved, or the
/// same file: device and inode), then that it can be written
/// (check_output_path: IoError), then that no earlier output names the same
/// path. Throws OutputConflict.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs = {});

/// `inputs`, the `manifests` and every mesh each of them lists: what a run
/// that reads those manifests reads, for check_outputs. A manifest that
/// cannot be read lists nothing here (the run reports it when it reads it,
/// before writing anything).
std::vector<std::string> inputs_with_members(std::vector<std::string> inputs,
                                             const std::vector<std::string>& manifests);

}  // namespace isc
