#include "flatten_worker.h"

#include <chrono>
#include <exception>
#include <utility>

#include "core/error.h"

namespace unfurl::viewer {

FlattenWorker::~FlattenWorker() {
  queued_.reset();
  if (progress_) progress_->cancel = true;
  if (running_.valid()) running_.wait();
}

void FlattenWorker::launch(FlattenInput input) {
  progress_ = std::make_shared<Progress>();
  superseded_ = false;
  running_ = std::async(std::launch::async, [in = std::move(input), progress = progress_]() {
    FlattenOutcome o;
    try {
      o.output = run_flatten_job(in, progress.get());
    } catch (const Cancelled&) {
      o.cancelled = true;
    } catch (const std::exception& e) {
      o.error = e.what();
    }
    return o;
  });
}

void FlattenWorker::request(FlattenInput input) {
  if (!running_.valid()) {
    launch(std::move(input));
    return;
  }
  queued_ = std::move(input);
  superseded_ = true;
  progress_->cancel = true;
}

void FlattenWorker::cancel() {
  queued_.reset();
  superseded_ = false;
  if (progress_) progress_->cancel = true;
}

std::optional<FlattenOutcome> FlattenWorker::poll() {
  if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    FlattenOutcome o = running_.get();
    const bool drop = superseded_;
    if (queued_) {
      FlattenInput next = std::move(*queued_);
      queued_.reset();
      launch(std::move(next));
    } else {
      progress_.reset();
    }
    if (!drop) return o;
  } else if (!running_.valid() && queued_) {
    FlattenInput next = std::move(*queued_);
    queued_.reset();
    launch(std::move(next));
  }
  return std::nullopt;
}

std::optional<FlattenOutcome> FlattenWorker::wait() {
  std::optional<FlattenOutcome> last;
  while (busy()) {
    if (running_.valid()) running_.wait();
    if (auto o = poll()) last = std::move(o);
  }
  return last;
}

}  // namespace unfurl::viewer
