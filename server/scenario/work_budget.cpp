#include "server/scenario/work_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dynamics/core/error.hpp"

namespace glint::server {
namespace {

// Sub-samples per exposure, as the pipeline chooses them (choose_exposure_samples: the body
// turns at most 2° per sub-sample, 4…256), from the scenario's initial rate when it gives one.
int exposure_samples_bound(const Scenario& s) {
  if (s.time.exposure_s <= 0.0) return 1;
  if (s.time.exposure_samples > 0) return s.time.exposure_samples;
  if (s.attitude.model == AttitudeModel::pointing) return 4;  // orbital rates (~1e-3 rad/s): the minimum
  const auto& a = s.attitude.settings;
  if (a.is_object() && a.contains("omega0_radps") && a["omega0_radps"].is_array() && a["omega0_radps"].size() == 3) {
    double w2 = 0.0;
    for (const auto& c : a["omega0_radps"])
      if (c.is_number()) w2 += c.get<double>() * c.get<double>();
    const double n = std::ceil(std::sqrt(w2) * s.time.exposure_s / (2.0 * M_PI / 180.0));
    return static_cast<int>(std::min(256.0, std::max(4.0, n)));
  }
  return 256;
}

}  // namespace

WorkEstimate estimate_work(const Scenario& s) {
  WorkEstimate w;
  w.epochs = s.time.offsets_s.size();
  w.exposure_samples = exposure_samples_bound(s);
  w.pixels = static_cast<std::uint64_t>(s.render.resolution) * static_cast<std::uint64_t>(s.render.resolution);
  w.samples_per_pixel = s.render.target_rel_noise > 0.0 ? std::max(s.render.spp, s.render.max_spp) : s.render.spp;
  w.path_samples = static_cast<double>(w.epochs) * w.exposure_samples * static_cast<double>(w.pixels) * w.samples_per_pixel;
  return w;
}

std::string describe(const WorkEstimate& w) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%llu epochs x %d sub-sample(s) x %llu pixels x %d spp = %.3g path samples",
                static_cast<unsigned long long>(w.epochs), w.exposure_samples, static_cast<unsigned long long>(w.pixels),
                w.samples_per_pixel, w.path_samples);
  return buf;
}

void check_work_budget(const WorkEstimate& w, double max_path_samples) {
  if (w.path_samples <= max_path_samples) return;
  char limit[64];
  std::snprintf(limit, sizeof limit, "%.3g", max_path_samples);
  throw InputError(ErrorCode::budget_exceeded, "/render",
                   "estimated work " + describe(w) + " exceeds the budget of " + limit +
                       " path samples (docs/limits.md); lower render.resolution, spp/max_spp or the number of epochs, "
                       "or pass --force to run it anyway");
}

}  // namespace glint::server
