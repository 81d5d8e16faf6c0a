#include "server/output/ordered_workers.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "dynamics/core/error.hpp"

namespace glint::server {

void compute_rows_ordered(std::uint64_t n, int threads, LightCurveWriter& writer,
                          const std::function<LightCurveRow(std::uint64_t)>& compute, Progress* progress) {
  if (threads < 1) throw InternalError("compute_rows_ordered: threads must be >= 1");
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mu;

  auto worker = [&] {
    try {
      for (std::uint64_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
        writer.wait_for_slot(i);
        if (failed.load(std::memory_order_relaxed)) break;
        LightCurveRow row = compute(i);
        row.index = i;
        writer.push(std::move(row));
        if (progress) progress->tick();
      }
    } catch (...) {
      {
        std::lock_guard<std::mutex> lk(error_mu);
        if (!first_error) first_error = std::current_exception();
      }
      failed.store(true);
      writer.abort();  // wake workers waiting for a slot the failed row will never free
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();  // the calling thread works too
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace glint::server
