#pragma once
// The errors of the pipeline stage, typed so that each front end words
// them in its own terms (the command line names its flags, "--samples",
// Python its keywords, "samples"); what() is the library's wording.

#include <cstddef>
#include <string>
#include <utility>

#include "isc/core/exceptions.h"

namespace isc {

/// A parameter value, or a combination of parameters, that the run cannot
/// take. what() begins with the parameter's name as the library spells it
/// ("points must be between 0 and the number of samples (500)").
class ParameterError : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

/// Every mesh of a batch failed, each failure already passed to
/// ProgressCallbacks::on_progress. With `single` the batch was one mesh and
/// what() is its error; else what() is "<manifest>: every mesh failed" and
/// more. `first_error`: the first mesh's failure.
class EveryMeshFailed : public Error {
 public:
  EveryMeshFailed(const std::string& what, bool only_one, std::string first)
      : Error(what), single(only_one), first_error(std::move(first)) {}
  bool single;
  std::string first_error;
};

}  // namespace isc
