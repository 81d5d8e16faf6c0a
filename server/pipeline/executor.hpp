#pragma once
// One process-wide pool of worker threads that every run uses, so N concurrent runs (service
// jobs, survey curves) share a bounded number of threads instead of starting N × cores.
// A run asks for k workers: the calling thread is one, up to k − 1 more come from the pool
// when its threads are free. Copies the pool has not started by the time the caller's copy
// returns are withdrawn, so a run never waits for another run's work to free a thread.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace glint::server {

class Executor {
 public:
  /// The process-wide pool: one thread per hardware thread (at least 1), started on first use.
  static Executor& shared();

  explicit Executor(int threads);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }

  /// Runs `worker` on the calling thread and on up to `copies` − 1 pool threads (fewer if the
  /// pool is smaller or busy); returns when every copy that started has returned. `worker`
  /// must be safe to run concurrently and must not assume any other copy runs (the calling
  /// thread's copy alone must finish the work). The first exception of a copy is rethrown.
  void run_workers(int copies, const std::function<void()>& worker);

 private:
  struct Group;
  struct Task {
    Group* group;
    const std::function<void()>* fn;
  };
  void loop();

  std::mutex mu_;
  std::condition_variable work_;
  std::deque<Task> queue_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace glint::server
