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

CurveSmoothingWorker::~CurveSmoothingWorker() {
  queued_.reset();
  if (running_.valid()) running_.wait();
}

void CurveSmoothingWorker::launch(CurveSmoothingInput input) {
  running_ = std::async(std::launch::async, [in = std::move(input)]() { return run_curve_smoothing(in); });
}

void CurveSmoothingWorker::request(CurveSmoothingInput input) {
  if (!running_.valid()) {
    launch(std::move(input));
    return;
  }
  queued_ = std::move(input);
}

std::optional<CurveSmoothingOutcome> CurveSmoothingWorker::poll() {
  if (running_.valid()) {
    if (running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    CurveSmoothingOutcome o = running_.get();
    if (queued_) {
      CurveSmoothingInput next = std::move(*queued_);
      queued_.reset();
      launch(std::move(next));
    }
    return o;
  }
  if (queued_) {
    CurveSmoothingInput next = std::move(*queued_);
    queued_.reset();
    launch(std::move(next));
  }
  return std::nullopt;
}

std::optional<CurveSmoothingOutcome> CurveSmoothingWorker::wait() {
  if (!running_.valid() && queued_) poll();  // start the queued one
  if (!running_.valid()) return std::nullopt;
  running_.wait();
  return poll();
}

}  // namespace unfurl::viewer
