#pragma once
// Running the `isc` binary from a test: a fixture with a fresh folder per
// test, the exit status and both output streams.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace isc {

namespace fs = std::filesystem;

struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Limits for Cli::isc_bounded(): far above what a normal run of the hostile
/// suite's small inputs needs, so that only a hang or a runaway allocation
/// (a header's count believed) trips them.
struct Bounds {
  int seconds = 20;                  ///< wall time; then `timeout` kills it (status 124 or a signal)
  long long memory_kib = 2LL << 20;  ///< address space (`ulimit -v`), 2 GiB
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Suite and test name: tests of one name in two suites get two folders
    // (ctest -j runs them at once). Parameterized names hold a '/'.
    std::string name = std::string("cli_") + info->test_suite_name() + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::path(ISC_TEST_TMP_DIR) / name;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  /// Runs `isc <args>` in the test's folder.
  RunResult isc(const std::string& args) const { return run("", args); }

  /// Runs `isc <args>` under `timeout` and `ulimit -v`: a hang or an
  /// allocation beyond the bound makes the status something other than 0,
  /// 1 or 2 (124 for the timeout, -1 for a signal).
  /// Under AddressSanitizer, which reserves terabytes of address space for
  /// its shadow memory, `ulimit -v` cannot be used: ASan's own allocation
  /// limit stands in for it. Beyond it clang 14's ASan reports and ends the
  /// process even with allocator_may_return_null=1 (operator new does not
  /// throw bad_alloc), so tests of the out-of-memory message skip there.
  RunResult isc_bounded(const std::string& args, Bounds bounds = {}) const {
    const std::string limit_mb = std::to_string(bounds.memory_kib / 1024);
#ifdef ISC_TEST_SANITIZED
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string memory = "ASAN_OPTIONS='" + std::string(asan ? asan : "") +
                               ":max_allocation_size_mb=" + limit_mb + ":allocator_may_return_null=1' ";
#else
    const std::string memory = "ulimit -v " + std::to_string(bounds.memory_kib) + " && ";
#endif
    return run(memory + "timeout -k 5 " + std::to_string(bounds.seconds) + " ", args);
  }

  fs::path file(const std::string& name) const { return dir_ / name; }

  void write_bytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(file(name), std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }

  void write_text(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
  }

  /// Files in the test's folder other than the inputs listed.
  std::vector<std::string> outputs_besides(std::initializer_list<std::string> inputs) const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) found.push_back(name);
    }
    return found;
  }

  /// Runs a shell command (not isc) in the test's folder.
  RunResult run_shell(const std::string& command) const { return capture(command); }

  fs::path dir_;

 private:
  RunResult run(const std::string& prefix, const std::string& args) const {
    return capture(prefix + "'" + std::string(ISC_TOOL) + "' " + args);
  }

  RunResult capture(const std::string& command) const {
    RunResult r;
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string cmd =
        "cd '" + dir_.string() + "' && " + command + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int raw = std::system(cmd.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }
};

inline int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

inline std::string cgal_mesh(const std::string& name) { return std::string(ISC_DATA_DIR) + "/cgal/" + name; }

}  // namespace isc
