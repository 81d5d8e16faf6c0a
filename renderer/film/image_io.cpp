#include "renderer/film/image_io.hpp"

// EXR through OpenEXR and PNG through libpng directly: OpenCV's imgcodecs would load ~120
// shared libraries (GDAL, GDCM, poppler, HDF5 ...) at start-up of every glint command. The
// settings below are the ones cv::imwrite used, so the files are the same.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "dynamics/core/error.hpp"

namespace glint::render {

namespace {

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
  GLINT_CHECK(width > 0 && height > 0 && pixels.size() == static_cast<size_t>(width) * height,
              "write_exr: " + std::to_string(pixels.size()) + " pixels for " + std::to_string(width) + "x" + std::to_string(height));
  try {
    Imf::Header header(width, height);  // ZIP compression, increasing Y: as cv::imwrite
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.c_str(), header);
    Imf::FrameBuffer fb;
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(pixels.data())), sizeof(float),
                              sizeof(float) * static_cast<size_t>(width)));
    file.setFrameBuffer(fb);
    file.writePixels(height);
  } catch (const std::exception& e) {
    throw ComputeError(ErrorCode::io_error, "cannot write " + path + ": " + e.what());
  }
}

std::vector<float> read_exr(const std::string& path, int& width, int& height) {
  if (!std::filesystem::exists(path)) throw InputError(ErrorCode::file_not_found, path, "image file does not exist");
  try {
    Imf::InputFile file(path.c_str());
    const Imf::ChannelList& channels = file.header().channels();
    auto first = channels.begin();
    int count = 0;
    for (auto c = channels.begin(); c != channels.end(); ++c) ++count;
    if (count != 1 || first.channel().type != Imf::FLOAT)
      throw InputError(ErrorCode::invalid_file, path, "expected a single-channel float EXR");
    const Imath::Box2i dw = file.header().dataWindow();
    width = dw.max.x - dw.min.x + 1;
    height = dw.max.y - dw.min.y + 1;
    std::vector<float> out(static_cast<size_t>(width) * height);
    Imf::FrameBuffer fb;
    // The slice base is shifted so that data-window pixel (min.x, min.y) lands on out[0].
    char* base = reinterpret_cast<char*>(out.data()) -
                 (static_cast<std::ptrdiff_t>(dw.min.x) + static_cast<std::ptrdiff_t>(dw.min.y) * width) *
                     static_cast<std::ptrdiff_t>(sizeof(float));
    fb.insert(first.name(), Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<size_t>(width)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(ErrorCode::invalid_file, path, std::string("expected a single-channel float EXR: ") + e.what());
  }
}

void write_png(const std::string& path, int width, int height, int channels, const unsigned char* pixels) {
  GLINT_CHECK(width > 0 && height > 0 && (channels == 1 || channels == 3), "write_png: bad image shape");
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> fp(std::fopen(path.c_str(), "wb"));
  if (!fp) throw ComputeError(ErrorCode::io_error, "cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw ComputeError(ErrorCode::io_error, "cannot write " + path + ": out of memory");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(pixels + static_cast<size_t>(y) * width * channels);
  // libpng reports errors by longjmp; nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw ComputeError(ErrorCode::io_error, "cannot write " + path);
  }
  png_init_io(png, fp.get());
  // cv::imwrite's defaults: Sub filter, fastest zlib level, run-length strategy.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (channels == 3) png_set_bgr(png);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(fp.get()) != 0) throw ComputeError(ErrorCode::io_error, "cannot write " + path + " (disk full?)");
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
    // matplotlib's inferno (the map OpenCV's COLORMAP_INFERNO is), so no OpenCV at start-up
    static constexpr unsigned char kInferno[256][3] = {
#include "renderer/film/inferno_lut.inc"
    };
    for (size_t i = 0; i < n; ++i) {
      // log scale over 4 decades below white
      const double v = f.radiance[0][i] / white;
      const double l = v > 0.0 ? std::clamp(1.0 + std::log10(v) / 4.0, 0.0, 1.0) : 0.0;
      const auto* rgb = kInferno[std::lround(255.0 * l)];
      out[i * 3] = rgb[2], out[i * 3 + 1] = rgb[1], out[i * 3 + 2] = rgb[0];  // B, G, R
    }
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
    const std::vector<unsigned char> px = tone_map(f, o);
    write_png(path, f.width, f.height, 3, px.data());
    written.push_back(path);
    return written;
  }
  throw InputError(ErrorCode::invalid_value, "--out", "image file must end in .exr or .png, got '" + path + "'");
}

void write_png_rgb(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  if (rgb.size() != static_cast<size_t>(width) * height * 3 || width < 1 || height < 1)
    throw ComputeError(ErrorCode::io_error, "cannot write " + path + ": the image has no pixels");
  const std::filesystem::path p(path);
  if (!p.parent_path().empty()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) throw ComputeError(ErrorCode::io_error, "cannot create folder " + p.parent_path().string() + ": " + ec.message());
  }
  // write_png takes OpenCV's B, G, R order
  std::vector<unsigned char> bgr(rgb.size());
  for (size_t i = 0; i < rgb.size(); i += 3) bgr[i] = rgb[i + 2], bgr[i + 1] = rgb[i + 1], bgr[i + 2] = rgb[i];
  write_png(path, width, height, 3, bgr.data());
}

}  // namespace glint::render
