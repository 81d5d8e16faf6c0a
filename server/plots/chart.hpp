#pragma once
// A minimal x-y chart on an OpenCV image for the analysis plots (periodogram, phase fold,
// histograms): labelled axes with 1-2-5 ticks, lines, points, bars, vertical markers.
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace glint::analysis {

struct Chart {
  cv::Mat image;
  cv::Rect area;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< data range; y0 at the bottom unless flipped
  bool y_flipped = false;                 ///< magnitudes: bright (small) up
  int px(double x) const;
  int py(double y) const;
};

/// White canvas with title, axis labels and ticks for the given ranges.
Chart make_chart(int width, int height, const std::string& title, const std::string& x_label, const std::string& y_label,
                 double x0, double x1, double y0, double y1, bool y_flipped = false, bool numeric_x = true);
void draw_line(Chart& c, const std::vector<double>& x, const std::vector<double>& y, cv::Scalar colour, int thickness = 1);
void draw_points(Chart& c, const std::vector<double>& x, const std::vector<double>& y, cv::Scalar colour, int radius = 2);
void draw_vmarker(Chart& c, double x, cv::Scalar colour, const std::string& label);
/// Bars with category labels under them (rotated text is not available: labels are short).
void draw_bars(Chart& c, const std::vector<std::string>& labels, const std::vector<double>& values, cv::Scalar colour);
/// PNG; ComputeError(ErrorCode::io_error) if it cannot be written.
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace glint::analysis
