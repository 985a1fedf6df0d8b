#pragma once
/// Runs flatten jobs (flatten_job.h) on a worker thread so that the UI never waits: one job at a
/// time, each owning copies of its inputs; a newer request cancels the running one (through the
/// core's Progress hook) and starts when it has stopped (latest_job_worker.h). No GL, no ImGui.
#include <optional>
#include <string>
#include <utility>

#include "flatten_job.h"
#include "latest_job_worker.h"

namespace unfurl::viewer {

/// What a finished job gives back: its output, or the one-line error, or that it was cancelled.
struct FlattenOutcome {
  std::optional<FlattenOutput> output;
  std::string error;
  bool cancelled = false;
};

class FlattenWorker {
 public:
  FlattenWorker();
  FlattenWorker(const FlattenWorker&) = delete;
  FlattenWorker& operator=(const FlattenWorker&) = delete;
  /// Cancels a running job and waits for it.
  ~FlattenWorker() = default;

  /// Starts `input` now, or, while a job runs, cancels that one and queues `input` (replacing any
  /// input queued before).
  void request(FlattenInput input) { jobs_.request(std::move(input)); }
  /// Cancels the running job and drops the queued one; poll() then reports the cancellation.
  void cancel() { jobs_.cancel(); }
  /// Non-blocking: the outcome of the latest finished job that was not superseded, if one finished
  /// since the last call; starts the queued input when the running job has stopped.
  std::optional<FlattenOutcome> poll() { return jobs_.poll(); }
  /// Blocks until no job is running or queued and returns the last outcome (tests, scripted runs).
  std::optional<FlattenOutcome> wait() { return jobs_.wait_until_idle(); }
  /// True while a job runs or waits in the queue.
  bool busy() const { return jobs_.busy(); }
  /// Share of the running job done, 0..1 (0 when idle).
  double fraction() const { return jobs_.fraction(); }

 private:
  LatestJobWorker<FlattenInput, FlattenOutcome> jobs_;  ///< NewerRequest::cancels_running
};

}  // namespace unfurl::viewer
