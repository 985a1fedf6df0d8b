#pragma once
/// The progress bar of long `unfurl` runs: one line on stderr, redrawn in place, shown only when
/// stderr is a terminal, --quiet is not given, and the work has run for about a second.
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "core/flatten/progress.h"

namespace unfurl::cli {

/// Whether to draw a bar: stderr is a terminal and the user did not ask for --quiet.
bool progress_wanted(bool stderr_is_terminal, bool quiet);

/// The bar's line for `fraction` (clamped to 0..1) after `elapsed_s` seconds, `width` cells wide:
/// "flatten arap [##########----------]  50%  6.0 s", starting with a carriage return.
std::string format_progress_line(const std::string& label, double fraction, double elapsed_s, int width = 30);

/// Watches a Progress on its own thread while the caller works and draws the bar on stderr after
/// `delay`, when enabled; the destructor (or finish()) stops it and erases the line.
class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled, std::chrono::milliseconds delay = std::chrono::milliseconds(1000));
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar();

  /// The hook to hand to the core (FlattenOptions' pieces, relax, arap).
  Progress* progress() { return &progress_; }
  /// Stops the thread and erases the bar if it was drawn.
  void finish();

 private:
  std::string label_;
  Progress progress_;
  std::atomic<bool> done_{false};
  bool drawn_ = false;
  std::thread thread_;
};

}  // namespace unfurl::cli
