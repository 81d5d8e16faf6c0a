#pragma once
// Per-band values. Each photometric band is one channel of a fixed-width vector so the hot
// loop has no allocation and no branches on the band count; unused lanes stay zero.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace glint::render {

/// Bands a material may specify, in this fixed order (Johnson–Cousins, SDSS, unfiltered).
inline const std::array<std::string, 10>& known_band_names() {
  static const std::array<std::string, 10> names{"U", "B", "V", "R", "I", "g", "r", "i", "z", "clear"};
  return names;
}
constexpr int kMaxBands = 10;

/// Index of `name` in known_band_names(), -1 if unknown.
inline int band_index(const std::string& name) {
  const auto& n = known_band_names();
  auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : static_cast<int>(it - n.begin());
}

/// Lanes of a Spectrum: kMaxBands rounded up to whole 4-float SIMD registers, so each
/// operation is three packed instructions instead of a loop with a scalar tail.
constexpr int kSpectrumLanes = (kMaxBands + 3) / 4 * 4;

struct alignas(16) Spectrum {
  std::array<float, kSpectrumLanes> c{};

  Spectrum() = default;
  explicit Spectrum(float v) { c.fill(v); }

  float& operator[](int i) { return c[static_cast<size_t>(i)]; }
  float operator[](int i) const { return c[static_cast<size_t>(i)]; }

  Spectrum& operator+=(const Spectrum& o) { for (int i = 0; i < kSpectrumLanes; ++i) c[i] += o.c[i]; return *this; }
  Spectrum& operator*=(const Spectrum& o) { for (int i = 0; i < kSpectrumLanes; ++i) c[i] *= o.c[i]; return *this; }
  Spectrum& operator*=(float s) { for (auto& v : c) v *= s; return *this; }
  friend Spectrum operator+(Spectrum a, const Spectrum& b) { return a += b; }
  friend Spectrum operator*(Spectrum a, const Spectrum& b) { return a *= b; }
  friend Spectrum operator*(Spectrum a, float s) { return a *= s; }
  friend Spectrum operator*(float s, Spectrum a) { return a *= s; }

  float max_value() const { return *std::max_element(c.begin(), c.end()); }
  float sum() const { float s = 0; for (float v : c) s += v; return s; }
  bool is_black() const { for (float v : c) if (v != 0.0f) return false; return true; }
};

}  // namespace glint::render
