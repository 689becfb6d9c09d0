// libFuzzer target for the manifest reader (read_manifest takes a path).
// Its documented refusal is IoError "<manifest>:<line>: ..." (or
// "<manifest>: ..."; manifest.h): only that counts. Anything else is a bug:
// another exception (escaping, so libFuzzer reports it), a refusal that
// does not name the manifest on one line, an accepted manifest with an
// empty file or class name or no rows, a crash, a sanitizer report, a hang
// or an allocation beyond -rss_limit_mb.

#include <string>
#include <vector>

#include "fuzz_file_input.h"
#include "fuzz_refusal.h"
#include "isc/core/exceptions.h"
#include "isc/io/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = isc::fuzz::write_input(data, size, "manifest.csv");
  std::vector<isc::ManifestEntry> entries;
  try {
    entries = isc::read_manifest(path);
  } catch (const isc::IoError& e) {
    isc::fuzz::expect_refusal_naming(e.what(), path);
    return 0;
  }
  if (entries.empty()) isc::fuzz::broken_promise("a manifest accepted without rows");
  for (const auto& e : entries)
    if (e.file.empty() || e.label.empty() || e.line < 2) isc::fuzz::broken_promise("a row without file or class");
  if (isc::manifest_classes(entries).empty()) isc::fuzz::broken_promise("rows without classes");
  return 0;
}
