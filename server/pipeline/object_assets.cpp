#include "server/pipeline/object_assets.hpp"

#include <chrono>

#include "renderer/model/articulation.hpp"
#include "server/pipeline/scenario_objects.hpp"

namespace glint::server {
namespace {
nlohmann::json object_source(const Scenario& s) {
  auto section = [&](const char* key) { return s.source.contains(key) ? s.source.at(key) : nlohmann::json(); };
  return {{"object", section("object")}, {"render", section("render")}};
}


using Clock = std::chrono::steady_clock;

std::shared_ptr<const ObjectAssets> build(const Scenario& scenario, ObjectReferences refs, int threads, Clock::time_point t0) {
  auto a = std::make_shared<ObjectAssets>();
  a->bands = std::move(refs.bands);
  a->model = std::move(refs.model);
  a->materials = std::move(refs.materials);
  a->base_angles = render::default_angles(a->model);
  // The engine refers to the model and materials above, which live as long as it does.
  a->engine = make_engine(a->model, a->materials, scenario.render, threads);
  a->source = object_source(scenario);
  a->build_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return a;
}
}  // namespace

bool ObjectAssets::fits(const Scenario& scenario) const { return object_source(scenario) == source; }

std::shared_ptr<const ObjectAssets> build_object_assets(const Scenario& scenario, ObjectReferences refs, int threads) {
  return build(scenario, std::move(refs), threads, Clock::now());
}

std::shared_ptr<const ObjectAssets> build_object_assets(const Scenario& scenario, const std::string& assets_dir,
                                                        int threads) {
  const auto t0 = Clock::now();
  return build(scenario, check_object_references(scenario, assets_dir), threads, t0);
}

}  // namespace glint::server
