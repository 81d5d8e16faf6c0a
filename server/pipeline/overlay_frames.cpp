#include "server/pipeline/overlay_frames.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dynamics/attitude/rigid_body.hpp"
#include "dynamics/attitude/tumbling_elements.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/util/format_number.hpp"
#include "dynamics/util/temp_files.hpp"
#include "renderer/film/image_io.hpp"
#include "renderer/model/mass_properties.hpp"
#include "renderer/raster/raster_module.hpp"

namespace glint::server {

namespace fs = std::filesystem;

namespace {

// The row's extra column `name` (the pipeline's layout), NaN if absent.
double extra(const Simulation& sim, const LightCurveRow& row, const std::string& name) {
  const auto& cols = sim.layout().extra_columns;
  const auto it = std::find(cols.begin(), cols.end(), name);
  const auto i = static_cast<size_t>(it - cols.begin());
  return it == cols.end() || i >= row.extra.size() ? std::nan("") : row.extra[i];
}

// A period, "-" where the column has none (not finite).
std::string period(double p_s) { return std::isfinite(p_s) ? format_fixed(p_s, 1) + " s" : "-"; }

}  // namespace

std::vector<std::string> overlay_text(const Simulation& sim, const LightCurveRow& row) {
  std::vector<std::string> t;
  t.push_back(sim.model().name + "  " + format_iso8601_utc(row.epoch, 3) + "  (epoch " + std::to_string(row.index) + ")");
  t.push_back("phase " + format_fixed(row.phase_angle_deg, 2) + " deg, range " + format_fixed(row.range_m / 1e3, 1) + " km");
  std::string mags;
  for (size_t b = 0; b < row.bands.size() && b < sim.layout().bands.size(); ++b) {
    const BandSample& s = row.bands[b];
    mags += (mags.empty() ? "" : ", ") + sim.layout().bands[b] + " = " +
            (s.mag ? format_fixed(*s.mag, 3) + (s.mag_sigma ? " +- " + format_fixed(*s.mag_sigma, 3) : std::string()) : std::string("none"));
  }
  t.push_back(mags + " mag");
  const Eigen::Vector3d w(row.omega_body_rad_s[0], row.omega_body_rad_s[1], row.omega_body_rad_s[2]);
  t.push_back("I_d = " + format_g(extra(sim, row, "id_kgm2"), 4) + " kg m^2, mode " + to_string(classify_spin(sim.body(), w)));
  t.push_back("P_phi = " + period(extra(sim, row, "p_phi_s")) + ", P_psi = " + period(extra(sim, row, "p_psi_s")));
  return t;
}

OverlayFrames::OverlayFrames(const Simulation& sim, const std::string& out_dir) : sim_(sim), out_dir_(out_dir) {
  const OutputSpec& o = sim.scenario().outputs;
  if (out_dir.empty() || o.overlay_every <= 0) return;
  every_ = static_cast<std::uint64_t>(o.overlay_every);
  render::RenderSettings s = sim.scenario().render;
  s.resolution = o.overlay_resolution;
  s.earthshine = false;  // the raster engine draws direct sunlight only
  engine_ = render::raster_module().make_engine(sim.model(), sim.materials(), s);
  std::error_code ec;
  fs::create_directories(fs::path(out_dir_) / "frames", ec);
  if (ec) throw InputError(ErrorCode::io_error, "--out", "cannot create '" + out_dir_ + "/frames': " + ec.message());
}

OverlayFrames::~OverlayFrames() = default;

bool OverlayFrames::due(std::uint64_t index) const { return every_ > 0 && index % every_ == 0; }

std::string OverlayFrames::path(std::uint64_t index) const {
  char name[64];
  std::snprintf(name, sizeof name, "frames/overlay_%06llu.png", static_cast<unsigned long long>(index));
  return (fs::path(out_dir_) / name).string();
}

void OverlayFrames::write(const LightCurveRow& row) const {
  if (!engine_) throw InternalError("OverlayFrames::write without overlay frames");
  const Simulation::Frame f = sim_.frame_at(row.index);
  render::OverlayInfo info;
  info.text = overlay_text(sim_, row);
  const render::Model& model = sim_.model();
  if (model.mass.mass_kg > 0.0) {
    const render::MassState ms = render::mass_properties_at(model, f.angles);
    info.principal_axes = ms.body_from_principal;
    info.com_body_m = ms.com_body_m;
  }
  const Eigen::Vector3d h = sim_.body().angular_momentum_B(f.omega_body_radps);
  if (h.norm() > 0.0) info.h_body = h.normalized();
  const render::RgbImage img = render::raster_module().draw_view(
      *engine_, render::DebugView::overlay, f.pose, {f.sun_dir_body, f.obs_dir_body, std::nullopt}, info);

  // Temporary name beside the final one (same folder: the rename is atomic), not an
  // overlay_* name, so a run that stops early never leaves a frame that looks finished.
  static std::atomic<std::uint64_t> counter{0};
  const std::string final_path = path(row.index);
  const fs::path fp(final_path);
  const std::string part = (fp.parent_path() / ("." + fp.filename().string() + "." + std::to_string(::getpid()) + "-" +
                                                std::to_string(counter++) + ".part"))
                               .string();
  register_temp_file(part);
  try {
    render::write_png_rgb(part, img.width, img.height, img.rgb);
  } catch (...) {
    std::error_code ec;
    fs::remove(part, ec);
    unregister_temp_file(part);
    throw;
  }
  std::error_code ec;
  fs::rename(part, final_path, ec);
  unregister_temp_file(part);
  if (ec) {
    fs::remove(part, ec);
    throw ComputeError(ErrorCode::io_error, "cannot rename " + part + " to " + final_path + ": " + ec.message());
  }
}

}  // namespace glint::server
