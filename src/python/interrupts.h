#pragma once
// Ctrl-C during a call of the module. The computations run with the GIL
// released, where Python's SIGINT handler only takes note of the signal;
// while one runs in Python's main thread (the one Python interrupts), a C
// handler in front of Python's also asks isc to stop (request_cancel,
// isc/core/cancel.h), and the library's polls throw isc::Cancelled within
// milliseconds, on every thread of the call. The module turns that into
// the signal's Python handler's exception: KeyboardInterrupt for Ctrl-C.
// Calls from other threads run to their end, as Python code there would.

#include <signal.h>

#include "isc/core/cancel.h"

namespace isc::python {

/// While it lives, a SIGINT asks the computation of the calling thread to
/// stop. Construct it with the GIL held, in the thread that computes.
class InterruptsCancel {
 public:
  InterruptsCancel();
  ~InterruptsCancel();
  InterruptsCancel(const InterruptsCancel&) = delete;
  InterruptsCancel& operator=(const InterruptsCancel&) = delete;

 private:
  CancelScope scope_;
  bool installed_ = false;
};

/// Notes which thread is Python's main thread; the module calls it when it
/// is imported.
void remember_main_thread();

/// Sets the Python error of a cancelled call: runs the pending signal
/// handlers (Ctrl-C's raises KeyboardInterrupt), and raises
/// KeyboardInterrupt when none raised anything. Needs the GIL.
void set_interrupted_error();

}  // namespace isc::python
