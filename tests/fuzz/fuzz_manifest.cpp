// libFuzzer target for the manifest reader (read_manifest takes a path).

#include "fuzz_file_input.h"
#include "isc/core/exceptions.h"
#include "isc/io/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = isc::fuzz::write_input(data, size, "manifest.csv");
  try {
    isc::manifest_classes(isc::read_manifest(path));
  } catch (const isc::Error&) {
  }
  return 0;
}
