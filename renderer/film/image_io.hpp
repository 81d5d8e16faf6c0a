#pragma once
// Image files of a render (OpenEXR, libpng): float EXR per band (radiance per unit solar irradiance
// [1/sr]), optional variance and sample-count EXRs, and a tone-mapped 8-bit PNG.
//
// | option       | default | meaning                                                        |
// |--------------|---------|----------------------------------------------------------------|
// | exposure     | 0       | PNG: radiance mapped to white; 0 = automatic (99.5th percentile)|
// | false_colour | false   | PNG: inferno colour map of log radiance instead of grey/RGB     |
// | variance     | false   | EXR: also write <stem>.<band>.var.exr and <stem>.spp.exr        |
#include <string>
#include <vector>

#include "renderer/film/frame_images.hpp"

namespace glint::render {

struct ImageOptions {
  double exposure = 0.0;
  bool false_colour = false;
  bool variance = false;
};

/// Writes one single-channel float EXR (channel "Y", ZIP, row-major width × height).
/// ComputeError(io_error) if it cannot be written.
void write_exr(const std::string& path, int width, int height, const std::vector<float>& pixels);
/// Reads a single-channel float EXR. InputError if missing or not single-channel float.
std::vector<float> read_exr(const std::string& path, int& width, int& height);

/// Writes an 8-bit PNG of `channels` 1 (grey) or 3 (BGR order, OpenCV's) interleaved
/// row-major pixels. ComputeError(io_error) if it cannot be written.
void write_png(const std::string& path, int width, int height, int channels, const unsigned char* pixels);

/// Writes the images of `frame` for an output path ending in .exr or .png and returns the
/// files written. EXR: `path` itself for one band, else <stem>.<band>.exr per band. PNG: one
/// image; grey from the first band, or RGB if the bands include R, V and B (or r, g and a
/// bluer band). InputError for another extension.
std::vector<std::string> write_frame(const std::string& path, const FrameImages& frame, const ImageOptions& options);

/// Writes an 8-bit RGB image (row 0 at the top, R G B per pixel) as PNG. ComputeError on failure.
void write_png_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

/// 8-bit tone-mapped image (BGR, OpenCV order) of `frame`, as write_frame's PNG.
std::vector<unsigned char> tone_map(const FrameImages& frame, const ImageOptions& options);

}  // namespace glint::render
