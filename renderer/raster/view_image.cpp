#include "renderer/raster/view_image.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace raster {

namespace {

using Rgb = cv::Vec3b;  // stored R, G, B (the buffer is handed out as RGB)

const Rgb kBackground(18, 22, 30);

double srgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

Rgb part_colour(int part) {  // golden-ratio hues: neighbours differ, deterministic
  const double h = std::fmod(0.13 + 0.618033988749895 * part, 1.0) * 6.0;
  const double c = 0.85, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = 0.1;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  return Rgb(static_cast<uchar>(255 * (r + m)), static_cast<uchar>(255 * (g + m)), static_cast<uchar>(255 * (b + m)));
}

struct Pixels {
  const ViewInputs& in;
  int W, H, s;
  size_t sub_index(int x, int y, int sx = 0, int sy = 0) const {
    return static_cast<size_t>(y * s + sy) * in.sub.width + static_cast<size_t>(x * s + sx);
  }
  int part(int x, int y) const { return static_cast<int>(std::lround(in.g.g0[4 * sub_index(x, y) + 3])) - 1; }
  int prim(int x, int y) const { return static_cast<int>(std::lround(in.g.g1[4 * sub_index(x, y) + 3])); }
  double radiance(int x, int y) const {
    double a = 0.0;
    for (int sy = 0; sy < s; ++sy)
      for (int sx = 0; sx < s; ++sx) a += in.radiance[sub_index(x, y, sx, sy)];
    return a / (s * s);
  }
  Eigen::Vector3f normal(int x, int y) const { return in.n_shade[sub_index(x, y)]; }
};

cv::Mat shaded(const Pixels& px) {
  // White = the 99.5th percentile of lit pixels (as the path tracer's PNG).
  std::vector<double> lit;
  for (int y = 0; y < px.H; ++y)
    for (int x = 0; x < px.W; ++x)
      if (px.radiance(x, y) > 0.0) lit.push_back(px.radiance(x, y));
  double white = 1.0;
  if (!lit.empty()) {
    const size_t k = std::min(lit.size() - 1, static_cast<size_t>(0.995 * static_cast<double>(lit.size())));
    std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(k), lit.end());
    if (lit[k] > 0.0) white = lit[k];
  }
  cv::Mat img(px.H, px.W, CV_8UC3, cv::Scalar(kBackground[0], kBackground[1], kBackground[2]));
  for (int y = 0; y < px.H; ++y)
    for (int x = 0; x < px.W; ++x) {
      if (px.part(x, y) < 0) continue;
      // a little ambient (by the view angle) so that shadowed and unlit faces keep their shape
      const double ambient = 0.05 + 0.07 * std::max(0.0, static_cast<double>(px.normal(x, y).cast<double>().dot(px.in.obs)));
      const double v = srgb(ambient + 0.88 * px.radiance(x, y) / white);
      const auto c = static_cast<uchar>(std::lround(255.0 * v));
      img.at<Rgb>(y, x) = Rgb(c, c, c);
    }
  return img;
}

cv::Mat normals(const Pixels& px) {
  cv::Mat img(px.H, px.W, CV_8UC3, cv::Scalar(kBackground[0], kBackground[1], kBackground[2]));
  for (int y = 0; y < px.H; ++y)
    for (int x = 0; x < px.W; ++x) {
      if (px.part(x, y) < 0) continue;
      const Eigen::Vector3f n = px.normal(x, y);
      auto c = [](float v) { return static_cast<uchar>(std::lround(255.0f * std::clamp(0.5f * (v + 1.0f), 0.0f, 1.0f))); };
      img.at<Rgb>(y, x) = Rgb(c(n.x()), c(n.y()), c(n.z()));
    }
  return img;
}

double text_scale(int w) { return std::clamp(w / 900.0, 0.3, 1.2); }

void put_text(cv::Mat& img, const std::string& t, cv::Point at, double scale, const Rgb& colour) {
  const int thick = scale > 0.6 ? 2 : 1;
  cv::putText(img, t, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), thick + 1, cv::LINE_AA);
  cv::putText(img, t, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(colour[0], colour[1], colour[2]), thick, cv::LINE_AA);
}

int line_height(double scale) { return static_cast<int>(std::lround(26 * scale)) + 4; }

std::string main_material(const Model& m, int part) {
  std::map<int, size_t> count;
  for (auto mi : m.parts[static_cast<size_t>(part)].mesh.material_of_triangle) ++count[mi];
  int best = -1;
  size_t n = 0;
  for (auto [mi, c] : count)
    if (c > n) best = mi, n = c;
  return best < 0 ? "-" : m.materials[static_cast<size_t>(best)];
}

cv::Mat parts(const Pixels& px) {
  cv::Mat img(px.H, px.W, CV_8UC3, cv::Scalar(kBackground[0], kBackground[1], kBackground[2]));
  for (int y = 0; y < px.H; ++y)
    for (int x = 0; x < px.W; ++x) {
      const int p = px.part(x, y);
      if (p < 0) continue;
      const double k = 0.55 + 0.45 * std::max(0.0, static_cast<double>(px.normal(x, y).cast<double>().dot(px.in.obs)));
      const Rgb c = part_colour(p);
      img.at<Rgb>(y, x) = Rgb(static_cast<uchar>(c[0] * k), static_cast<uchar>(c[1] * k), static_cast<uchar>(c[2] * k));
    }
  // legend: a swatch, the part's name and its main material
  const double sc = text_scale(px.W);
  const int lh = line_height(sc);
  for (size_t p = 0; p < px.in.model.parts.size(); ++p) {
    const int y = 6 + lh * static_cast<int>(p + 1);
    const Rgb c = part_colour(static_cast<int>(p));
    cv::rectangle(img, cv::Point(6, y - lh + 8), cv::Point(6 + lh - 8, y), cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    put_text(img, px.in.model.parts[p].name + " (" + main_material(px.in.model, static_cast<int>(p)) + ")",
             cv::Point(6 + lh, y), sc, Rgb(235, 235, 235));
  }
  return img;
}

void wire(cv::Mat& img, const Pixels& px) {
  const Rgb edge(90, 210, 255);
  for (int y = 0; y < px.H; ++y)
    for (int x = 0; x < px.W; ++x) {
      const int p = px.part(x, y);
      if (p < 0) continue;
      const int t = px.prim(x, y);
      bool e = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}, {-1, 0}, {0, -1}}) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= px.W || yy >= px.H) continue;
        if (px.part(xx, yy) != p || px.prim(xx, yy) != t) e = true;
      }
      if (e) img.at<Rgb>(y, x) = edge;
    }
}

void overlay(cv::Mat& img, const Pixels& px, const OverlayInfo& info) {
  const OrthoCamera& cam = px.in.cam;
  const double half = 0.5 * std::max(cam.width, cam.height) * cam.pixel_m;  // [m]
  auto at = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = cam.project(p);
    return cv::Point(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
  };
  const double sc = text_scale(px.W);
  const int thick = std::max(1, px.W / 300);
  auto arrow = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& dir, double len, const Rgb& c, const std::string& label) {
    const Eigen::Vector3d to = from + dir.normalized() * len;
    cv::arrowedLine(img, at(from), at(to), cv::Scalar(c[0], c[1], c[2]), thick, cv::LINE_AA, 0, 0.12);
    if (!label.empty()) put_text(img, label, at(to) + cv::Point(3, -3), sc, c);
  };
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  arrow(o, Eigen::Vector3d::UnitX(), 0.5 * half, Rgb(235, 70, 70), "x");
  arrow(o, Eigen::Vector3d::UnitY(), 0.5 * half, Rgb(70, 220, 70), "y");
  arrow(o, Eigen::Vector3d::UnitZ(), 0.5 * half, Rgb(80, 120, 255), "z");
  if (info.principal_axes)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = info.principal_axes->col(k);
      cv::line(img, at(info.com_body_m - a * 0.7 * half), at(info.com_body_m + a * 0.7 * half),
               cv::Scalar(255, 160, 40), std::max(1, thick / 2), cv::LINE_AA);
      put_text(img, "I" + std::to_string(k + 1), at(info.com_body_m + a * 0.7 * half), 0.8 * sc, Rgb(255, 160, 40));
    }
  if (info.h_body) arrow(info.com_body_m, *info.h_body, 0.8 * half, Rgb(230, 80, 230), "H");
  arrow(o, px.in.sun, 0.85 * half, Rgb(255, 220, 60), "Sun");
  arrow(o, px.in.obs, 0.85 * half, Rgb(240, 240, 240), "obs");
  const Model& m = px.in.model;
  for (const Joint& j : m.joints) {
    const Part& child = m.parts[static_cast<size_t>(j.child_part)];
    const Eigen::Isometry3d body_from_parent =
        child.parent < 0 ? Eigen::Isometry3d::Identity() : px.in.pose.body_from_part[static_cast<size_t>(child.parent)];
    const cv::Point p = at(body_from_parent * j.origin_parent_m);
    cv::circle(img, p, 2 + thick, cv::Scalar(0, 230, 230), cv::FILLED, cv::LINE_AA);
    put_text(img, j.name, p + cv::Point(4, 4), 0.8 * sc, Rgb(0, 230, 230));
  }
  const int lh = line_height(sc);
  for (size_t i = 0; i < info.text.size(); ++i)
    put_text(img, info.text[i], cv::Point(6, px.H - 6 - lh * static_cast<int>(info.text.size() - 1 - i)), sc,
             Rgb(250, 250, 250));
}

}  // namespace

RgbImage compose_view(DebugView kind, const ViewInputs& in, const OverlayInfo& info) {
  const Pixels px{in, in.cam.width, in.cam.height, in.supersample};
  cv::Mat img;
  switch (kind) {
    case DebugView::shaded: img = shaded(px); break;
    case DebugView::normals: img = normals(px); break;
    case DebugView::parts: img = parts(px); break;
    case DebugView::wire: img = shaded(px), wire(img, px); break;
    case DebugView::overlay: img = shaded(px), overlay(img, px, info); break;
  }
  RgbImage out;
  out.width = img.cols;
  out.height = img.rows;
  out.rgb.assign(img.data, img.data + static_cast<size_t>(img.cols) * img.rows * 3);
  return out;
}

}  // namespace raster
}  // namespace glint::render
