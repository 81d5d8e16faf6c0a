#include "server/cli/debug_view.hpp"

#include <chrono>

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"
#include "dynamics/util/format_number.hpp"
#include "renderer/model/mass_properties.hpp"
#if GLINT_HAVE_RASTER
#include "renderer/raster/raster_module.hpp"
#endif

namespace glint::cli {

OverlayText frame_overlay_text(const server::Scenario& sc, const server::Simulation::Frame& f) {
  OverlayText t;
  t.lines = {sc.object.model + "  " + format_iso8601_utc(f.epoch),
             "phase " + format_fixed(f.phase_angle_deg, 2) + " deg, range " + format_fixed(f.range_m / 1e3, 1) + " km",
             "attitude " + std::string(to_string(sc.attitude.model))};
  t.angles = f.angles;
  t.omega_body_radps = f.omega_body_radps;
  return t;
}

OverlayText model_overlay_text(const std::string& model, double phase_angle_deg, const render::JointAngles& angles) {
  OverlayText t;
  t.lines = {model, "phase " + format_fixed(phase_angle_deg, 2) + " deg"};
  t.angles = angles;
  return t;
}

bool have_debug_views() {
#if GLINT_HAVE_RASTER
  return true;
#else
  return false;
#endif
}

std::vector<std::string> debug_view_list() {
#if GLINT_HAVE_RASTER
  return render::debug_view_names();
#else
  return {};
#endif
}

void check_debug_view(const std::string& view_name, const std::string& field) {
#if GLINT_HAVE_RASTER
  render::parse_debug_view(view_name, field);
#else
  (void)view_name;
  throw InputError(ErrorCode::invalid_value, field, "this build has no raster engine (OSMesa was not found)");
#endif
}

DebugImage draw_debug_image(const std::string& view_name, const std::string& field, const render::Model& model,
                            const render::MaterialLibrary& materials, const render::RenderSettings& s,
                            const render::Pose& pose, const render::ViewGeometry& view, const OverlayText& text) {
#if GLINT_HAVE_RASTER
  using namespace glint::render;
  const DebugView kind = parse_debug_view(view_name, field);
  RenderSettings rs = s;
  rs.earthshine = false;  // the raster engine draws direct sunlight only
  const RasterModule& raster = raster_module();  // loads glint_raster.so
  const auto engine = raster.make_engine(model, materials, rs);
  DebugImage out;
  out.raster = engine->render(pose, view, 0, nullptr);
  OverlayInfo info;
  info.text = text.lines;
  for (size_t b = 0; b < s.bands.size(); ++b)
    info.text.push_back("I_" + s.bands[b] + " = " + format_g(out.raster.bands[b].intensity_m2, 4) + " m^2 (raster)");
  if (!model.parts.empty() && model.mass.mass_kg > 0.0) {
    const MassState ms = mass_properties_at(model, text.angles.empty() ? JointAngles{} : text.angles);
    info.principal_axes = ms.body_from_principal;
    info.com_body_m = ms.com_body_m;
    if (text.omega_body_radps && text.omega_body_radps->norm() > 0.0) {
      const Eigen::Vector3d h = ms.inertia_body_kgm2 * *text.omega_body_radps;
      info.h_body = h.normalized();
      const double hn = h.norm(), w = text.omega_body_radps->norm();
      const double id = hn * hn / (2.0 * 0.5 * text.omega_body_radps->dot(ms.inertia_body_kgm2 * *text.omega_body_radps));
      info.text.push_back("|H| = " + format_g(hn, 4) + " kg m^2/s, |w| = " + format_g(w, 4) + " rad/s, I_d = " + format_g(id, 4) + " kg m^2");
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  RgbImage img = raster.draw_view(*engine, kind, pose, view, info);
  out.view_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.width = img.width;
  out.height = img.height;
  out.rgb = std::move(img.rgb);
  return out;
#else
  (void)view_name, (void)model, (void)materials, (void)s, (void)pose, (void)view, (void)text;
  throw InputError(ErrorCode::invalid_value, field, "this build has no raster engine (OSMesa was not found)");
#endif
}

}  // namespace glint::cli
