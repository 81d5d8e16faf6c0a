#include "server/service/work_budget.hpp"

#include <cstdio>

#include "server/service/api_error.hpp"

namespace glint::service {

double scenario_work_samples(const server::Scenario& sc) {
  const double epochs = static_cast<double>(sc.time.offsets_s.size());
  const double pixels = static_cast<double>(sc.render.resolution) * sc.render.resolution;
  const double spp = sc.render.target_rel_noise > 0 ? sc.render.max_spp : sc.render.spp;
  const double sub = sc.time.exposure_s <= 0 ? 1.0 : sc.time.exposure_samples > 0 ? sc.time.exposure_samples : 256.0;
  const double frames = sc.outputs.frames_every > 0 ? 1.0 + 1.0 / sc.outputs.frames_every : 1.0;
  return epochs * pixels * spp * sub * frames;
}

void check_work_budget(double cost, double limit, const std::string& what, const std::string& flag) {
  if (cost <= limit) return;
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "%s costs %.4g path samples, over this server's limit of %.4g (%s); use fewer epochs, a lower "
                "resolution or fewer samples per pixel, or split the work",
                what.c_str(), cost, limit, flag.c_str());
  throw ApiError(422, "work_budget_exceeded", msg, "");
}

}  // namespace glint::service
