#pragma once
// Photometric bands: the Sun's apparent magnitude at 1 au, the band's wavelengths and a
// default atmospheric extinction coefficient. Loaded from assets/bands/bands.json
// (sources and the definition of the `clear` band: docs/photometry.md).
//
// | field                     | unit        | meaning                                            |
// |---------------------------|-------------|----------------------------------------------------|
// | name                      | -           | "U" "B" "V" "R" "I" "g" "r" "i" "z" "clear"         |
// | system                    | -           | magnitude system of sun_mag_1au (Vega or AB)        |
// | sun_mag_1au               | mag         | apparent magnitude of the Sun seen from 1 au        |
// | lambda_eff_m / pivot_m    | m           | effective / pivot wavelength                        |
// | extinction_per_airmass    | mag/airmass | default k_b for a good site (ESO La Silla curve)    |
#include <string>
#include <vector>

namespace glint::render {

enum class MagnitudeSystem { vega, ab };

const char* to_string(MagnitudeSystem system);

/// [m] -> [um] for display, rounded to 1e-9 um so 0.4673e-6 m prints as 0.4673.
double metres_to_display_um(double metres);

struct Band {
  std::string name;
  std::string description;
  MagnitudeSystem system = MagnitudeSystem::vega;
  double sun_mag_1au = 0.0;             ///< [mag] apparent magnitude of the Sun at 1 au
  double lambda_eff_m = 0.0;            ///< [m] effective wavelength
  double lambda_pivot_m = 0.0;          ///< [m] pivot wavelength
  double extinction_per_airmass = 0.0;  ///< [mag/airmass] default k_b
};

/// Tabulated extinction curve the default k_b were read from (kept for documentation/tests).
struct ExtinctionCurve {
  std::string source;
  std::vector<double> lambda_m;           ///< [m] ascending
  std::vector<double> k_mag_per_airmass;  ///< [mag/airmass]
  /// Linear interpolation; throws InputError outside the tabulated range.
  double at(double lambda_m) const;
};

struct BandTable {
  std::vector<Band> bands;
  ExtinctionCurve extinction;
};

/// Reads <assets_dir>/bands/bands.json. Throws InputError naming the file and JSON pointer.
BandTable load_band_table(const std::string& assets_dir);
/// The bands of load_band_table, in file order.
std::vector<Band> load_bands(const std::string& assets_dir);

/// The band called `name` (case-sensitive: "r" is Sloan r', "R" Cousins R). Throws
/// InputError(ErrorCode::unknown_band, where, ...) listing the known names.
const Band& find_band(const std::vector<Band>& bands, const std::string& name, const std::string& where = "");

}  // namespace glint::render
