#include "cli/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace unfurl::cli {

bool progress_wanted(bool stderr_is_terminal, bool quiet) { return stderr_is_terminal && !quiet; }

std::string format_progress_line(const std::string& label, double fraction, double elapsed_s, int width) {
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::floor(f * width));
  char tail[64];
  std::snprintf(tail, sizeof tail, "] %3d%%  %.1f s", static_cast<int>(std::floor(f * 100)), elapsed_s);
  return "\r" + label + " [" + std::string(static_cast<size_t>(filled), '#') +
         std::string(static_cast<size_t>(width - filled), '-') + tail;
}

ProgressBar::ProgressBar(std::string label, bool enabled, std::chrono::milliseconds delay) : label_(std::move(label)) {
  if (!enabled) return;
  thread_ = std::thread([this, delay] {
    const auto t0 = std::chrono::steady_clock::now();
    while (!done_.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const auto elapsed = std::chrono::steady_clock::now() - t0;
      if (done_.load() || elapsed < delay) continue;
      const std::string line =
          format_progress_line(label_, progress_.fraction.load(), std::chrono::duration<double>(elapsed).count());
      std::fputs(line.c_str(), stderr);
      std::fflush(stderr);
      drawn_ = true;
    }
  });
}

void ProgressBar::finish() {
  if (!thread_.joinable()) return;
  done_ = true;
  thread_.join();
  if (drawn_) {
    std::fputs("\r\033[K", stderr);  // erase the bar: the next message starts on a clean line
    std::fflush(stderr);
  }
}

ProgressBar::~ProgressBar() { finish(); }

}  // namespace unfurl::cli
