#include "renderer/integrator/neyman_allocation.hpp"

#include <algorithm>
#include <cmath>

namespace glint::render {

std::optional<std::vector<std::uint32_t>> neyman_allocation(const ReplicateFilm& pilot,
                                                            const std::vector<BandIntensity>& pilot_estimate,
                                                            double pixel_area_m2, double target_rel_noise,
                                                            std::uint32_t max_spp) {
  const int W = pilot.width(), H = pilot.height(), npix = pilot.pixels(), nb = pilot.bands();
  const auto max_n = static_cast<std::uint32_t>(max_spp - (max_spp & 1));
  // per-sample relative σ of each pixel (worst band), then its 3×3 maximum
  std::vector<double> w(static_cast<size_t>(npix), 0.0), ws(static_cast<size_t>(npix), 0.0);
  for (int p = 0; p < npix; ++p)
    for (int b = 0; b < nb; ++b) {
      const double ib = pilot_estimate[static_cast<size_t>(b)].intensity_m2;
      if (!(ib > 0.0)) continue;
      double m, v;
      pilot.pixel_stats(p, b, m, v);
      w[static_cast<size_t>(p)] = std::max(w[static_cast<size_t>(p)], std::sqrt(v * pilot.samples(p)) / ib);
    }
  double wsum = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double m = 0.0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && xx < W && yy >= 0 && yy < H) m = std::max(m, w[static_cast<size_t>(yy * W + xx)]);
        }
      ws[static_cast<size_t>(y * W + x)] = m;
      wsum += m;
    }
  if (!(wsum > 0.0)) return std::nullopt;
  // σ_rel² = a² Σ w²/n with n ∝ w gives a² (Σw)²/N; 30% margin for the σ estimate's noise
  const double budget = 1.3 * std::pow(pixel_area_m2 * wsum / target_rel_noise, 2);
  std::vector<std::uint32_t> n_pix(static_cast<size_t>(npix));
  for (int p = 0; p < npix; ++p) {
    double n = std::ceil(budget * ws[static_cast<size_t>(p)] / wsum);
    n = std::min<double>(max_n, std::max(2.0, n + std::fmod(n, 2.0)));
    n_pix[static_cast<size_t>(p)] = static_cast<std::uint32_t>(n);
  }
  return n_pix;
}

}  // namespace glint::render
