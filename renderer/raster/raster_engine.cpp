#include "renderer/raster/raster_engine.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>

#include "dynamics/core/error.hpp"
#include "renderer/material/frame.hpp"
#include "renderer/raster/rasterize.hpp"
#include "renderer/raster/sun_disk.hpp"
#include "renderer/raster/view_image.hpp"

namespace glint::render {

namespace {

constexpr int kSupersample = 2;  // G-buffer samples per pixel side: silhouette coverage to ~1/4 px

std::atomic<std::uint64_t> g_next_engine_id{1};

Vec3 unit_dir(const Vec3& v, const char* where) {
  const double n = v.norm();
  if (!std::isfinite(n) || n < 1e-12) throw InputError(ErrorCode::invalid_value, where, "expected a non-zero finite direction");
  return v / n;
}

}  // namespace

struct RasterEngine::Impl {
  struct MaterialInstance {
    std::unique_ptr<BxDF> bxdf;
    std::optional<MacroRoughness> roughness;
    int disk_rule = 0;      ///< index into the frame's Sun-disk rules (sun_disk.hpp: points this lobe needs)
    double disk_cos_cut = 1.0;  ///< the rule is used where cos(Sun centre, mirror of the view) > this
  };
  Model model;
  raster::MeshData mesh;
  std::vector<MaterialInstance> materials;
  std::vector<std::vector<Eigen::Vector3f>> tri_normal;     // [part][triangle] unit geometric normal, part frame
  std::vector<std::vector<ShadingFrame>> facet_frames;      // [part][triangle] wrinkle frame of the flat facet
  int n_bands = 0;
  std::vector<int> disk_sizes;  ///< the distinct Sun-disk rule sizes the materials use

  /// Everything a frame needs per output pixel; `sub` samples per pixel side.
  struct Frame {
    OrthoCamera cam;     // output pixels
    OrthoCamera sub;     // G-buffer pixels (cam / kSupersample)
    raster::GBuffer g;
    std::vector<float> radiance;   // [band][sub-pixel]
    std::vector<float> lit;        // [sub-pixel] shadow-map visibility of the Sun (0..1)
    std::vector<Eigen::Vector3f> n_shade;  // [sub-pixel] shading normal, body frame (0 = background)
  };
  /// `square`: pad the frame to a square (debug views: room for arrows, legend and text).
  Frame shade(const Pose& pose, const Vec3& sun, const Vec3& obs, int resolution, bool square = false) const;
};

RasterEngine::RasterEngine(const Model& model, const MaterialLibrary& library, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>()), settings_(settings) {
  validate_common_settings(settings_);
  if (settings_.earthshine)
    throw InputError(ErrorCode::invalid_value, "earthshine", "the raster engine has no Earthshine (direct sunlight only); "
                                                    "use engine pathtrace");
  Impl& m = *impl_;
  m.model = model;
  m.n_bands = static_cast<int>(settings_.bands.size());
  std::vector<int> bands;
  for (const auto& b : settings_.bands) bands.push_back(band_index(b));
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const Material& mat = library.get(model.materials[i], "model '" + model.name + "' material " + std::to_string(i));
    m.materials.push_back({mat.make_bxdf(bands), mat.roughness});
    const raster::DiskRuleChoice disk = raster::disk_rule_for(*m.materials.back().bxdf, m.n_bands);
    auto it = std::find(m.disk_sizes.begin(), m.disk_sizes.end(), disk.points);
    if (it == m.disk_sizes.end()) it = m.disk_sizes.insert(m.disk_sizes.end(), disk.points);
    m.materials.back().disk_rule = static_cast<int>(it - m.disk_sizes.begin());
    m.materials.back().disk_cos_cut = disk.points == 1 ? 2.0 : std::cos(disk.cut_rad);
  }
  for (const Part& part : model.parts) {
    m.tri_normal.emplace_back();
    m.facet_frames.emplace_back();
    for (size_t t = 0; t < part.mesh.triangles.size(); ++t) {
      const auto& ix = part.mesh.triangles[t];
      for (std::uint32_t i : ix)
        if (i >= part.mesh.positions.size())
          throw InputError(ErrorCode::invalid_model, "model '" + model.name + "' part '" + part.name + "'",
                           "triangle " + std::to_string(t) + " refers to a missing vertex");
      const Eigen::Vector3f& a = part.mesh.positions[ix[0]];
      const Eigen::Vector3f n = (part.mesh.positions[ix[1]] - a).cross(part.mesh.positions[ix[2]] - a);
      if (!(n.norm() > 0.0f))
        throw InputError(ErrorCode::invalid_model, "model '" + model.name + "' part '" + part.name + "'",
                         "triangle " + std::to_string(t) + " has zero area");
      const Eigen::Vector3f nn = n.normalized();
      m.tri_normal.back().push_back(nn);
      m.facet_frames.back().push_back(ShadingFrame::from_normal_tangent(nn.cast<double>(), Vec3::UnitX()));
      if (part.mesh.material_of_triangle.size() != part.mesh.triangles.size() ||
          part.mesh.material_of_triangle[t] >= model.materials.size())
        throw InputError(ErrorCode::invalid_model, "model '" + model.name + "' part '" + part.name + "'",
                         "triangle " + std::to_string(t) + " has no material in range");
    }
  }
  m.mesh = raster::MeshData::from_model(model, g_next_engine_id.fetch_add(1));
}

RasterEngine::~RasterEngine() = default;

int RasterEngine::shadow_map_size(int resolution) { return std::clamp(4 * resolution, 1024, 4096); }

RasterEngine::Impl::Frame RasterEngine::Impl::shade(const Pose& pose, const Vec3& sun, const Vec3& obs,
                                                     int resolution, bool square) const {
  if (pose.body_from_part.size() != model.parts.size())
    throw InputError(ErrorCode::invalid_value, "pose", "expected " + std::to_string(model.parts.size()) + " part placements");
  Frame f;
  f.cam = OrthoCamera::fit(model, pose, obs, sun, resolution);
  if (square) {
    const int side = std::max(f.cam.width, f.cam.height);
    f.cam.u0 -= 0.5 * (side - f.cam.width) * f.cam.pixel_m;
    f.cam.v0 += 0.5 * (side - f.cam.height) * f.cam.pixel_m;
    f.cam.width = f.cam.height = side;
  }
  f.sub = f.cam;
  f.sub.pixel_m = f.cam.pixel_m / kSupersample;
  f.sub.width = f.cam.width * kSupersample;
  f.sub.height = f.cam.height * kSupersample;
  const double range = raster::depth_range_m(model, pose, f.sub);
  raster::gbuffer_pass(mesh, pose, f.sub, range, f.g);

  // Shadow map: the same kind of camera looking from the Sun.
  const OrthoCamera light = OrthoCamera::fit(model, pose, sun, obs, RasterEngine::shadow_map_size(resolution));
  const double light_range = raster::depth_range_m(model, pose, light);
  raster::DepthMap depth;
  raster::depth_pass(mesh, pose, light, light_range, depth);

  const int n = f.sub.width * f.sub.height, nb = n_bands;
  f.radiance.assign(static_cast<size_t>(n) * nb, 0.0f);
  f.lit.assign(static_cast<size_t>(n), 0.0f);
  f.n_shade.assign(static_cast<size_t>(n), Eigen::Vector3f::Zero());
  const Vec3 wo = f.cam.w;
  // Offsets that keep a lit surface from shadowing itself (acne): along the normal and toward
  // the Sun, in shadow-map texels.
  const double normal_offset = 1.5 * light.pixel_m, sun_offset = 1.0 * light.pixel_m;
  auto visibility = [&](const Vec3& p) {
    const double x = (p.dot(light.u) - light.u0) / light.pixel_m - 0.5;
    const double y = (light.v0 - p.dot(light.v)) / light.pixel_m - 0.5;
    const double d = (light.depth_m - p.dot(light.w)) / light_range;
    const double x0 = std::floor(x), y0 = std::floor(y), tx = x - x0, ty = y - y0;
    double v = 0.0;
    for (int dy = 0; dy <= 1; ++dy)
      for (int dx = 0; dx <= 1; ++dx) {
        const int ix = static_cast<int>(x0) + dx, iy = static_cast<int>(y0) + dy;
        double lit = 1.0;  // outside the map: nothing in front
        if (ix >= 0 && iy >= 0 && ix < depth.width && iy < depth.height)
          lit = d <= static_cast<double>(depth.depth[static_cast<size_t>(iy) * depth.width + ix]) ? 1.0 : 0.0;
        v += lit * (dx ? tx : 1.0 - tx) * (dy ? ty : 1.0 - ty);
      }
    return v;
  };

  std::vector<raster::SunDiskRule> disk_rules;
  for (int points : disk_sizes) disk_rules.push_back(raster::sun_disk_rule(sun, points));

  tbb::parallel_for(tbb::blocked_range<int>(0, f.sub.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < f.sub.width; ++x) {
        const size_t i = static_cast<size_t>(y) * f.sub.width + x;
        const float* g0 = &f.g.g0[4 * i];
        const float* g1 = &f.g.g1[4 * i];
        const int part = static_cast<int>(std::lround(g0[3])) - 1;
        if (part < 0) continue;
        const int prim = static_cast<int>(std::lround(g1[3]));
        const Part& pm = model.parts[static_cast<size_t>(part)];
        const Eigen::Matrix3d rot = pose.body_from_part[static_cast<size_t>(part)].linear();
        const Vec3 ng = rot * tri_normal[static_cast<size_t>(part)][static_cast<size_t>(prim)].cast<double>();
        if (ng.dot(wo) <= 0.0) {  // back face: one-sided surfaces absorb from behind
          f.n_shade[i] = (-ng).cast<float>();
          continue;
        }
        const Vec3 p(g0[0], g0[1], g0[2]);
        Vec3 n_part = tri_normal[static_cast<size_t>(part)][static_cast<size_t>(prim)].cast<double>();
        bool flat = true;
        if (!pm.mesh.normals.empty()) {
          const Vec3 cand = Vec3(g1[0], g1[1], g1[2]).normalized();
          if ((rot * cand).dot(wo) > 0.0) n_part = cand, flat = false;
        }
        Vec3 n_shade = rot * n_part;
        const std::uint16_t mi = pm.mesh.material_of_triangle[static_cast<size_t>(prim)];
        const MaterialInstance& mat = materials[mi];
        if (mat.roughness) {
          const ShadingFrame fp = flat ? facet_frames[static_cast<size_t>(part)][static_cast<size_t>(prim)]
                                       : ShadingFrame::from_normal_tangent(n_part, Vec3::UnitX());
          const Vec3 p_part =
              rot.transpose() * (p - pose.body_from_part[static_cast<size_t>(part)].translation());
          const Vec3 ns = rot * mat.roughness->perturb(fp, p_part);
          if (ns.dot(wo) > 0.0) n_shade = ns;
        }
        f.n_shade[i] = n_shade.cast<float>();
        const ShadingFrame frame = ShadingFrame::from_normal_tangent(n_shade, rot.col(0));
        const Vec3 wi_l = frame.to_local(sun);
        if (!(ng.dot(sun) > 0.0 && wi_l.z() > 0.0)) continue;
        const double vis = visibility(p + ng * normal_offset + sun * sun_offset);
        f.lit[i] = static_cast<float>(vis);
        if (vis <= 0.0) continue;
        const Vec3 wo_l = frame.to_local(wo);
        const raster::SunDiskRule& rule = disk_rules[static_cast<size_t>(mat.disk_rule)];
        const double cos_mirror = -wo_l.x() * wi_l.x() - wo_l.y() * wi_l.y() + wo_l.z() * wi_l.z();
        if (rule.dirs.size() == 1 || !(cos_mirror > mat.disk_cos_cut)) {  // the point Sun: all this lobe needs here
          const Spectrum fr = mat.bxdf->f(wo_l, wi_l);
          for (int b = 0; b < nb; ++b)
            f.radiance[static_cast<size_t>(b) * n + i] = static_cast<float>(fr[b] * wi_l.z() * vis);
          continue;
        }
        // Narrow lobe: the BRDF averaged over the Sun's disk (fixed rule, fixed order).
        std::array<double, kMaxBands> acc{};
        for (size_t k = 0; k < rule.dirs.size(); ++k) {
          const Vec3 wk = frame.to_local(rule.dirs[k]);
          if (!(wk.z() > 0.0 && ng.dot(rule.dirs[k]) > 0.0)) continue;
          const Spectrum fr = mat.bxdf->f(wo_l, wk);
          for (int b = 0; b < nb; ++b) acc[static_cast<size_t>(b)] += rule.weights[k] * fr[b] * wk.z();
        }
        for (int b = 0; b < nb; ++b)
          f.radiance[static_cast<size_t>(b) * n + i] = static_cast<float>(acc[static_cast<size_t>(b)] * vis);
      }
  });
  return f;
}

RenderResult RasterEngine::render(const Pose& pose, const ViewGeometry& view, SampleKey, FrameImages* images) const {
  const auto t0 = std::chrono::steady_clock::now();
  const Vec3 sun = unit_dir(view.sun_dir_body, "view.sun_dir_body");
  const Vec3 obs = unit_dir(view.obs_dir_body, "view.obs_dir_body");
  const Impl::Frame f = impl_->shade(pose, sun, obs, settings_.resolution);
  const int nb = impl_->n_bands, n = f.sub.width * f.sub.height;
  const double a_sub = f.sub.pixel_m * f.sub.pixel_m;
  std::uint64_t shaded = 0;
  for (int i = 0; i < n; ++i) shaded += f.g.g0[4 * static_cast<size_t>(i) + 3] > 0.5f ? 1 : 0;
  RenderResult r;
  r.bands.resize(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    double sum = 0.0;  // sequential, fixed order: identical for any thread count
    for (int i = 0; i < n; ++i) sum += f.radiance[static_cast<size_t>(b) * n + i];
    r.bands[static_cast<size_t>(b)] = {a_sub * sum, 0.0, shaded};
  }
  r.spp = kSupersample * kSupersample;
  r.width = f.cam.width;
  r.height = f.cam.height;
  r.frame_area_m2 = f.cam.frame_area_m2();
  r.rays = 0;
  if (images) {
    const int W = f.cam.width, H = f.cam.height, s = kSupersample;
    images->width = W;
    images->height = H;
    images->pixel_size_m = f.cam.pixel_m;
    images->bands = settings_.bands;
    images->radiance.assign(static_cast<size_t>(nb), std::vector<float>(static_cast<size_t>(W) * H, 0.0f));
    images->variance.assign(static_cast<size_t>(nb), std::vector<float>(static_cast<size_t>(W) * H, 0.0f));
    images->samples.assign(static_cast<size_t>(W) * H, static_cast<std::uint32_t>(s * s));
    for (int b = 0; b < nb; ++b)
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          double acc = 0.0;
          for (int sy = 0; sy < s; ++sy)
            for (int sx = 0; sx < s; ++sx)
              acc += f.radiance[static_cast<size_t>(b) * n + static_cast<size_t>(y * s + sy) * f.sub.width + (x * s + sx)];
          images->radiance[static_cast<size_t>(b)][static_cast<size_t>(y) * W + x] = static_cast<float>(acc / (s * s));
        }
  }
  r.render_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RgbImage RasterEngine::draw_view(DebugView kind, const Pose& pose, const ViewGeometry& view,
                                 const OverlayInfo& overlay) const {
  const Vec3 sun = unit_dir(view.sun_dir_body, "view.sun_dir_body");
  const Vec3 obs = unit_dir(view.obs_dir_body, "view.obs_dir_body");
  const Impl::Frame f = impl_->shade(pose, sun, obs, settings_.resolution, true);
  raster::ViewInputs in{f.cam, f.sub, kSupersample, f.g, f.radiance, f.lit, f.n_shade, impl_->model, pose, sun, obs};
  return raster::compose_view(kind, in, overlay);
}

std::unique_ptr<RasterEngine> make_raster_engine(const Model& model, const MaterialLibrary& materials,
                                                 const RenderSettings& settings) {
  validate_common_settings(settings);
  return std::make_unique<RasterEngine>(model, materials, settings);
}

}  // namespace glint::render
