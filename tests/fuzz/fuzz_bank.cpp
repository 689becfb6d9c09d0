// libFuzzer target for the template bank reader (read_bank takes a path and
// tells the formats apart by their first bytes). The input is written as a
// file and read: YAML text goes to cv::FileStorage (a gzip stream is
// zlib's business, the YAML text and everything isc checks in it are
// ours), a binary bank to its decoder. The same bytes also go to the binary
// payload's parser directly, behind the checksum a fuzzer cannot forge.
//
// Both document IoError "<path>: ..." as their refusal (template_bank.h,
// detail/bank_binary.h): only that counts. Anything else is a bug: another
// exception (escaping, so libFuzzer reports it), a refusal that does not
// name the file on one line, a bank read_bank accepts whose templates or
// point sets break what it checks (a label out of range, a matrix not of
// the options' shape), a crash, a sanitizer report, a hang or an
// allocation beyond -rss_limit_mb.

#include <opencv2/core.hpp>
#include <string>

#include "fuzz_file_input.h"
#include "fuzz_refusal.h"
#include "isc/classify/detail/bank_binary.h"
#include "isc/classify/template_bank.h"
#include "isc/core/exceptions.h"

namespace {

/// What read_bank promises of a bank it returns.
void check_accepted(const isc::TemplateBank& bank) {
  if (bank.classes.empty() || bank.templates.empty()) isc::fuzz::broken_promise("a bank without classes or templates");
  const int rows = bank.options.rows();
  const long long columns = bank.options.columns();
  const auto check = [&](const isc::Template& t, int want_rows, const char* what) {
    if (t.label < 0 || t.label >= static_cast<int>(bank.classes.size()))
      isc::fuzz::broken_promise(std::string(what) + " of a class out of range");
    if (t.matrix.type() != CV_32FC1 || t.matrix.rows != want_rows || t.matrix.cols != columns ||
        !cv::checkRange(t.matrix))
      isc::fuzz::broken_promise(std::string(what) + " not of the options' shape, or not finite");
  };
  for (const auto& t : bank.templates) check(t, rows, "a template");
  for (const auto& t : bank.point_sets) check(t, bank.settings.points, "a point set");
  if (bank.has_global() && bank.scales.size() != bank.point_sets.size())
    isc::fuzz::broken_promise("scales not one per point set");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = isc::fuzz::write_input(data, size, "bank.yml");
  try {
    check_accepted(isc::read_bank(path));
  } catch (const isc::IoError& e) {
    isc::fuzz::expect_refusal_naming(e.what(), path);
  }
  try {
    isc::detail::parse_binary_bank_payload(reinterpret_cast<const char*>(data), size, path);
  } catch (const isc::IoError& e) {
    isc::fuzz::expect_refusal_naming(e.what(), path);
  }
  return 0;
}
