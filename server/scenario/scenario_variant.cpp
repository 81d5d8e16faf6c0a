#include "server/scenario/scenario_variant.hpp"

namespace glint::server {

Scenario derive_scenario(const Scenario& base, const nlohmann::json& merge_patch) {
  nlohmann::json doc = base.source;
  doc.merge_patch(merge_patch);
  return parse_scenario(doc, base.base_dir);  // relative paths keep resolving against the base's folder
}

}  // namespace glint::server
