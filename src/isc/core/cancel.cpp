#include "isc/core/cancel.h"

#include <atomic>

namespace isc {

namespace {

std::atomic<bool> g_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler sets the request");
thread_local bool t_listening = false;

}  // namespace

CancelScope::CancelScope() noexcept : outer_(!t_listening) {
  if (outer_) g_requested.store(false, std::memory_order_relaxed);
  t_listening = true;
}

CancelScope::~CancelScope() {
  if (!outer_) return;
  t_listening = false;
  g_requested.store(false, std::memory_order_relaxed);
}

void request_cancel() noexcept { g_requested.store(true, std::memory_order_relaxed); }

void check_cancelled() {
  if (t_listening && g_requested.load(std::memory_order_relaxed)) throw Cancelled{};
}

namespace detail {

bool cancel_listening() noexcept { return t_listening; }

InheritCancel::InheritCancel(bool listening) noexcept : saved_(t_listening) { t_listening = listening; }

InheritCancel::~InheritCancel() { t_listening = saved_; }

}  // namespace detail

}  // namespace isc
