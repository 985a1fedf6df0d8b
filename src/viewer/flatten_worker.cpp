#include "flatten_worker.h"

#include <exception>

#include "core/error.h"

namespace unfurl::viewer {

namespace {

// One job: the flattening, its error as one line, or that it was cancelled.
FlattenOutcome flatten_outcome(const FlattenInput& in, Progress& progress) {
  FlattenOutcome o;
  try {
    o.output = run_flatten_job(in, &progress);
  } catch (const Cancelled&) {
    o.cancelled = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

}  // namespace

FlattenWorker::FlattenWorker() : jobs_(flatten_outcome, NewerRequest::cancels_running) {}

}  // namespace unfurl::viewer
