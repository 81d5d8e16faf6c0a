#pragma once
// lightcurve.png: apparent magnitude vs time, one colour per band, y axis inverted (bright
// up), Earth-shadow and unobservable spans shaded, labelled axes with units, a legend.
//
// | option      | type   | default | meaning                                            |
// |-------------|--------|---------|----------------------------------------------------|
// | width       | int    | 1200    | image width [px]                                   |
// | height      | int    | 700     | image height [px]                                  |
// | time_unit   | string | "auto"  | "s", "min", "h" or "auto" (by the span of the data) |
#include <opencv2/core.hpp>

#include <string>

#include "server/output/plot_series.hpp"
#include "server/plots/plots_module.hpp"  // PlotOptions

namespace glint::server {

/// Data-to-pixel mapping of a drawn plot (for tests and overlays).
struct PlotFrame {
  cv::Rect area;              ///< plotting area [px]
  double t0_s = 0, t1_s = 1;  ///< time range of the x axis [s]
  double mag_top = 0, mag_bottom = 1;  ///< magnitudes at the top (bright) and bottom (faint)
  int x(double t_s) const;
  int y(double mag) const;
};

struct PlotImage {
  cv::Mat image;  ///< 8-bit BGR
  PlotFrame frame;
};

/// Band colour (BGR) used for the curve of `band`.
cv::Scalar band_colour(const std::string& band);
/// Draws the plot. Throws InternalError for inconsistent series sizes.
PlotImage render_lightcurve_plot(const PlotSeries& series, const PlotOptions& options = {});
/// Draws and writes a PNG; throws glint::ComputeError(ErrorCode::io_error) if it cannot be written.
void write_lightcurve_png(const PlotSeries& series, const std::string& path, const PlotOptions& options = {});

/// "Nice" tick positions (1-2-5 steps) covering [lo, hi] with about `target` ticks.
std::vector<double> nice_ticks(double lo, double hi, int target);

}  // namespace glint::server
