#include "renderer/film/image_io.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace {
void enable_exr() {
  // OpenCV reads this once, on first EXR use; EXR I/O is off by default for security.
  static const bool done = [] { return setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0) == 0; }();
  (void)done;
}

double srgb_encode(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

int find_band(const FrameImages& f, const std::string& name) {
  for (size_t i = 0; i < f.bands.size(); ++i)
    if (f.bands[i] == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

void write_exr(const std::string& path, int width, int height, const std::vector<float>& pixels) {
  enable_exr();
  cv::Mat m(height, width, CV_32FC1, const_cast<float*>(pixels.data()));
  bool ok = false;
  try {
    ok = cv::imwrite(path, m, {cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_FLOAT});
  } catch (const cv::Exception& e) {
    throw ComputeError(ErrorCode::io_error, "cannot write " + path + ": " + e.what());
  }
  if (!ok) throw ComputeError(ErrorCode::io_error, "cannot write " + path);
}

std::vector<float> read_exr(const std::string& path, int& width, int& height) {
  enable_exr();
  if (!std::filesystem::exists(path)) throw InputError(ErrorCode::file_not_found, path, "image file does not exist");
  cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty() || m.type() != CV_32FC1)
    throw InputError(ErrorCode::invalid_file, path, "expected a single-channel float EXR");
  width = m.cols;
  height = m.rows;
  std::vector<float> out(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out[static_cast<size_t>(y) * width + x] = m.at<float>(y, x);
  return out;
}

std::vector<unsigned char> tone_map(const FrameImages& f, const ImageOptions& o) {
  const size_t n = static_cast<size_t>(f.width) * f.height;
  // Channels (B, G, R order): an RGB triple of bands if present, else the first band as grey.
  std::array<int, 3> ch{0, 0, 0};
  const int r = find_band(f, "R") >= 0 ? find_band(f, "R") : find_band(f, "r");
  const int g = find_band(f, "V") >= 0 ? find_band(f, "V") : find_band(f, "g");
  const int b = find_band(f, "B") >= 0 ? find_band(f, "B") : find_band(f, "U");
  const bool colour = !o.false_colour && r >= 0 && g >= 0 && b >= 0;
  if (colour) ch = {b, g, r};
  double white = o.exposure;
  if (white <= 0.0) {  // automatic: the 99.5th percentile of lit pixels maps to white
    std::vector<float> lit;
    for (size_t i = 0; i < n; ++i)
      if (f.radiance[static_cast<size_t>(ch[1])][i] > 0.0f) lit.push_back(f.radiance[static_cast<size_t>(ch[1])][i]);
    if (lit.empty()) white = 1.0;
    else {
      const size_t k = std::min(lit.size() - 1, static_cast<size_t>(0.995 * static_cast<double>(lit.size())));
      std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(k), lit.end());
      white = lit[k] > 0.0f ? lit[k] : 1.0;
    }
  }
  std::vector<unsigned char> out(n * 3);
  if (o.false_colour) {
    cv::Mat grey(f.height, f.width, CV_8UC1);
    for (size_t i = 0; i < n; ++i) {
      // log scale over 4 decades below white
      const double v = f.radiance[0][i] / white;
      const double l = v > 0.0 ? std::clamp(1.0 + std::log10(v) / 4.0, 0.0, 1.0) : 0.0;
      grey.data[i] = static_cast<unsigned char>(std::lround(255.0 * l));
    }
    cv::Mat colourised;
    cv::applyColorMap(grey, colourised, cv::COLORMAP_INFERNO);
    std::copy(colourised.data, colourised.data + n * 3, out.begin());
    return out;
  }
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      out[i * 3 + static_cast<size_t>(c)] = static_cast<unsigned char>(
          std::lround(255.0 * srgb_encode(f.radiance[static_cast<size_t>(ch[static_cast<size_t>(c)])][i] / white)));
  return out;
}

std::vector<std::string> write_frame(const std::string& path, const FrameImages& f, const ImageOptions& o) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string ext = p.extension().string();
  std::vector<std::string> written;
  const std::string stem = (p.parent_path() / p.stem()).string();
  if ((ext == ".exr" || ext == ".png") && !p.parent_path().empty()) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) throw ComputeError(ErrorCode::io_error, "cannot create folder " + p.parent_path().string() + ": " + ec.message());
  }
  if (ext == ".exr") {
    for (size_t b = 0; b < f.bands.size(); ++b) {
      const std::string file = f.bands.size() == 1 ? path : stem + "." + f.bands[b] + ".exr";
      write_exr(file, f.width, f.height, f.radiance[b]);
      written.push_back(file);
      if (o.variance) {
        const std::string vf = stem + "." + f.bands[b] + ".var.exr";
        write_exr(vf, f.width, f.height, f.variance[b]);
        written.push_back(vf);
      }
    }
    if (o.variance) {
      std::vector<float> spp(f.samples.begin(), f.samples.end());
      write_exr(stem + ".spp.exr", f.width, f.height, spp);
      written.push_back(stem + ".spp.exr");
    }
    return written;
  }
  if (ext == ".png") {
    std::vector<unsigned char> px = tone_map(f, o);
    cv::Mat m(f.height, f.width, CV_8UC3, px.data());
    bool ok = false;
    try {
      ok = cv::imwrite(path, m);
    } catch (const cv::Exception& e) {
      throw ComputeError(ErrorCode::io_error, "cannot write " + path + ": " + e.what());
    }
    if (!ok) throw ComputeError(ErrorCode::io_error, "cannot write " + path);
    written.push_back(path);
    return written;
  }
  throw InputError(ErrorCode::invalid_value, "--out", "image file must end in .exr or .png, got '" + path + "'");
}

}  // namespace glint::render
