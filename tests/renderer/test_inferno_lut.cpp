// `--false-colour` maps log radiance through matplotlib's inferno table (renderer/film/
// inferno_lut.inc, made by scripts/gen_inferno_lut.py) instead of OpenCV, so the executable
// does not load OpenCV. The table must be OpenCV's COLORMAP_INFERNO, entry for entry.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "renderer/film/image_io.hpp"

using namespace glint::render;

TEST_CASE("false colour is OpenCV's inferno colour map for every grey level", "[image][false_colour]") {
  FrameImages f;
  f.width = 256, f.height = 1;
  f.bands = {"V"};
  f.radiance.assign(1, std::vector<float>(256, 0.0f));
  // Grey level k of the 4-decade log scale: radiance 10^(4 (k/255 − 1)) of white.
  for (int k = 1; k < 256; ++k) f.radiance[0][static_cast<size_t>(k)] = static_cast<float>(std::pow(10.0, 4.0 * (k / 255.0 - 1.0)));
  ImageOptions o;
  o.false_colour = true;
  o.exposure = 1.0;
  const std::vector<unsigned char> ours = tone_map(f, o);

  cv::Mat grey(1, 256, CV_8UC1), theirs;
  for (int k = 0; k < 256; ++k) grey.at<unsigned char>(0, k) = static_cast<unsigned char>(k);
  cv::applyColorMap(grey, theirs, cv::COLORMAP_INFERNO);
  int worst = 0;
  for (int k = 0; k < 256 * 3; ++k) worst = std::max(worst, std::abs(int(ours[static_cast<size_t>(k)]) - int(theirs.data[k])));
  CHECK(worst == 0);
  CHECK(ours[0] == 4);  // darkest: blue-black (B, G, R) = (4, 0, 0)
}
