// SPDX-License-Identifier: Apache-2.0
#pragma once
// One worker thread that runs jobs in the order they were posted, so that an LLM request made
// during a planning cycle runs beside the cycle instead of inside it. The thread starts with the
// first post(), so a reasoner that never posts (kb, sync mode) never owns a thread.
// Shutdown (the destructor) drops the jobs not yet started and joins the thread; a job must
// therefore end on its own: an LLM request ends by its deadline, or at once once cancelled.
// Jobs must not throw (one that does is caught and counted, never terminates the process).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace ssr::reasoning {

class BackgroundWorker {
 public:
  BackgroundWorker() = default;
  BackgroundWorker(const BackgroundWorker&) = delete;
  BackgroundWorker& operator=(const BackgroundWorker&) = delete;
  ~BackgroundWorker();

  /// Queues `job`; false (and `job` dropped) once shutdown has begun.
  bool post(std::function<void()> job);
  /// Drops the queued jobs and joins; the running job, if any, finishes first. Idempotent.
  void shutdown();

  /// Jobs queued or running right now.
  std::size_t backlog() const;
  /// Jobs that threw (a bug in the job; counted so tests can see it).
  std::int64_t failed_jobs() const;

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool running_job_ = false;
  bool stopping_ = false;
  std::int64_t failed_jobs_ = 0;
  std::thread thread_;
};

}  // namespace ssr::reasoning
