#include "dynamics/core/error.hpp"
#include "server/pipeline/ordered_workers.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>

namespace glint::server {

void compute_rows_ordered(std::uint64_t n, int workers, RowSink& sink,
                          const std::function<LightCurveRow(std::uint64_t)>& compute, RunControl* control,
                          Executor* executor) {
  if (workers < 1) throw InternalError("compute_rows_ordered: workers must be >= 1");
  std::atomic<std::uint64_t> next{0}, done{0};
  std::atomic<bool> stop{false}, aborted{false};
  std::exception_ptr first_error;
  std::mutex error_mu;
  auto halted = [&] { return stop.load(std::memory_order_relaxed) || (control && control->cancelled()); };

  const std::function<void()> worker = [&] {
    try {
      for (std::uint64_t i; !halted() && (i = next.fetch_add(1)) < n;) {
        sink.wait_for_slot(i);
        if (halted()) break;
        LightCurveRow row = compute(i);
        row.index = i;
        sink.push(std::move(row));
        const std::uint64_t d = done.fetch_add(1) + 1;
        if (control) control->report(d, n);
      }
    } catch (...) {
      {
        std::lock_guard<std::mutex> lk(error_mu);
        if (!first_error) first_error = std::current_exception();
      }
      stop.store(true);
    }
    // Wake workers waiting for a slot that a stopped worker's row will never free.
    if (halted() && done.load() < n) {
      aborted.store(true);
      sink.abort();
    }
  };
  (executor ? *executor : Executor::shared()).run_workers(workers, worker);
  if (first_error) std::rethrow_exception(first_error);
  if (aborted.load() || done.load() < n) {  // only a cancellation stops the workers without an error
    sink.abort();
    throw RunCancelled();
  }
}

}  // namespace glint::server
