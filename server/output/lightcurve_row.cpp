#include "server/output/lightcurve_row.hpp"

#include <stdexcept>

namespace glint::server {

const std::vector<std::string>& flag_names() {
  static const std::vector<std::string> names = {"umbra",      "penumbra", "below_horizon", "below_min_elevation",
                                                 "daylight", "no_signal", "noise_target_missed"};
  return names;
}

std::string format_flags(std::uint32_t flags) {
  std::string s;
  const auto& names = flag_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (flags & (1u << i)) s += (s.empty() ? "" : ";") + names[i];
  return s;
}

std::uint32_t parse_flags(const std::string& text) {
  std::uint32_t flags = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(';', start);
    if (end == std::string::npos) end = text.size();
    const std::string name = text.substr(start, end - start);
    const auto& names = flag_names();
    std::size_t i = 0;
    while (i < names.size() && names[i] != name) ++i;
    if (i == names.size()) throw std::invalid_argument("unknown light-curve flag '" + name + "'");
    flags |= 1u << i;
    start = end + 1;
  }
  return flags;
}

std::vector<std::string> lightcurve_columns(const LightCurveLayout& layout) {
  std::vector<std::string> c = {"epoch_utc", "t_s"};
  for (const auto& b : layout.bands) {
    c.push_back("mag_" + b);
    c.push_back("mag_" + b + "_sigma");
    c.push_back("intensity_" + b + "_m2");
  }
  for (const char* n : {"phase_angle_deg", "range_m", "az_deg", "el_deg", "airmass", "sunlit_fraction",
                        "sun_dir_body_x", "sun_dir_body_y", "sun_dir_body_z", "obs_dir_body_x", "obs_dir_body_y",
                        "obs_dir_body_z", "q_w", "q_x", "q_y", "q_z", "flags"})
    c.emplace_back(n);
  // Added columns (after the contract prefix, so positional readers of the contract keep working).
  for (const auto& b : layout.bands) c.push_back("intensity_" + b + "_sigma_m2");
  for (const auto& b : layout.bands) c.push_back("extinction_" + b + "_mag");
  for (const char* n : {"omega_body_x_rad_s", "omega_body_y_rad_s", "omega_body_z_rad_s"}) c.emplace_back(n);
  for (const auto& e : layout.extra_columns) c.push_back(e);
  return c;
}

}  // namespace glint::server
