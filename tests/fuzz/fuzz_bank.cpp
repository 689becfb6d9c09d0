// libFuzzer target for the template bank reader (read_bank takes a path and
// tells the two formats apart by their first bytes). The input is written
// as a file and read: YAML text goes to cv::FileStorage (gzip is zlib's
// business, the YAML text and everything isc checks in it are ours), a
// binary bank to its decoder. The same bytes also go to the binary
// payload's parser directly, behind the checksum a fuzzer cannot forge.

#include "fuzz_file_input.h"
#include "isc/classify/detail/bank_binary.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = isc::fuzz::write_input(data, size, "bank.yml");
  try {
    isc::read_bank(path);
  } catch (const isc::Error&) {
  }
  try {
    isc::detail::parse_binary_bank_payload(reinterpret_cast<const char*>(data), size, path);
  } catch (const isc::Error&) {
  }
  return 0;
}
