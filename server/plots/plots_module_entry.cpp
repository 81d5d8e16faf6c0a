// Entry point of the plots module (glint_plots.so): the table plots() uses.
#include <algorithm>

#include "server/plots/chart.hpp"
#include "server/plots/plot_analysis.hpp"
#include "server/plots/plot_lightcurve.hpp"
#include "server/plots/plots_module.hpp"

namespace glint::server {
namespace {

void bar_chart_png(const BarChart& b, const std::string& path) {
  double vmax = 1.0;
  for (double v : b.values) vmax = std::max(vmax, v);
  analysis::Chart c = analysis::make_chart(1200, 600, b.title, b.x_label, b.y_label, 0.0,
                                           std::max<double>(1.0, static_cast<double>(b.values.size())), 0.0, 1.1 * vmax,
                                           false, false);
  analysis::draw_bars(c, b.labels, b.values, {170, 90, 20});
  analysis::write_png(c.image, path);
}

}  // namespace
}  // namespace glint::server

extern "C" const glint::server::PlotsModule* glint_plots_module_v1() {
  static const glint::server::PlotsModule table{glint::server::write_lightcurve_png, glint::analysis::write_periodogram_png,
                                                glint::analysis::write_phase_folded_png, glint::server::bar_chart_png};
  return &table;
}
