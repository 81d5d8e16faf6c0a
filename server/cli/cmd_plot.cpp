// glint plot <lightcurve.csv>: (re)draws lightcurve.png from a light-curve table.
#include <string>

#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"
#include "server/cli/output_file.hpp"
#include "server/plots/plots_module.hpp"
#include "server/output/read_lightcurve.hpp"

namespace glint::cli {

Command add_plot_command(CLI::App& app, const GlobalOptions& global) {
  auto* sub = app.add_subcommand("plot", "Draw lightcurve.png (magnitude vs time) from a lightcurve.csv");
  struct Opts {
    std::string csv, out, title, time_unit = "auto";
    int width = 1200, height = 700;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("lightcurve", o->csv, "A lightcurve.csv written by glint simulate")->required();
  sub->add_option("--out,-o", o->out, "PNG to write (default: lightcurve.png next to the CSV)");
  sub->add_option("--title", o->title, "Plot title (default: the CSV's file name)");
  sub->add_option("--time-unit", o->time_unit, "Time axis unit")
      ->check(CLI::IsMember({"auto", "s", "min", "h"}))
      ->capture_default_str();
  sub->add_option("--width", o->width, "Image width [px]")->check(CLI::Range(400, 10000))->capture_default_str();
  sub->add_option("--height", o->height, "Image height [px]")->check(CLI::Range(300, 10000))->capture_default_str();
  return {sub, [o] {
            server::PlotSeries s = server::read_plot_series_csv(o->csv);
            s.title = o->title.empty() ? o->csv : o->title;
            std::string out = o->out;
            if (out.empty()) {
              const auto slash = o->csv.find_last_of('/');
              out = (slash == std::string::npos ? std::string() : o->csv.substr(0, slash + 1)) + "lightcurve.png";
            }
            write_images_via_temp(out, "--out", [&](const std::string& t) {
              server::plots().write_lightcurve_png(s, t, {o->width, o->height, o->time_unit});
              return std::vector<std::string>{t};
            });
          }};
}

}  // namespace glint::cli
