#include "server/pipeline/run_control.hpp"

#include <algorithm>

namespace glint::server {

void RunControl::on_progress(ProgressFn fn) {
  std::lock_guard<std::mutex> lk(mu_);
  observers_.push_back(std::move(fn));
}

void RunControl::report(std::uint64_t done, std::uint64_t total) {
  std::lock_guard<std::mutex> lk(mu_);
  // Workers finish rows concurrently: a report may arrive after a larger one.
  last_done_ = std::max(last_done_, done);
  for (const auto& fn : observers_) fn(last_done_, total);
}

}  // namespace glint::server
