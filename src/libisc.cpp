// libisc.so is the static parts of the library linked whole (src/
// CMakeLists.txt); a shared library needs one source of its own.
#include "isc/core/version.h"
