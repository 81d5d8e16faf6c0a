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
  // Within the scenario's own timeline: the attitude's initial state is given at start_utc, and
  // a numerical attitude integrates from there, so an epoch years later would run for hours.
  const double offset_s = epoch - sc.time.start, end_s = sc.time.offsets_s.empty() ? 0.0 : sc.time.offsets_s.back();
  if (!(offset_s >= 0.0 && offset_s <= end_s))
    throw InputError(ErrorCode::out_of_range, field,
                     "must lie within the scenario's timeline " + format_iso8601_utc(sc.time.start) + " to " +
                         format_iso8601_utc(sc.time.start + end_s) + " (the attitude's initial state is given at start_utc), got " +
                         format_iso8601_utc(epoch));
  sc.time.offsets_s = {offset_s};
}

}  // namespace glint::server
