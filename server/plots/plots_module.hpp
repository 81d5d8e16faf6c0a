#pragma once
// Plots and charts as a module: everything drawn with OpenCV (lightcurve.png, the periodogram
// and phase-folded pictures of `glint analyze`, the survey histograms) is the shared module
// glint_plots.so beside the glint binary, loaded on the first picture, so a command that draws
// none does not load OpenCV and its 14 libraries (~5 ms of every start-up otherwise;
// docs/architecture.md, "Modules"). Code outside server/plots/ draws only through plots().
#include <string>
#include <vector>

#include "server/analysis/analyze_curve.hpp"
#include "server/output/plot_series.hpp"

namespace glint::server {

/// lightcurve.png's options (server/plots/plot_lightcurve.hpp).
struct PlotOptions {
  int width = 1200;
  int height = 700;
  std::string time_unit = "auto";  ///< "s", "min", "h" or "auto" (by the span of the data)
};

/// A bar chart: one bar per label, in the order given.
struct BarChart {
  std::string title, x_label, y_label;
  std::vector<std::string> labels;
  std::vector<double> values;
};

/// The module's entry points (version 1 of the table; a new field means a new entry symbol).
/// Every writer throws ComputeError(io_error) if it cannot write `path`.
struct PlotsModule {
  void (*write_lightcurve_png)(const PlotSeries& series, const std::string& path, const PlotOptions& options);
  void (*write_periodogram_png)(const analysis::CurveAnalysis& a, const std::string& title, const std::string& path);
  /// Folds on `period_s` (0: the PDM period, else the dominant peak's).
  void (*write_phase_folded_png)(const analysis::CurveAnalysis& a, double period_s, const std::string& title,
                                 const std::string& path);
  void (*write_bar_chart_png)(const BarChart& chart, const std::string& path);
};

/// The plots module: linked in (unit tests and benchmarks link the plot objects) or loaded
/// from the executable's folder once. ComputeError(io_error) when it is missing or unloadable.
const PlotsModule& plots();

}  // namespace glint::server

/// The module's one C-linkage symbol (server/plots/plots_module_entry.cpp).
extern "C" const glint::server::PlotsModule* glint_plots_module_v1();
