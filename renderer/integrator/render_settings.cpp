#include "renderer/integrator/render_settings.hpp"

#include <cmath>
#include <set>
#include <type_traits>

#include "dynamics/core/error.hpp"
#include "renderer/material/spectrum.hpp"

namespace glint::render {

namespace {

template <typename T>
std::string range_text(const SettingSpec<T>& s) {
  auto num = [](T v) {
    std::string t = std::to_string(v);
    if constexpr (std::is_floating_point_v<T>) {  // "0.300000" -> "0.3"
      t.erase(t.find_last_not_of('0') + 1);
      if (t.back() == '.') t.pop_back();
    }
    return t;
  };
  return "[" + num(s.min) + ", " + num(s.max) + "]";
}

void check_int(const SettingSpec<int>& s, int value) {
  if (value < s.min || value > s.max)
    throw InputError(ErrorCode::invalid_value, s.key, "expected an integer in " + range_text(s) + ", got " + std::to_string(value));
}

void check_real(const SettingSpec<double>& s, double value) {
  if (!std::isfinite(value) || value < s.min || value > s.max)
    throw InputError(ErrorCode::invalid_value, s.key, "expected a number in " + range_text(s) + ", got " + std::to_string(value));
}

}  // namespace

void validate_common_settings(const CommonRenderSettings& s) {
  if (s.bands.empty()) throw InputError(ErrorCode::invalid_value, "bands", "expected at least one band");
  if (s.bands.size() > static_cast<size_t>(kMaxBands))
    throw InputError(ErrorCode::invalid_value, "bands", "at most " + std::to_string(kMaxBands) + " bands");
  std::set<std::string> seen;
  for (const auto& b : s.bands) {
    if (band_index(b) < 0) {
      std::string known;
      for (const auto& n : known_band_names()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(ErrorCode::unknown_band, "bands", "unknown band '" + b + "' (known: " + known + ")");
    }
    if (!seen.insert(b).second) throw InputError(ErrorCode::invalid_value, "bands", "band '" + b + "' given twice");
  }
  check_int(setting::resolution, s.resolution);
  check_real(setting::earth_albedo, s.earth_albedo);
}

void validate_path_trace_settings(const PathTraceSettings& s) {
  check_int(setting::spp, s.spp);
  check_real(setting::target_noise, s.target_rel_noise);
  check_int(setting::max_spp, s.max_spp);
  if (s.target_rel_noise > 0.0 && s.max_spp < s.spp)
    throw InputError(ErrorCode::invalid_value, "max_spp", "expected ≥ spp (" + std::to_string(s.spp) + "), got " +
                                                     std::to_string(s.max_spp));
  check_int(setting::max_depth, s.max_depth);
}

void validate_render_settings(const RenderSettings& s) {
  validate_common_settings(s);
  validate_path_trace_settings(s);
}

std::string flag_of_setting(const std::string& key) {
  if (key == setting::target_noise.key) return setting::target_noise.flag;
  if (key == setting::max_spp.key) return setting::max_spp.flag;
  if (key == setting::max_depth.key) return setting::max_depth.flag;
  if (key == setting::earth_albedo.key) return setting::earth_albedo.flag;
  return "--" + key;
}

}  // namespace glint::render
