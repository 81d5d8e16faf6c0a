#pragma once
// Counters for GET /metrics (Prometheus text format 0.0.4): requests by route and status, and
// a histogram of seconds spent computing (renders, tables, light-curve jobs). Job counts and
// queue length are read from their owners when the page is built.
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace glint::service {

class Metrics {
 public:
  void count_request(const std::string& method, const std::string& route, int status);
  void observe_compute(const std::string& kind, double seconds);
  /// The counters and histograms as Prometheus text (no trailing gauges).
  std::string text() const;

  static constexpr std::array<double, 10> kBuckets{0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 5, 30, 300};

 private:
  struct Histogram {
    std::array<std::uint64_t, kBuckets.size()> le{};
    std::uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mu_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> compute_;
};

}  // namespace glint::service
