#pragma once
// Work a request asks for, in path samples (epochs × pixels × samples per pixel × exposure
// sub-samples), compared with the server's budget before anything runs. An upper bound:
// adaptive noise targets count max_spp, automatic exposure sub-sampling its maximum (256).
#include <string>

#include "server/scenario/scenario.hpp"

namespace glint::service {

double scenario_work_samples(const server::Scenario& scenario);
/// ApiError 422 "work_budget_exceeded" naming the limit and the cost when cost > limit.
void check_work_budget(double cost, double limit, const std::string& what, const std::string& flag);

}  // namespace glint::service
