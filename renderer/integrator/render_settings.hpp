#pragma once
// What a render is asked for: the settings every engine reads (CommonRenderSettings) and the
// path tracer's own (PathTraceSettings), plus ONE table of their names, defaults and ranges.
// The scenario parser (server/scenario, key "render/<key>") and `glint render` (flag) both
// read this table, so the two front ends cannot drift apart.
#include <cstdint>
#include <string>
#include <vector>

namespace glint::render {

/// A numeric setting: key in a scenario's "render" object (also the `where` of validation
/// errors), the `glint render` flag, its default and its inclusive range.
template <typename T>
struct SettingSpec {
  const char* key;
  const char* flag;
  T default_value, min, max;
  const char* help;
};

namespace setting {
inline constexpr SettingSpec<int> spp{"spp", "--spp", 16, 2, 1 << 20,
                                      "Samples per pixel (even; the first pass with --target-noise)"};
// (a 1σ goal above 50% is no measurement; 1 was never accepted by scenarios)
inline constexpr SettingSpec<double> target_noise{"target_noise", "--target-noise", 0.0, 0.0, 0.5,
                                                  "Adaptive: target 1σ relative error per band (0 = off)"};
inline constexpr SettingSpec<int> max_spp{"max_spp", "--max-spp", 4096, 2, 1 << 24,
                                          "Adaptive: samples per pixel budget (≥ spp)"};
inline constexpr SettingSpec<int> max_depth{"max_depth", "--max-depth", 4, 1, 64,
                                            "Surface interactions per path (1 = direct light only)"};
inline constexpr SettingSpec<int> resolution{"resolution", "--resolution", 128, 1, 16384,
                                             "Pixels on the longer image side"};
inline constexpr SettingSpec<double> earth_albedo{"earth_albedo", "--earth-albedo", 0.3, 0.0, 1.0,
                                                  "Bond albedo of the Lambertian Earth"};
inline constexpr std::uint64_t seed_default = 1;
inline constexpr const char* engine_default = "pathtrace";
}  // namespace setting

/// The fields every engine reads.
struct CommonRenderSettings {
  std::vector<std::string> bands{"V"};  ///< band names (known_band_names()), distinct
  int resolution = setting::resolution.default_value;  ///< pixels along the longer side of the framed image
  std::uint64_t seed = setting::seed_default;
  bool earthshine = false;
  double earth_albedo = setting::earth_albedo.default_value;  ///< Bond albedo of the Lambertian Earth
};

/// The path tracer's own fields; other engines ignore them.
struct PathTraceSettings {
  int spp = setting::spp.default_value;     ///< sample budget per framed pixel (of the first pass, if adaptive)
  double target_rel_noise = setting::target_noise.default_value;  ///< adaptive: stop when σ/I ≤ this in every band; 0 = off
  int max_spp = setting::max_spp.default_value;      ///< adaptive: sample budget per pixel
  int max_depth = setting::max_depth.default_value;  ///< surface interactions per path (1 = direct light only)
};

/// Everything one engine is built with (an engine reads the parts that concern it).
struct RenderSettings : CommonRenderSettings, PathTraceSettings {};

/// Checks the common fields; InputError whose `where` is the table key ("bands", "resolution", ...).
void validate_common_settings(const CommonRenderSettings& settings);
/// Checks the path tracer's fields (ranges, max_spp ≥ spp when adaptive, ...), same convention.
void validate_path_trace_settings(const PathTraceSettings& settings);
/// Both of the above.
void validate_render_settings(const RenderSettings& settings);

/// The CLI flag of a table key ("target_noise" → "--target-noise"); "--" + key if not in the table.
std::string flag_of_setting(const std::string& key);

/// The engines this build provides (make_render_engine builds each), in help-text order.
/// Inline, so the scenario parser checks `render.engine` without linking the engines (the
/// fuzz targets build the parsers alone).
inline const std::vector<std::string>& render_engine_names() {
#if GLINT_HAVE_RASTER
  static const std::vector<std::string> names{"pathtrace", "raster"};
#else
  static const std::vector<std::string> names{"pathtrace"};  // built without OSMesa
#endif
  return names;
}

}  // namespace glint::render
