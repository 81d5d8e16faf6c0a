#pragma once
// The compute cost of a scenario, estimated before anything runs (issue #11, item 13), so a
// front end can print it (`glint validate`) and refuse absurd runs unless forced (`glint
// simulate --force`). The HTTP service reuses check_work_budget with its own limit.
//
// Unit: path samples = epochs × exposure sub-samples × pixels × samples per pixel (the most a
// pixel may take: spp, or max_spp with a noise target). One path sample is one camera ray
// traced to max_depth bounces, carrying every band. docs/limits.md has the limits and rates.
#include <cstdint>
#include <string>

#include "server/scenario/scenario.hpp"

namespace glint::server {

struct WorkEstimate {
  std::uint64_t epochs = 0;
  int exposure_samples = 1;        ///< per epoch (an upper bound when automatic and ω0 unknown)
  std::uint64_t pixels = 0;        ///< per image (resolution²)
  int samples_per_pixel = 0;       ///< worst case
  double path_samples = 0.0;       ///< product of the above
};

/// Default refusal threshold: 1e12 path samples (~days on a workstation at ~1e7 samples/s).
inline constexpr double kDefaultMaxPathSamples = 1e12;

WorkEstimate estimate_work(const Scenario& scenario);
/// One line for people: "7 epochs x 1 sub-sample x 256 pixels x 4 spp = 7.17e+03 path samples".
std::string describe(const WorkEstimate& w);
/// InputError(ErrorCode::budget_exceeded, "/render", …) when path_samples > max_path_samples.
void check_work_budget(const WorkEstimate& w, double max_path_samples = kDefaultMaxPathSamples);

}  // namespace glint::server
