#pragma once
// The film of one render pass: per pixel and band, the sums of two independently scrambled
// replicate sample streams (samples alternate r = 0, 1), and the samples taken per pixel.
// The two replicate means of a pixel are i.i.d., so (m0 − m1)²/4 is an unbiased estimate of
// the variance of their average that keeps the QMC gain, unlike the sample variance, which
// treats stratified samples as independent (measured: ~5× too large on a mirror sphere).
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/film/frame_images.hpp"
#include "renderer/integrator/render_engine.hpp"

namespace glint::render {

class ReplicateFilm {
 public:
  ReplicateFilm(int width, int height, int bands, std::uint32_t spp);

  int width() const { return width_; }
  int height() const { return height_; }
  int pixels() const { return width_ * height_; }
  int bands() const { return bands_; }

  /// Zeroes the sums (a new pass with independent scrambles); the sample counts stay.
  void clear();
  /// The sums of pixel `pix`, laid out [band][replicate]; written by one tile only.
  double* pixel_sums(int pix) { return &sum_[static_cast<size_t>(pix) * bands_ * 2]; }
  std::uint32_t samples(int pix) const { return n_pix_[static_cast<size_t>(pix)]; }
  const std::vector<std::uint32_t>& samples() const { return n_pix_; }
  void set_samples(std::vector<std::uint32_t> n) { n_pix_ = std::move(n); }
  std::uint64_t total_samples() const;

  /// Pixel mean and variance-of-mean of band b from the two replicate sums (n/2 samples each).
  void pixel_stats(int pix, int b, double& mean, double& var) const {
    const double half = 0.5 * n_pix_[static_cast<size_t>(pix)];
    const double m0 = sum_[(static_cast<size_t>(pix) * bands_ + b) * 2] / half;
    const double m1 = sum_[(static_cast<size_t>(pix) * bands_ + b) * 2 + 1] / half;
    mean = 0.5 * (m0 + m1);
    var = 0.25 * (m0 - m1) * (m0 - m1);
  }

  /// Per band: a_pix × Σ pixel means and a_pix × √(Σ variances). Sequential, fixed order, so
  /// bit-identical for any thread count.
  std::vector<BandIntensity> estimate(double pixel_area_m2) const;

  /// Radiance, variance and sample-count images.
  void export_images(double pixel_size_m, const std::vector<std::string>& band_names, FrameImages& out) const;

 private:
  int width_, height_, bands_;
  std::vector<double> sum_;            // [pixel][band][replicate]
  std::vector<std::uint32_t> n_pix_;   // [pixel] samples of the current pass
};

}  // namespace glint::render
