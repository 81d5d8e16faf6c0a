#pragma once
// Adaptive sampling's allocation: how many samples each pixel gets in the final pass, from a
// pilot pass. Neyman allocation: n_p ∝ the pixel's per-sample σ (relative to the band total,
// worst band), σ taken as its 3×3 neighbourhood maximum, with a total sized to reach the
// target relative 1σ, each n_p even and within [2, max_spp].
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/integrator/replicate_film.hpp"

namespace glint::render {

/// Samples per pixel for the next pass, or nothing when the pilot saw no variance at all.
std::optional<std::vector<std::uint32_t>> neyman_allocation(const ReplicateFilm& pilot,
                                                            const std::vector<BandIntensity>& pilot_estimate,
                                                            double pixel_area_m2, double target_rel_noise,
                                                            std::uint32_t max_spp);

}  // namespace glint::render
