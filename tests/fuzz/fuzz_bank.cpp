// libFuzzer target for the template bank reader (read_bank takes a path and
// hands it to cv::FileStorage). The input is written as .yml: gzip is zlib's
// business, the YAML text and everything isc checks in it are ours.

#include "fuzz_file_input.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = isc::fuzz::write_input(data, size, "bank.yml");
  try {
    isc::read_bank(path);
  } catch (const isc::Error&) {
  }
  return 0;
}
