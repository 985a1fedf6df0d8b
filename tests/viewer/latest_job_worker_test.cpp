// The viewer's one-job worker (src/viewer/latest_job_worker.h) with jobs held at a gate the test
// opens, so that which job runs, which waits and which is replaced is decided by the test alone.
#include "latest_job_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace unfurl::viewer {
namespace {

/// What a job gives back: its input, and whether it saw its cancel flag.
struct Done {
  int input = 0;
  bool cancelled = false;
};

/// Jobs that start, record their input, report half their work done, then wait until the gate opens
/// or their cancel flag is raised.
struct GatedJobs {
  std::promise<void> gate;
  std::shared_future<void> open = gate.get_future().share();
  std::mutex m;
  std::vector<int> started;
  std::vector<Done> finished;  ///< every job's outcome, handed back or not
  std::atomic<int> running{0};

  LatestJobWorker<int, Done>::Job job() {
    return [this](const int& in, Progress& p) {
      ++running;
      {
        std::lock_guard<std::mutex> lock(m);
        started.push_back(in);
      }
      p.fraction = 0.5;
      Done d{in, false};
      while (open.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
        if (p.cancel) {
          d.cancelled = true;
          break;
        }
      }
      {
        std::lock_guard<std::mutex> lock(m);
        finished.push_back(d);
      }
      --running;
      return d;
    };
  }
  std::vector<int> started_inputs() {
    std::lock_guard<std::mutex> lock(m);
    return started;
  }
  // Waits until `n` jobs have started (each job records itself first).
  void until_started(std::size_t n) {
    while (started_inputs().size() < n) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
};

TEST(LatestJobWorker, UnderWaitsTheRunningJobFinishesAndOnlyTheLastQueuedInputRunsAfterIt) {
  GatedJobs jobs;
  LatestJobWorker<int, Done> w(jobs.job(), NewerRequest::waits);
  w.request(1);
  jobs.until_started(1);
  w.request(2);
  w.request(3);  // replaces 2, which never runs
  EXPECT_TRUE(w.busy());
  EXPECT_FALSE(w.poll());  // 1 is held at the gate: nothing finished
  jobs.gate.set_value();
  const std::optional<Done> first = w.wait_for_running();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->input, 1);
  EXPECT_FALSE(first->cancelled);
  EXPECT_TRUE(w.busy());  // 3 started when 1 was handed back
  const std::optional<Done> second = w.wait_for_running();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->input, 3);
  EXPECT_FALSE(w.busy());
  EXPECT_FALSE(w.wait_for_running());
  EXPECT_EQ(jobs.started_inputs(), (std::vector<int>{1, 3}));
}

TEST(LatestJobWorker, UnderCancelsRunningANewerRequestCancelsTheJobAndDropsItsOutcome) {
  GatedJobs jobs;
  LatestJobWorker<int, Done> w(jobs.job(), NewerRequest::cancels_running);
  w.request(1);
  jobs.until_started(1);
  w.request(2);
  w.request(3);
  // 1 stops at its cancel flag (the gate is shut); its outcome is dropped, 3 runs, 2 never does.
  while (jobs.started_inputs().size() < 2) {
    EXPECT_FALSE(w.poll());  // 1 is dropped when it has stopped, and 3 is held at the gate
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  jobs.gate.set_value();
  const std::optional<Done> last = w.wait_until_idle();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->input, 3);
  EXPECT_FALSE(last->cancelled);
  EXPECT_FALSE(w.busy());
  EXPECT_FALSE(w.poll());
  EXPECT_EQ(jobs.started_inputs(), (std::vector<int>{1, 3}));
  ASSERT_EQ(jobs.finished.size(), 2u);
  EXPECT_EQ(jobs.finished[0].input, 1);
  EXPECT_TRUE(jobs.finished[0].cancelled);
}

TEST(LatestJobWorker, CancelDropsTheQueuedInputAndHandsBackTheCancelledJob) {
  GatedJobs jobs;
  LatestJobWorker<int, Done> w(jobs.job(), NewerRequest::waits);
  w.request(1);
  jobs.until_started(1);
  w.request(2);
  w.cancel();
  const std::optional<Done> o = w.wait_until_idle();
  ASSERT_TRUE(o);
  EXPECT_EQ(o->input, 1);
  EXPECT_TRUE(o->cancelled);
  EXPECT_EQ(jobs.started_inputs(), (std::vector<int>{1}));
}

TEST(LatestJobWorker, FractionIsTheRunningJobsShareAndZeroWhenIdle) {
  GatedJobs jobs;
  LatestJobWorker<int, Done> w(jobs.job(), NewerRequest::waits);
  EXPECT_EQ(w.fraction(), 0.0);
  w.request(1);
  jobs.until_started(1);
  while (w.fraction() != 0.5) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  jobs.gate.set_value();
  ASSERT_TRUE(w.wait_until_idle());
  EXPECT_EQ(w.fraction(), 0.0);
}

TEST(LatestJobWorker, DestroyingItCancelsTheRunningJobAndWaitsForIt) {
  GatedJobs jobs;  // the gate is never opened: only the cancel flag ends the job
  {
    LatestJobWorker<int, Done> w(jobs.job(), NewerRequest::waits);
    w.request(1);
    jobs.until_started(1);
    w.request(2);
  }
  EXPECT_EQ(jobs.running.load(), 0);
  EXPECT_EQ(jobs.started_inputs(), (std::vector<int>{1}));
}

}  // namespace
}  // namespace unfurl::viewer
