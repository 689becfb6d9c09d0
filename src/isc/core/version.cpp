#include "isc/core/version.h"

#ifndef ISC_VERSION
#error "ISC_VERSION is set by src/CMakeLists.txt"
#endif

namespace isc {

std::string version() { return ISC_VERSION; }

}  // namespace isc
