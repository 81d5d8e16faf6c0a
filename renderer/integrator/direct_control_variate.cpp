#include "renderer/integrator/direct_control_variate.hpp"

#include <utility>
#include <vector>

namespace glint::render {

void DirectControlVariate::set(int part, std::vector<VertexValues> values, const ProjectedArea& area) {
  const auto p = static_cast<size_t>(part);
  std::array<double, kMaxBands>& sum = integral_m2_[p];
  sum.fill(0.0);
  for (size_t i = 0; i < values.size(); ++i) {
    const double a = area.triangle_area_m2(part, i) / 3.0;
    if (!(a > 0.0)) continue;
    for (int b = 0; b < kMaxBands; ++b)
      sum[b] += a * (static_cast<double>(values[i][0][b]) + values[i][1][b] + values[i][2][b]);
  }
  values_[p] = std::move(values);
}

}  // namespace glint::render
