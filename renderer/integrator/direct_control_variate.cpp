#include "renderer/integrator/direct_control_variate.hpp"

#include "renderer/integrator/visible_regions.hpp"

#include <utility>
#include <vector>

namespace glint::render {

void DirectControlVariate::set(int part, std::vector<VertexValues> values, const ProjectedArea& area) {
  const auto p = static_cast<size_t>(part);
  std::array<double, kMaxBands>& sum = integral_m2_[p];
  sum.fill(0.0);
  for (size_t i = 0; i < values.size(); ++i) {
    const VisibleRegions::Triangle& t = area.regions().triangle(part, i);
    const double a = area.facing_area_m2(part, i) * 2.0 * t.lit;  // (lit: area in triangle units, ½ all)
    if (!(a > 0.0)) continue;
    const double w1 = t.lit_centroid.x(), w2 = t.lit_centroid.y(), w0 = 1.0 - w1 - w2;
    for (int b = 0; b < kMaxBands; ++b)
      sum[b] += a * (w0 * values[i][0][b] + w1 * values[i][1][b] + w2 * values[i][2][b]);
  }
  values_[p] = std::move(values);
}

}  // namespace glint::render
