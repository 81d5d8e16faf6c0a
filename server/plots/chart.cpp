#include "server/plots/chart.hpp"

#include <opencv2/imgproc.hpp>

#include "renderer/film/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dynamics/core/error.hpp"
#include "server/plots/plot_lightcurve.hpp"

namespace glint::analysis {
namespace {
const cv::Scalar kBlack{0, 0, 0}, kGrey{200, 200, 200}, kWhite{255, 255, 255};

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
  return buf;
}
}  // namespace

int Chart::px(double x) const { return area.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * area.width)); }
int Chart::py(double y) const {
  const double u = (y - y0) / (y1 - y0);
  return y_flipped ? area.y + static_cast<int>(std::lround(u * area.height))
                   : area.y + area.height - static_cast<int>(std::lround(u * area.height));
}

Chart make_chart(int width, int height, const std::string& title, const std::string& x_label, const std::string& y_label,
                 double x0, double x1, double y0, double y1, bool y_flipped, bool numeric_x) {
  Chart c;
  c.image = cv::Mat(height, width, CV_8UC3, kWhite);
  c.area = cv::Rect(90, 50, width - 90 - 30, height - 50 - 70);
  c.x0 = x0;
  c.x1 = x1 > x0 ? x1 : x0 + 1.0;
  c.y0 = y0;
  c.y1 = y1 > y0 ? y1 : y0 + 1.0;
  c.y_flipped = y_flipped;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(c.image, title, {c.area.x, 30}, font, 0.6, kBlack, 1, cv::LINE_AA);
  for (int axis = numeric_x ? 0 : 1; axis < 2; ++axis) {  // a bar chart's x axis is its labels
    const double lo = axis == 0 ? c.x0 : c.y0, hi = axis == 0 ? c.x1 : c.y1;
    const auto ticks = server::nice_ticks(lo, hi, axis == 0 ? 8 : 6);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (double t : ticks) {
      const std::string s = tick_text(t, step);
      if (axis == 0) {
        const int x = c.px(t);
        cv::line(c.image, {x, c.area.y}, {x, c.area.y + c.area.height}, kGrey, 1);
        cv::putText(c.image, s, {x - 4 * static_cast<int>(s.size()), c.area.y + c.area.height + 20}, font, 0.45, kBlack, 1, cv::LINE_AA);
      } else {
        const int y = c.py(t);
        cv::line(c.image, {c.area.x, y}, {c.area.x + c.area.width, y}, kGrey, 1);
        cv::putText(c.image, s, {c.area.x - 10 - 8 * static_cast<int>(s.size()), y + 5}, font, 0.45, kBlack, 1, cv::LINE_AA);
      }
    }
  }
  cv::rectangle(c.image, c.area, kBlack, 1);
  cv::putText(c.image, x_label, {c.area.x + c.area.width / 2 - 4 * static_cast<int>(x_label.size()), height - 20}, font, 0.5, kBlack, 1, cv::LINE_AA);
  cv::putText(c.image, y_label, {8, c.area.y - 12}, font, 0.5, kBlack, 1, cv::LINE_AA);
  return c;
}

void draw_line(Chart& c, const std::vector<double>& x, const std::vector<double>& y, cv::Scalar colour, int thickness) {
  std::vector<cv::Point> pts;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) pts.emplace_back(c.px(x[i]), c.py(y[i]));
  if (pts.size() > 1) cv::polylines(c.image, pts, false, colour, thickness, cv::LINE_AA);
}

void draw_points(Chart& c, const std::vector<double>& x, const std::vector<double>& y, cv::Scalar colour, int radius) {
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) cv::circle(c.image, {c.px(x[i]), c.py(y[i])}, radius, colour, cv::FILLED, cv::LINE_AA);
}

void draw_vmarker(Chart& c, double x, cv::Scalar colour, const std::string& label) {
  const int X = c.px(x);
  cv::line(c.image, {X, c.area.y}, {X, c.area.y + c.area.height}, colour, 1, cv::LINE_AA);
  cv::putText(c.image, label, {X + 3, c.area.y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1, cv::LINE_AA);
}

void draw_bars(Chart& c, const std::vector<std::string>& labels, const std::vector<double>& values, cv::Scalar colour) {
  const std::size_t n = values.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int xa = c.px(static_cast<double>(i) + 0.1), xb = c.px(static_cast<double>(i) + 0.9);
    cv::rectangle(c.image, cv::Point(xa, c.py(0.0)), cv::Point(xb, c.py(values[i])), colour, cv::FILLED);
    const std::string& s = i < labels.size() ? labels[i] : std::string();
    // Alternate rows so neighbouring labels do not overlap.
    const int y = c.area.y + c.area.height + 16 + (i % 2) * 14;
    cv::putText(c.image, s, {(xa + xb) / 2 - 3 * static_cast<int>(s.size()), y}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_AA);
  }
}

// Through libpng (render::write_png): OpenCV's imgcodecs is not linked (start-up time).
void write_png(const cv::Mat& image, const std::string& path) {
  cv::Mat rgb;
  cv::cvtColor(image, rgb, image.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  render::write_png(path, rgb.cols, rgb.rows, 3, rgb.ptr<unsigned char>(0));
}

}  // namespace glint::analysis
