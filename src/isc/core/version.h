#pragma once
// The library's version, as `MAJOR.MINOR.PATCH` (CMake's project version).

#include <string>

namespace isc {

/// isc's version, e.g. "0.1.0": the same for the library and the `isc` tool
/// built with it.
std::string version();

}  // namespace isc
