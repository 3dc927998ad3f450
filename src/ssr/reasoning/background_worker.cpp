// SPDX-License-Identifier: Apache-2.0
#include "ssr/reasoning/background_worker.hpp"

#include <utility>

namespace ssr::reasoning {

BackgroundWorker::~BackgroundWorker() { shutdown(); }

bool BackgroundWorker::post(std::function<void()> job) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return false;
    queue_.push_back(std::move(job));
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  wake_.notify_one();
  return true;
}

void BackgroundWorker::shutdown() {
  std::deque<std::function<void()>> dropped;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    dropped.swap(queue_);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  // `dropped` is destroyed here, outside the lock: a job's captures may run destructors.
}

std::size_t BackgroundWorker::backlog() const {
  std::lock_guard lock(mutex_);
  return queue_.size() + (running_job_ ? 1 : 0);
}

std::int64_t BackgroundWorker::failed_jobs() const {
  std::lock_guard lock(mutex_);
  return failed_jobs_;
}

void BackgroundWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    std::function<void()> job = std::move(queue_.front());
    queue_.pop_front();
    running_job_ = true;
    lock.unlock();
    bool threw = false;
    try {
      job();
    } catch (...) {
      threw = true;
    }
    job = nullptr;  // release the captures before taking the lock again
    lock.lock();
    running_job_ = false;
    if (threw) ++failed_jobs_;
  }
}

}  // namespace ssr::reasoning
