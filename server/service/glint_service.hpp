#pragma once
// The Glint HTTP service: the router with every v1 route, the policies every request goes
// through (bearer token, body limit, CORS, JSON errors, metrics) and the job machinery.
// Independent of the HTTP library: handle() takes and returns server/http types.
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "server/http/http_types.hpp"
#include "server/service/service_config.hpp"

namespace glint::service {

class GlintService {
 public:
  /// Opens the data directory and job store; InputError for an unusable --data-dir.
  explicit GlintService(ServiceConfig config);
  ~GlintService();
  GlintService(const GlintService&) = delete;
  GlintService& operator=(const GlintService&) = delete;

  /// Resumes stored jobs and starts the workers.
  void start();
  /// Refuses new work (readyz 503), lets running jobs finish within `grace_s`, re-queues the rest.
  void shutdown(double grace_s);
  http::HttpResponse handle(const http::HttpRequest& request);
  std::vector<std::pair<std::string, std::string>> routes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Equal-length-independent constant-time comparison (a token's bytes are never compared early-out).
bool constant_time_equal(const std::string& a, const std::string& b);

}  // namespace glint::service
