#include "server/service/metrics.hpp"

#include <sstream>

#include "dynamics/util/format_number.hpp"

namespace glint::service {

void Metrics::count_request(const std::string& method, const std::string& route, int status) {
  std::lock_guard<std::mutex> lk(mu_);
  ++requests_[{method, route, status}];
}

void Metrics::observe_compute(const std::string& kind, double seconds) {
  std::lock_guard<std::mutex> lk(mu_);
  Histogram& h = compute_[kind];
  for (std::size_t i = 0; i < kBuckets.size(); ++i)
    if (seconds <= kBuckets[i]) ++h.le[i];
  ++h.count;
  h.sum += seconds;
}

std::string Metrics::text() const {
  std::lock_guard<std::mutex> lk(mu_);
  std::ostringstream o;
  o << "# HELP glint_http_requests_total HTTP requests answered, by method, route template and status.\n"
       "# TYPE glint_http_requests_total counter\n";
  for (const auto& [key, n] : requests_)
    o << "glint_http_requests_total{method=\"" << std::get<0>(key) << "\",route=\"" << std::get<1>(key)
      << "\",status=\"" << std::get<2>(key) << "\"} " << n << "\n";
  o << "# HELP glint_compute_seconds Seconds spent computing, by kind (render, table, lightcurve).\n"
       "# TYPE glint_compute_seconds histogram\n";
  for (const auto& [kind, h] : compute_) {
    for (std::size_t i = 0; i < kBuckets.size(); ++i)
      o << "glint_compute_seconds_bucket{kind=\"" << kind << "\",le=\"" << format_g(kBuckets[i], 9)
        << "\"} " << h.le[i] << "\n";
    o << "glint_compute_seconds_bucket{kind=\"" << kind << "\",le=\"+Inf\"} " << h.count << "\n";
    o << "glint_compute_seconds_sum{kind=\"" << kind << "\"} " << format_g(h.sum, 9) << "\n";
    o << "glint_compute_seconds_count{kind=\"" << kind << "\"} " << h.count << "\n";
  }
  return o.str();
}

}  // namespace glint::service
