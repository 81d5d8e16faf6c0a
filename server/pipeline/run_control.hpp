#pragma once
// Run control: what a front end holds to steer a run it started, with no I/O of its own.
// A cancellation flag the workers check between epochs (so a cancelled run stops within one
// epoch per worker) and progress observers (the CLI's terminal bar, a service job's counter).
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace glint::server {

class RunControl {
 public:
  using ProgressFn = std::function<void(std::uint64_t done, std::uint64_t total)>;

  /// Thread-safe and idempotent; may come from any thread (a signal-watching thread, an HTTP
  /// handler). Workers finish the epoch they hold, claim no more, and the run throws RunCancelled.
  void cancel() noexcept { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_relaxed); }

  /// Adds an observer; set them before the run. Called after each row, one call at a time
  /// (serialised under a mutex), with `done` non-decreasing. Keep it cheap: workers wait on it.
  void on_progress(ProgressFn fn);
  /// `done` of `total` rows finished (the scheduler calls this after each row).
  void report(std::uint64_t done, std::uint64_t total);

 private:
  std::atomic<bool> cancelled_{false};
  std::mutex mu_;
  std::vector<ProgressFn> observers_;
  std::uint64_t last_done_ = 0;  // observers see `done` non-decreasing
};

/// Thrown by the run functions when their RunControl was cancelled. The sink was aborted first,
/// so nothing that looks finished was left behind.
struct RunCancelled : std::runtime_error {
  RunCancelled() : std::runtime_error("the run was cancelled") {}
};

}  // namespace glint::server
