// The commit this binary was built from, apart from every other source so
// that a new commit recompiles only this file (tools/CMakeLists.txt).
#include "build_commit.h"

#include "isc_commit.h"

namespace isc::cli {

std::string build_commit() { return ISC_COMMIT; }

}  // namespace isc::cli
