#pragma once
/// Smooths the curve tool's curves (smooth_surface_curve.h) on a worker thread, so that a long curve
/// on a large mesh never holds the frame: one job at a time, each owning its inputs (the jagged
/// curves, the options and a shared reference to the graph, which keeps its mesh alive); a newer
/// request while a job runs is queued, replacing any queued before (the running job, which the
/// smoothing cannot interrupt, finishes and its outcome is still handed back: the caller drops what
/// is out of date by its tickets; latest_job_worker.h). No GL, no ImGui.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/curves/smooth_surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "latest_job_worker.h"

namespace unfurl::viewer {

/// One curve to smooth, with the ticket its result comes back under.
struct CurveSmoothingItem {
  long long ticket = 0;
  SurfaceCurve jagged;
};

/// What one job smooths: the curves, on `graph` (shared with the viewer), with `options`.
struct CurveSmoothingInput {
  std::shared_ptr<const MeshGraph> graph;
  SmoothCurveOptions options;
  std::vector<CurveSmoothingItem> items;
};

/// The result for one curve: the smoothing, or why it was refused.
struct CurveSmoothingResult {
  long long ticket = 0;
  std::optional<SmoothCurveResult> smoothed;
  std::string error;  ///< the refusal's message ("" when smoothed)
};

/// What a finished job gives back: one result per item, in order, and its wall time.
struct CurveSmoothingOutcome {
  std::vector<CurveSmoothingResult> results;
  double ms = 0;
};

/// Smooths every item of `in` in turn (what a job runs; the caller's thread in tests).
CurveSmoothingOutcome run_curve_smoothing(const CurveSmoothingInput& in);

class CurveSmoothingWorker {
 public:
  CurveSmoothingWorker();
  CurveSmoothingWorker(const CurveSmoothingWorker&) = delete;
  CurveSmoothingWorker& operator=(const CurveSmoothingWorker&) = delete;
  /// Drops the queued job and waits for the running one.
  ~CurveSmoothingWorker() = default;

  /// A new ticket, never handed out before by this worker.
  long long ticket() { return ++tickets_; }
  /// Starts `input` now, or, while a job runs, queues it (replacing the input queued before, whose
  /// curves are then never smoothed).
  void request(CurveSmoothingInput input) { jobs_.request(std::move(input)); }
  /// Non-blocking: the outcome of a job that finished since the last call, if any; starts the queued
  /// input when the running job has finished.
  std::optional<CurveSmoothingOutcome> poll() { return jobs_.poll(); }
  /// Blocks until the running job finishes and returns its outcome (nullopt when none runs); the
  /// queued input, if any, starts then.
  std::optional<CurveSmoothingOutcome> wait() { return jobs_.wait_for_running(); }
  /// True while a job runs or waits in the queue.
  bool busy() const { return jobs_.busy(); }

 private:
  LatestJobWorker<CurveSmoothingInput, CurveSmoothingOutcome> jobs_;  ///< NewerRequest::waits
  long long tickets_ = 0;
};

}  // namespace unfurl::viewer
