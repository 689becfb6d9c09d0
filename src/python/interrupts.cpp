#include "interrupts.h"

#include <Python.h>
#include <pybind11/pybind11.h>

#include <cstring>

namespace isc::python {

namespace {

/// The handler in place before ours (Python's): ours calls it, so that
/// Python sees the signal as it would have. Only Python's main thread
/// installs ours, so one saved handler suffices.
struct sigaction g_previous;

extern "C" void cancel_then_previous(int signal_number, siginfo_t* info, void* context) {
  request_cancel();  // async-signal-safe: one atomic store
  if ((g_previous.sa_flags & SA_SIGINFO) != 0)
    g_previous.sa_sigaction(signal_number, info, context);
  else
    g_previous.sa_handler(signal_number);
}

/// Python's main thread (remember_main_thread); 0 until then: no thread.
unsigned long g_main_thread = 0;

bool in_main_thread() { return g_main_thread != 0 && PyThread_get_thread_ident() == g_main_thread; }

}  // namespace

void remember_main_thread() {
  // Not a function-local static: its first use could import `threading`
  // (the GIL let go) while another thread waits on the static's guard
  // with the GIL held.
  g_main_thread = pybind11::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

InterruptsCancel::InterruptsCancel() {
  if (!in_main_thread()) return;
  struct sigaction current;
  if (::sigaction(SIGINT, nullptr, &current) != 0) return;
  // SIG_DFL ends the process and SIG_IGN ignores it: nothing to add.
  const bool handled =
      (current.sa_flags & SA_SIGINFO) != 0 || (current.sa_handler != SIG_DFL && current.sa_handler != SIG_IGN);
  if (!handled) return;
  g_previous = current;
  struct sigaction mine;
  std::memset(&mine, 0, sizeof mine);
  mine.sa_sigaction = cancel_then_previous;
  mine.sa_mask = current.sa_mask;
  // SA_RESTART: a read or write of the computation is not cut short by
  // EINTR, which isc's code does not expect (Python's own handler is
  // installed without it, and is back once the call returns).
  mine.sa_flags = SA_SIGINFO | SA_RESTART | (current.sa_flags & SA_ONSTACK);
  installed_ = ::sigaction(SIGINT, &mine, nullptr) == 0;
}

InterruptsCancel::~InterruptsCancel() {
  if (installed_) ::sigaction(SIGINT, &g_previous, nullptr);
}

void set_interrupted_error() {
  if (PyErr_CheckSignals() == 0) PyErr_SetNone(PyExc_KeyboardInterrupt);
}

}  // namespace isc::python
