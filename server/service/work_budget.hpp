#pragma once
// The service's per-request work budget. The cost is the one estimate every front end uses
// (server/scenario/work_budget.hpp: epochs × exposure sub-samples × pixels × samples per
// pixel); the service only compares it with its own limit (--max-work-samples,
// --max-render-samples) and answers 422 instead of the CLI's --force advice.
#include <string>

#include "server/scenario/work_budget.hpp"

namespace glint::service {

/// ApiError 422 "work_budget_exceeded" naming the limit, its flag and the request's cost
/// (with its factors) when w.path_samples > limit.
void check_work_budget(const server::WorkEstimate& w, double limit, const std::string& what, const std::string& flag);

/// The estimate of one frame of `pixels` pixels at `samples_per_pixel` (POST /v1/render by model).
server::WorkEstimate frame_work(int resolution, int samples_per_pixel);

}  // namespace glint::service
