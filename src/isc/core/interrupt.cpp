#include "isc/core/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

#include "isc/core/detail/live_files.h"

namespace isc {

namespace {

constexpr int kSlots = 256;
constexpr std::size_t kPathBytes = 4096;  // PATH_MAX on Linux, the terminating NUL included

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };
std::atomic<int> g_state[kSlots];
bool g_folder[kSlots];  // written before the slot turns kLive, read after
char g_path[kSlots][kPathBytes];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the states");

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_live_files(int signal_number) {
  for (int s = 0; s < kSlots; ++s)
    if (g_state[s].load(std::memory_order_acquire) == kLive && !g_folder[s]) ::unlink(g_path[s]);
  // Then the empty folders: a pass removes the deepest ones that are empty,
  // so that their parents empty in the next; rmdir() leaves others alone.
  for (bool removed = true; removed;) {
    removed = false;
    for (int s = 0; s < kSlots; ++s)
      if (g_state[s].load(std::memory_order_acquire) == kLive && g_folder[s] && ::rmdir(g_path[s]) == 0) {
        g_state[s].store(kFree, std::memory_order_release);
        removed = true;
      }
  }
  // The default action (the end of the process, by this signal) once the
  // handler returns: the signal is blocked while it runs.
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

sigset_t interrupt_set() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kSignals) sigaddset(&set, s);
  return set;
}

}  // namespace

namespace detail {

namespace {
int keep_live(const std::string& path, bool folder) {
  if (path.size() >= kPathBytes) return -1;
  for (int s = 0; s < kSlots; ++s) {
    int expected = kFree;
    if (!g_state[s].compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel)) continue;
    std::memcpy(g_path[s], path.c_str(), path.size() + 1);
    g_folder[s] = folder;
    g_state[s].store(kLive, std::memory_order_release);
    return s;
  }
  return -1;
}
}  // namespace

int keep_live_file(const std::string& path) { return keep_live(path, false); }

int keep_live_folder(const std::string& path) { return keep_live(path, true); }

void release_live_file(int slot) {
  if (slot >= 0 && slot < kSlots) g_state[slot].store(kFree, std::memory_order_release);
}

BlockedInterrupts::BlockedInterrupts() {
  const sigset_t set = interrupt_set();
  pthread_sigmask(SIG_BLOCK, &set, &saved_);
}

BlockedInterrupts::~BlockedInterrupts() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

}  // namespace detail

void remove_temporaries_on_signal() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = remove_live_files;
  sigemptyset(&action.sa_mask);
  for (int s : kSignals) sigaddset(&action.sa_mask, s);  // one handler at a time
  for (int s : kSignals) {
    // A signal the parent set to be ignored (nohup, a background job) stays ignored.
    struct sigaction old;
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &action, nullptr);
  }
}

}  // namespace isc
