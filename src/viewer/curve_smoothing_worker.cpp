#include "curve_smoothing_worker.h"

#include <chrono>
#include <exception>
#include <utility>

namespace unfurl::viewer {

CurveSmoothingOutcome run_curve_smoothing(const CurveSmoothingInput& in) {
  const auto t0 = std::chrono::steady_clock::now();
  CurveSmoothingOutcome out;
  for (const CurveSmoothingItem& item : in.items) {
    CurveSmoothingResult r;
    r.ticket = item.ticket;
    try {
      r.smoothed = smooth_surface_curve(*in.graph, item.jagged, in.options);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    out.results.push_back(std::move(r));
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

CurveSmoothingWorker::CurveSmoothingWorker()
    : jobs_([](const CurveSmoothingInput& in, Progress&) { return run_curve_smoothing(in); }, NewerRequest::waits) {}

}  // namespace unfurl::viewer
