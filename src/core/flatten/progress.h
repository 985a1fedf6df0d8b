#pragma once
/// A progress and cancellation hook for long flattenings, shared between a worker thread running
/// flatten_pieces / relax_piece and the thread that watches it (the viewer's UI). The core only reads
/// `cancel` and writes `fraction`; it never owns the hook.
#include <atomic>

#include "core/error.h"

namespace unfurl {

struct Progress {
  std::atomic<bool> cancel{false};    ///< set by the watcher; the worker throws Cancelled when it sees it
  std::atomic<double> fraction{0.0};  ///< share of the work done, 0..1 (1 once the driver has finished)
};

/// Throws Cancelled naming `where` if `progress` is set and its cancel flag is raised.
inline void check_cancel(const Progress* progress, const char* where) {
  if (progress && progress->cancel.load(std::memory_order_relaxed)) throw Cancelled(error_message(where, "cancelled"));
}

}  // namespace unfurl
