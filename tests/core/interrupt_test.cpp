// An interrupted run leaves nothing of its own: SIGTERM, SIGINT and SIGHUP
// remove the temporaries of AtomicFiles (in a child process, which the
// signal ends), and commit_together() makes a group appear whole or not at
// all.

#include "isc/core/interrupt.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "isc/core/atomic_file.h"
#include "isc/core/exceptions.h"
#include "support/files.h"

namespace isc {
namespace {

namespace fs = std::filesystem;

class Interrupt : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_test_folder("interrupt_"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }
  fs::path dir_;
};

/// Runs `body` in a child process and returns its wait status.
template <class Body>
int in_child(Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST_F(Interrupt, ASignalRemovesTheTemporariesAndEndsTheProcessByIt) {
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
    const int status = in_child([&] {
      remove_temporaries_on_signal();
      AtomicFile a((dir_ / "a.yml.gz").string()), b((dir_ / "b.png").string());
      std::ofstream(a.temp_path()) << "half";
      std::ofstream(b.temp_path()) << "half";
      AtomicFile done((dir_ / "done.txt").string());
      std::ofstream(done.temp_path()) << "whole";
      done.commit();
      ::raise(signal_number);
      ::_exit(3);  // not reached: the signal ends the process
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << signal_number;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    // The committed output stays; neither temporary does.
    EXPECT_EQ(names(), std::vector<std::string>{"done.txt"}) << signal_number;
    fs::remove(dir_ / "done.txt");
  }
}

TEST_F(Interrupt, WithoutTheHandlersATemporaryOutlivesTheSignal) {
  // What the handlers are for: the same run, not installed.
  const int status = in_child([&] {
    AtomicFile a((dir_ / "a.yml.gz").string());
    std::ofstream(a.temp_path()) << "half";
    ::raise(SIGTERM);
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(names().size(), 1u);
  EXPECT_NE(names().front().find(".tmp-"), std::string::npos) << names().front();
}

TEST_F(Interrupt, AnIgnoredSignalStaysIgnored) {
  const int status = in_child([&] {
    ::signal(SIGHUP, SIG_IGN);  // as nohup leaves it
    remove_temporaries_on_signal();
    ::raise(SIGHUP);
    ::_exit(7);
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST_F(Interrupt, CommitTogetherIsAllOrNone) {
  AtomicFile a((dir_ / "a.yml.gz").string()), b((dir_ / "b.png").string());
  std::ofstream(a.temp_path()) << "a";
  std::ofstream(b.temp_path()) << "b";
  // b's name becomes a folder after the checks: its rename fails, and a,
  // renamed first, is taken back.
  fs::create_directories(dir_ / "b.png" / "inside");
  try {
    commit_together({&a, &b});
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "b.png").string() + ": cannot write file (", 0), 0u) << e.what();
  }
  EXPECT_EQ(names(), std::vector<std::string>{"b.png"});  // the folder alone
  fs::remove_all(dir_ / "b.png");
  AtomicFile c((dir_ / "c.yml.gz").string()), d((dir_ / "d.png").string());
  std::ofstream(c.temp_path()) << "c";
  std::ofstream(d.temp_path()) << "d";
  commit_together({&c, &d});
  std::vector<std::string> both = names();
  std::sort(both.begin(), both.end());
  EXPECT_EQ(both, (std::vector<std::string>{"c.yml.gz", "d.png"}));
}

}  // namespace
}  // namespace isc
