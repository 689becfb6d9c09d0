#pragma once
// What an interrupted run leaves: nothing of its own. SIGINT, SIGTERM and
// SIGHUP remove every temporary file an AtomicFile holds (atomic_file.h),
// and the outputs of a commit_together() caught half done, then end the
// process by that same signal, so the shell sees the usual status (130 for
// Ctrl-C). SIGKILL cannot be caught: what it leaves in the descriptor cache
// is swept by the next run (descriptor_cache.h).

namespace isc {

/// Installs the handlers (once; later calls do nothing). Call early in
/// main, before any output is opened. Only async-signal-safe work runs in
/// the handler: unlink() of paths kept in a fixed table.
void remove_temporaries_on_signal();

}  // namespace isc
