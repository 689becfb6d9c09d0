// isc: intrinsic shape context descriptors (ISC-HKS) and shape classification.
// Exit status: 0 success, 1 an error in the input or the computation,
// 2 a usage error.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

#include "build_commit.h"
#include "common.h"
#include "flag_names.h"
#include "isc/core/interrupt.h"
#include "isc/core/version.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"isc: heat kernel signatures and intrinsic shape context descriptors of triangle meshes"};
  // "isc 0.1.0", and the commit when built from a git checkout.
  const std::string commit = isc::cli::build_commit();
  app.set_version_flag("--version", "isc " + isc::version() + (commit.empty() ? "" : " (commit " + commit + ")"));
  app.require_subcommand(1);
  std::vector<isc::cli::Command> commands = {
      isc::cli::make_info_command(app),
      isc::cli::make_simplify_command(app),
      isc::cli::make_spectrum_command(app),
      isc::cli::make_hks_command(app),
      isc::cli::make_describe_command(app),
      isc::cli::make_build_bank_command(app),
      isc::cli::make_classify_command(app),
      isc::cli::make_compare_metrics_command(app),
      isc::cli::make_match_command(app),
      isc::cli::make_evaluate_matches_command(app),
      isc::cli::make_evaluate_retrieval_command(app),
  };
  isc::cli::check_option_values(app);
  try {
    isc::cli::refuse_empty_list_items(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    isc::cli::report(std::string(e.what()) + " (see isc --help)");
    return 2;
  }
  try {
    for (const auto& command : commands)
      if (app.got_subcommand(command.app)) {
        isc::cli::name_flags_as(command.app);
        command.run();
      }
  } catch (const isc::cli::UsageError& e) {
    isc::cli::report(std::string(e.what()) + " (see isc --help)");
    return 2;
  } catch (const isc::cli::AlreadyReported&) {
    return 1;
  } catch (const isc::Error& e) {
    isc::cli::report(e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    isc::cli::report("out of memory");
    return 1;
  } catch (const std::exception& e) {
    isc::cli::report(std::string("internal error: ") + e.what());
    return 1;
  }
  return 0;
}

#if defined(__SANITIZE_ADDRESS__)
#define ISC_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISC_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef ISC_ADDRESS_SANITIZER
#define ISC_ADDRESS_SANITIZER 0
#endif

#if defined(__GLIBC__) && !ISC_ADDRESS_SANITIZER
/// Asks for transparent huge pages on the heap's first 46 MiB: the heap is
/// grown that far (a 30 MiB block, below the mmap threshold, plus the top
/// pad) and given back to malloc, then madvise(MADV_HUGEPAGE) marks it. A
/// 2 MiB page faults once where 512 small ones fault each: describe of a
/// 10k-vertex mesh takes 1,000–1,300 page faults instead of 7,000
/// (BENCHMARKS.md).
/// What glibc's tunable glibc.malloc.hugetlb=1 does, which a program cannot
/// set for itself. Where the kernel says no (THP off), or malloc does not
/// grow the heap by sbrk (a sanitizer's allocator), nothing changes.
void heap_on_huge_pages() {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  void* const before = sbrk(0);
  static void* volatile block;  // volatile: the pair below is not elided
  block = std::malloc(std::size_t{30} << 20);
  std::free(block);
  void* const after = sbrk(0);
  if (before == reinterpret_cast<void*>(-1) || after == reinterpret_cast<void*>(-1)) return;
  const std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(before) + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(after) & ~(kHugePage - 1);
  if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);  // a refusal changes nothing
}
#endif

}  // namespace

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // glibc maps blocks above 128 KiB (at first) straight from the kernel and
  // returns them on free, so each new one costs a page fault per page:
  // describe allocates megabytes again and again (its spectrum, fields and
  // charts). Up to 32 MiB comes from the heap instead, which keeps up to
  // 64 MiB of freed memory. describe of a 10k-vertex mesh: 5% faster, 2 MB
  // more peak memory (BENCHMARKS.md).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
#if !ISC_ADDRESS_SANITIZER  // ASan's allocator grows no heap: the block would only cost its shadow
  heap_on_huge_pages();
#endif
#endif
  // A closed pipe is a write error to report (below), not a silent death;
  // so is a file-size limit (ulimit -f): the write fails with "File too
  // large", the temporaries go, and the status is 1, not a death by SIGXFSZ.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  // An interrupted run leaves no temporary and no half of a pair of outputs.
  isc::remove_temporaries_on_signal();
  errno = 0;  // what is left in it below is, as a rule, the failed write's reason
  int status = run(argc, argv);
  // Output that did not reach its destination (a full disk, a closed
  // stdout, a reader gone) is a failure, whatever the command computed.
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int error = errno;
    isc::cli::report("cannot write to standard output" +
                     (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string()));
    status = 1;
  }
  return status;
}
