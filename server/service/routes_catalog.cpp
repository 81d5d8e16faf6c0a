// GET /v1/models, /v1/models/{name} (descriptor and mass properties, as `glint models show`),
// /v1/models/{name}/preview.png, /v1/bands, /v1/sites.
#include <cmath>

#include "renderer/film/image_io.hpp"
#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/model/load_model.hpp"
#include "renderer/photometry/band.hpp"
#include "renderer/scene/model_source.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/output/model_summary.hpp"
#include "server/service/api_error.hpp"
#include "server/service/request_checks.hpp"
#include "server/service/service_context.hpp"

#include <filesystem>

namespace glint::service {

namespace {

std::string checked_model(const PathParams& p) {
  const std::string& name = p.at("name");
  check_name(name, "name");
  return name;
}

render::Model load_named(ServiceContext& ctx, const std::string& name) {
  try {
    return render::load_model(ctx.config.assets_dir + "/models", name);
  } catch (const InputError& e) {
    throw ApiError(404, std::string(e.code_name()), e.message(), "name");
  }
}

}  // namespace

void add_catalog_routes(Router& r, ServiceContext& ctx) {
  r.add("GET", "/v1/models", [&ctx](const http::HttpRequest&, const PathParams&) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : render::list_models(ctx.config.assets_dir + "/models"))
      a.push_back({{"name", s.name}, {"model", s.model}, {"preset", s.is_preset}, {"description", s.description}});
    return json_response(200, {{"models", a}});
  });

  r.add("GET", "/v1/models/{name}", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const render::Model m = load_named(ctx, checked_model(p));
    return json_response(200, server::model_summary_json(m, render::default_angles(m)));
  });

  // A 128-pixel view from a fixed body-frame direction pair (phase 60°), lit by the Sun.
  r.add("GET", "/v1/models/{name}/preview.png", [&ctx](const http::HttpRequest&, const PathParams& p) {
    const render::Model m = load_named(ctx, checked_model(p));
    AdmissionGate::Ticket ticket = enter_gate(ctx);
    const render::MaterialLibrary materials = render::MaterialLibrary::load_directory(ctx.config.assets_dir + "/materials");
    render::RenderSettings s;
    s.spp = 16;
    s.resolution = 128;
    s.max_depth = 3;
    const Eigen::Vector3d sun = Eigen::Vector3d(1, 0.5, 0.6).normalized();
    const Eigen::Vector3d obs = Eigen::Vector3d(1, -0.6, 0.3).normalized();
    const auto engine = render::make_path_tracer(m, materials, s);
    render::FrameImages images;
    engine->render(render::pose_model(m, render::default_angles(m)), render::ViewGeometry{sun, obs, std::nullopt}, 0, &images);
    const std::string path = ctx.config.data_dir + "/tmp/preview-" + new_job_id() + ".png";
    render::write_frame(path, images, {});
    http::HttpResponse res;
    try {
      res = file_response(path, "image/png", "the preview");
    } catch (...) {
      std::filesystem::remove(path);
      throw;
    }
    std::filesystem::remove(path);
    return res;
  });

  r.add("GET", "/v1/bands", [&ctx](const http::HttpRequest&, const PathParams&) {
    return json_response(200, {{"bands", server::bands_metadata(render::load_bands(ctx.config.assets_dir), false)}});
  });

  r.add("GET", "/v1/sites", [&ctx](const http::HttpRequest&, const PathParams&) {
    return json_response(200, {{"sites", nlohmann::json::parse(read_whole_file(ctx.config.assets_dir + "/sites.json", "the site list"))}});
  });
}

}  // namespace glint::service
