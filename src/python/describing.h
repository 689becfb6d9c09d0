#pragma once
// What describe, Bank.classify and the batch functions share: the options
// of `isc describe` as keywords, and the descriptor of a mesh argument
// (describe_file for a path, through the cache when one is given;
// describe_mesh for arrays).

#include <optional>
#include <string>

#include "arguments.h"
#include "isc/descriptor/describe_file.h"

namespace isc::python {

struct DescribeArguments {
  IntakeOptions intake;
  DescriptorOptions descriptor;
  int threads = 0;                   ///< the charts' (0: one per core)
  std::optional<std::string> cache;  ///< a cache folder (paths only)
};

/// cache: a folder (str or os.PathLike), or None for none.
void add_cache(Keywords& keywords, std::optional<std::string>& cache);

/// Every option of describe: the descriptor parameters, the intake,
/// threads and cache.
void add_describe_keywords(Keywords& keywords, DescribeArguments& arguments);

/// The descriptor of the mesh. A cache with arrays is a UsageError (its
/// entries are keyed on a file's bytes); a failed store is no error, as on
/// the command line.
FileDescriptor describe_argument(const MeshArgument& mesh, const DescribeArguments& arguments,
                                 const RepairNotes& notes);

}  // namespace isc::python
