// glint bands: the photometric bands Glint knows (assets/bands/bands.json), with the Sun's
// magnitude, wavelengths and default extinction, as CSV (default) or JSON.
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

#include "dynamics/core/error.hpp"
#include "renderer/photometry/band.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/output_file.hpp"
#include "server/cli/global_options.hpp"
#include "server/output/lightcurve_writer.hpp"
#include "server/output/number_format.hpp"

namespace glint::cli {

namespace {
std::string bands_csv(const std::vector<render::Band>& bands) {
  std::string s = "name,system,sun_mag_1au,lambda_eff_um,lambda_pivot_um,extinction_per_airmass,description\n";
  for (const auto& b : bands) {
    s += b.name + "," + render::to_string(b.system) + ",";
    server::append_number(s, b.sun_mag_1au);
    s += ",";
    server::append_number(s, render::metres_to_display_um(b.lambda_eff_m));
    s += ",";
    server::append_number(s, render::metres_to_display_um(b.lambda_pivot_m));
    s += ",";
    server::append_number(s, b.extinction_per_airmass);
    s += ",\"" + b.description + "\"\n";
  }
  return s;
}
}  // namespace

Command add_bands_command(CLI::App& app, const GlobalOptions& global) {
  auto* sub = app.add_subcommand("bands", "List the photometric bands (Sun magnitude, wavelengths, extinction)");
  auto opts = std::make_shared<OutputOptions>();
  add_output_options(*sub, *opts);
  return {sub, [&global, opts] {
            const auto bands = render::load_bands(assets_dir(global));
            const std::string text = opts->format == "json"
                                         ? server::bands_metadata(bands, false).dump(2) + "\n"
                                         : bands_csv(bands);
            OutputFile output(opts->out, "--out");
            output.open() << text;
            output.commit();  // checks the write: a full disk is exit 3, not a silent truncation
          }};
}

}  // namespace glint::cli
