#include "server/scenario/scenario_variant.hpp"

#include "dynamics/core/error.hpp"
#include "dynamics/time/epoch.hpp"

namespace glint::server {

Scenario derive_scenario(const Scenario& base, const nlohmann::json& merge_patch) {
  nlohmann::json doc = base.source;
  doc.merge_patch(merge_patch);
  return parse_scenario(doc, base.base_dir);  // relative paths keep resolving against the base's folder
}

void restrict_to_epoch(Scenario& sc, const Epoch& epoch, const std::string& field) {
  const double offset_s = epoch - sc.time.start;
  if (offset_s < 0.0)
    throw InputError(ErrorCode::out_of_range, field,
                     "must not be before the scenario's start_utc " + format_iso8601_utc(sc.time.start) +
                         " (the attitude's initial state is given there), got " + format_iso8601_utc(epoch));
  sc.time.offsets_s = {offset_s};
}

}  // namespace glint::server
