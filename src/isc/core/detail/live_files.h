#pragma once
// The table of files an interrupt must remove (interrupt.h): AtomicFile's
// temporaries and the outputs of a commit_together() in progress, and the
// folders an OutputFolder made. A fixed
// number of fixed-size slots, so that the signal handler reads it without
// locks or allocation; a path that does not fit, or a full table, is simply
// not protected.

#include <signal.h>

#include <string>

namespace isc::detail {

/// A slot holding `path` (−1 when none is free or the path is too long).
int keep_live_file(const std::string& path);
/// A slot holding the folder `path`, which an interrupt removes if it is
/// empty by then (after the files; deepest first whatever the slots' order).
int keep_live_folder(const std::string& path);
/// Frees a slot from keep_live_file (−1: nothing).
void release_live_file(int slot);

/// SIGINT, SIGTERM and SIGHUP, blocked in the calling thread while it lives,
/// so that a rename or a group of them is not cut short in this thread.
class BlockedInterrupts {
 public:
  BlockedInterrupts();
  ~BlockedInterrupts();
  BlockedInterrupts(const BlockedInterrupts&) = delete;
  BlockedInterrupts& operator=(const BlockedInterrupts&) = delete;

 private:
  sigset_t saved_;
};

}  // namespace isc::detail
