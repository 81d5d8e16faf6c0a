#include "server/service/work_budget.hpp"

#include <cstdio>

#include "server/service/api_error.hpp"

namespace glint::service {

void check_work_budget(const server::WorkEstimate& w, double limit, const std::string& what, const std::string& flag) {
  if (w.path_samples <= limit) return;
  char msg[600];
  std::snprintf(msg, sizeof msg,
                "%s costs %.4g path samples (%s), over this server's limit of %.4g (%s); use fewer epochs, a lower "
                "resolution or fewer samples per pixel, or split the work",
                what.c_str(), w.path_samples, server::describe(w).c_str(), limit, flag.c_str());
  throw ApiError(422, "work_budget_exceeded", msg, "");
}

server::WorkEstimate frame_work(int resolution, int samples_per_pixel) {
  server::WorkEstimate w;
  w.epochs = 1;
  w.exposure_samples = 1;
  w.pixels = static_cast<std::uint64_t>(resolution) * static_cast<std::uint64_t>(resolution);
  w.samples_per_pixel = samples_per_pixel;
  w.path_samples = static_cast<double>(w.pixels) * samples_per_pixel;
  return w;
}

}  // namespace glint::service
