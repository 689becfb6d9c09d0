#pragma once
// Stopping a long computation from outside it, promptly: a caller that
// listens (the Python module, on Ctrl-C) requests it, from a signal handler
// if need be, and the long loops of every stage poll check_cancelled() at
// stage boundaries and every so many iterations (each poll costs a
// thread-local read and a relaxed atomic load, so polls sit where an
// iteration takes microseconds or more, not per vertex of a cheap pass).
// check_cancelled() then throws Cancelled, which unwinds like any error:
// outputs not yet renamed into place are removed (atomic_file.h),
// run_threads and parallel_for stop taking work and rethrow it to their
// caller. The command line never listens (its signals end the process,
// interrupt.h), so there the polls never throw.

namespace isc {

/// What check_cancelled() throws. Deliberately not a std::exception, so
/// that no handler that turns failures into messages (with_file, the
/// readers' error mapping) takes it for one of the input: it reaches the
/// caller as it is.
struct Cancelled {};

/// While it lives, check_cancelled() throws once a request is made in the
/// calling thread and in the threads run_threads and parallel_for start
/// from it; other threads' computations are not affected. The outermost
/// scope forgets any earlier request when it begins and ends.
class CancelScope {
 public:
  CancelScope() noexcept;
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  bool outer_;
};

/// Asks the computations in a CancelScope to stop. Async-signal-safe (one
/// lock-free atomic store): a signal handler may call it.
void request_cancel() noexcept;

/// Throws Cancelled when the calling thread is in a CancelScope (its own
/// or its starter's) and a request is pending; else returns at once.
void check_cancelled();

namespace detail {

/// Whether the calling thread listens for requests (run_threads passes it
/// on to its workers with InheritCancel).
bool cancel_listening() noexcept;

/// Makes the calling thread listen, or not, as long as it lives.
class InheritCancel {
 public:
  explicit InheritCancel(bool listening) noexcept;
  ~InheritCancel();
  InheritCancel(const InheritCancel&) = delete;
  InheritCancel& operator=(const InheritCancel&) = delete;

 private:
  bool saved_;
};

}  // namespace detail

}  // namespace isc
