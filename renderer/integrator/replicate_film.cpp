#include "renderer/integrator/replicate_film.hpp"

#include <algorithm>
#include <cmath>

namespace glint::render {

ReplicateFilm::ReplicateFilm(int width, int height, int bands, std::uint32_t spp)
    : width_(width), height_(height), bands_(bands),
      sum_(static_cast<size_t>(width) * height * bands * 2, 0.0),
      n_pix_(static_cast<size_t>(width) * height, spp) {}

void ReplicateFilm::clear() { std::fill(sum_.begin(), sum_.end(), 0.0); }

std::uint64_t ReplicateFilm::total_samples() const {
  std::uint64_t n = 0;
  for (auto s : n_pix_) n += s;
  return n;
}

std::vector<BandIntensity> ReplicateFilm::estimate(double pixel_area_m2) const {
  const std::uint64_t paths = total_samples();
  std::vector<BandIntensity> out(static_cast<size_t>(bands_));
  for (int b = 0; b < bands_; ++b) {
    double total = 0.0, var = 0.0;
    for (int p = 0; p < pixels(); ++p) {
      double m, v;
      pixel_stats(p, b, m, v);
      total += m;
      var += v;
    }
    out[static_cast<size_t>(b)] = {pixel_area_m2 * total, pixel_area_m2 * std::sqrt(var), paths};
  }
  return out;
}

void ReplicateFilm::export_images(double pixel_size_m, const std::vector<std::string>& band_names,
                                  FrameImages& out) const {
  const auto npix = static_cast<size_t>(pixels());
  out.width = width_;
  out.height = height_;
  out.pixel_size_m = pixel_size_m;
  out.bands = band_names;
  out.radiance.assign(static_cast<size_t>(bands_), std::vector<float>(npix));
  out.variance.assign(static_cast<size_t>(bands_), std::vector<float>(npix));
  out.samples = n_pix_;
  for (int b = 0; b < bands_; ++b)
    for (int p = 0; p < pixels(); ++p) {
      double m, v;
      pixel_stats(p, b, m, v);
      out.radiance[static_cast<size_t>(b)][static_cast<size_t>(p)] = static_cast<float>(m);
      out.variance[static_cast<size_t>(b)][static_cast<size_t>(p)] = static_cast<float>(v);
    }
}

}  // namespace glint::render
