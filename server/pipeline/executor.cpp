#include "server/pipeline/executor.hpp"

#include <algorithm>
#include <exception>

namespace glint::server {

struct Executor::Group {
  int queued = 0;   // copies in the queue (guarded by Executor::mu_)
  int running = 0;  // copies on pool threads (guarded by Executor::mu_)
  std::condition_variable idle;
  std::exception_ptr error;
};

Executor& Executor::shared() {
  static Executor pool(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  return pool;
}

Executor::Executor(int threads) {
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { loop(); });
}

Executor::~Executor() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    stop_ = true;
  }
  work_.notify_all();
  for (auto& t : threads_) t.join();
}

void Executor::loop() {
  std::unique_lock<std::mutex> lk(mu_);
  for (;;) {
    work_.wait(lk, [&] { return stop_ || !queue_.empty(); });
    if (stop_ && queue_.empty()) return;
    Task task = queue_.front();
    queue_.pop_front();
    --task.group->queued;
    ++task.group->running;
    lk.unlock();
    std::exception_ptr error;
    try {
      (*task.fn)();
    } catch (...) {
      error = std::current_exception();
    }
    lk.lock();
    if (error && !task.group->error) task.group->error = error;
    if (--task.group->running == 0 && task.group->queued == 0) task.group->idle.notify_all();
  }
}

void Executor::run_workers(int copies, const std::function<void()>& worker) {
  Group group;
  const int extra = std::min(copies - 1, size());
  if (extra > 0) {
    std::lock_guard<std::mutex> lk(mu_);
    for (int k = 0; k < extra; ++k) queue_.push_back({&group, &worker});
    group.queued = extra;
  }
  if (extra > 0) work_.notify_all();
  std::exception_ptr error;
  try {
    worker();
  } catch (...) {
    error = std::current_exception();
  }
  {
    std::unique_lock<std::mutex> lk(mu_);
    // Withdraw the copies no pool thread has taken: the caller's copy found no more work.
    queue_.erase(std::remove_if(queue_.begin(), queue_.end(), [&](const Task& t) { return t.group == &group; }),
                 queue_.end());
    group.queued = 0;
    group.idle.wait(lk, [&] { return group.running == 0; });
    if (!error) error = group.error;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace glint::server
