#pragma once
/// One job at a time on a worker thread with at most one input queued behind it, so that the UI never
/// waits: the pattern of the viewer's workers (flatten_worker.h, curve_smoothing_worker.h). Each job
/// owns its input and a Progress hook of its own; a request while a job runs queues its input,
/// replacing any queued before, and NewerRequest says what becomes of the running job. No GL, no ImGui.
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <utility>

#include "core/flatten/progress.h"

namespace unfurl::viewer {

/// What a request does to the job running when it comes.
enum class NewerRequest {
  cancels_running,  ///< raises the running job's cancel flag and drops its outcome
  waits,            ///< lets the running job finish; its outcome is still handed back
};

template <class Input, class Outcome>
class LatestJobWorker {
 public:
  /// The job, run on the worker thread: its input and its Progress hook (cancel, fraction).
  using Job = std::function<Outcome(const Input&, Progress&)>;

  LatestJobWorker(Job job, NewerRequest newer) : job_(std::move(job)), newer_(newer) {}
  LatestJobWorker(const LatestJobWorker&) = delete;
  LatestJobWorker& operator=(const LatestJobWorker&) = delete;
  /// Drops the queued input, raises the running job's cancel flag and waits for it.
  ~LatestJobWorker() {
    queued_.reset();
    if (progress_) progress_->cancel = true;
    if (running_.valid()) running_.wait();
  }

  /// Starts `input` now, or, while a job runs, queues it (replacing the input queued before, which
  /// then never runs); with NewerRequest::cancels_running the running job is cancelled and its
  /// outcome dropped.
  void request(Input input) {
    if (!running_.valid()) {
      launch(std::move(input));
      return;
    }
    queued_ = std::move(input);
    if (newer_ == NewerRequest::cancels_running) {
      superseded_ = true;
      progress_->cancel = true;
    }
  }
  /// Raises the running job's cancel flag and drops the queued input; the running job's outcome
  /// (the cancellation, when the job honours it) is still handed back.
  void cancel() {
    queued_.reset();
    superseded_ = false;
    if (progress_) progress_->cancel = true;
  }
  /// Non-blocking: the outcome of a job that finished since the last call and was not superseded, if
  /// any; starts the queued input when the running job has finished.
  std::optional<Outcome> poll() {
    if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      Outcome o = running_.get();
      const bool drop = superseded_;
      if (queued_) {
        launch_queued();
      } else {
        progress_.reset();
      }
      if (!drop) return o;
    } else if (!running_.valid() && queued_) {
      launch_queued();
    }
    return std::nullopt;
  }
  /// Blocks until the running job (or, when idle, the queued one) finishes and returns what poll()
  /// then gives (nullopt when nothing ran or its outcome was superseded); the queued input, if any,
  /// starts then.
  std::optional<Outcome> wait_for_running() {
    if (!running_.valid() && queued_) poll();  // start the queued one
    if (!running_.valid()) return std::nullopt;
    running_.wait();
    return poll();
  }
  /// Blocks until no job runs or waits in the queue and returns the last outcome handed back.
  std::optional<Outcome> wait_until_idle() {
    std::optional<Outcome> last;
    while (busy())
      if (std::optional<Outcome> o = wait_for_running()) last = std::move(o);
    return last;
  }
  /// True while a job runs or waits in the queue.
  bool busy() const { return running_.valid() || queued_.has_value(); }
  /// Share of the running job done, 0..1, as the job reports it (0 when idle).
  double fraction() const { return progress_ ? progress_->fraction.load() : 0.0; }

 private:
  void launch(Input input) {
    progress_ = std::make_shared<Progress>();
    superseded_ = false;
    running_ = std::async(std::launch::async,
                          [job = job_, in = std::move(input), progress = progress_]() { return job(in, *progress); });
  }
  void launch_queued() {
    Input next = std::move(*queued_);
    queued_.reset();
    launch(std::move(next));
  }

  Job job_;
  NewerRequest newer_;
  std::future<Outcome> running_;
  std::shared_ptr<Progress> progress_;
  std::optional<Input> queued_;
  bool superseded_ = false;  ///< the running job was cancelled for a queued one: drop its outcome
};

}  // namespace unfurl::viewer
