// glint analyze: frequency analysis of one light curve (any CSV with t_s or epoch_utc and
// mag_<band> columns): prewhitened peaks with FAP and harmonic labels, PDM / string length,
// candidate (P_phi, P_psi) pairs; a periodogram PNG and a phase-folded PNG.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "dynamics/core/error.hpp"
#include "server/analysis/analyze_curve.hpp"
#include "server/plots/plots_module.hpp"
#include "server/analysis/series_csv.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/global_options.hpp"

namespace glint::cli {
namespace {

struct AnalyzeArgs {
  std::string csv, band, format = "table", plots, quantity = "mag", method = "lomb-scargle", weights = "sigma";
  int detrend = 2, peaks = 5;
  double fap = 0.01, fold_period_s = 0.0, min_ratio = 1.0;
  std::optional<double> p_phi_s, p_psi_s;
  bool no_plots = false;
};

void print_table(const analysis::CurveAnalysis& a, const analysis::CsvCurve& c) {
  std::printf("%s: %zu samples in band %s (%zu rows without a value skipped), baseline %.1f s, cadence %.3g s%s\n",
              "light curve", a.samples, c.band.c_str(), c.skipped, a.baseline_s, a.cadence_s,
              a.even ? ", evenly sampled" : ", uneven sampling");
  const std::string weights =
      c.series.weighted() ? "1/sigma^2 from mag_" + c.band + "_sigma" : "none (" + c.unweighted_because + ")";
  std::printf("resolution 1/T = %.4g Hz; quantity %s; weights %s\n", a.result.resolution_hz, a.quantity.c_str(),
              weights.c_str());
  if (!a.significant()) std::printf("no significant peak (FAP of the highest peak above the threshold)\n");
  std::printf("%4s %12s %10s %10s %9s %10s %9s %10s  %-16s %s\n", "rank", "f_hz", "f_sigma_hz", "period_s", "period_min",
              "amplitude", "power", "fap", "label", "note");
  for (std::size_t i = 0; i < a.peaks.size(); ++i) {
    const auto& p = a.peaks[i].peak;
    std::string label = a.peaks[i].label ? a.peaks[i].label->text() + (a.peaks[i].label->matched ? "" : "?") : "-";
    std::string note = p.significant ? "" : "not significant";
    if (p.alias_of) note += (note.empty() ? "" : "; ") + std::string("alias of #") + std::to_string(*p.alias_of + 1);
    std::printf("%4zu %12.6g %10.2g %10.2f %9.3f %10.4g %9.4f %10.3g  %-16s %s\n", i + 1, p.frequency_hz,
                p.frequency_sigma_hz, 1.0 / p.frequency_hz, 1.0 / p.frequency_hz / 60.0, p.amplitude, p.power, p.fap,
                label.c_str(), note.c_str());
  }
  if (a.pdm) std::printf("PDM best period %.2f s (theta %.3f)\n", a.pdm->best_period_s, a.pdm->best_statistic);
  if (a.string_length)
    std::printf("string-length best period %.2f s (theta %.3f)\n", a.string_length->best_period_s, a.string_length->best_statistic);
  if (!a.pairs.empty()) {
    std::printf("candidate (P_phi, P_psi) from the peaks alone (most peaks explained, lowest order, eq. 6.3 rms):\n");
    for (const auto& pp : a.pairs) {
      std::string labels;
      for (const auto& l : pp.labels) labels += (labels.empty() ? "" : " ") + (l.matched ? l.text() : std::string("?"));
      std::printf("  P_phi %8.2f s  P_psi %8.2f s  explains %d  order %d  rms %.4g  [%s]\n", pp.p_phi_s, pp.p_psi_s,
                  pp.explained, pp.total_order, pp.rms, labels.c_str());
    }
  }
}

}  // namespace

Command add_analyze_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<AnalyzeArgs>();
  CLI::App* sub = app.add_subcommand("analyze", "Frequency analysis of a light curve: peaks, FAPs, harmonic labels, PDM, plots");
  sub->add_option("lightcurve", o->csv, "CSV with t_s or epoch_utc and mag_<band> columns")->required();
  sub->add_option("--band", o->band, "Band to analyse (default: the first mag_<band> column)");
  sub->add_option("--format", o->format, "Output format")->check(CLI::IsMember({"table", "json"}))->capture_default_str();
  sub->add_option("--plots", o->plots, "Folder for periodogram.png and folded.png (default: next to the CSV)");
  sub->add_flag("--no-plots", o->no_plots, "Write no PNGs");
  sub->add_option("--quantity", o->quantity, "Analyse magnitudes or relative flux")->check(CLI::IsMember({"mag", "flux"}))->capture_default_str();
  sub->add_option("--method", o->method, "Where the peaks are searched")->check(CLI::IsMember({"lomb-scargle", "fft"}))->capture_default_str();
  sub->add_option("--weights", o->weights, "Weight samples by 1/sigma^2 from mag_<band>_sigma, or not (simulated curves: their Monte-Carlo sigma peaks on glints)")
      ->check(CLI::IsMember({"sigma", "none"}))->capture_default_str();
  sub->add_option("--detrend", o->detrend, "Polynomial order removed first (-1: none)")->check(CLI::Range(-1, 5))->capture_default_str();
  sub->add_option("--peaks", o->peaks, "Peaks to extract")->check(CLI::Range(1, 20))->capture_default_str();
  sub->add_option("--fap", o->fap, "False-alarm probability below which a peak is significant")->check(CLI::Range(1e-300, 1.0))->capture_default_str();
  sub->add_option("--p-phi", o->p_phi_s, "True P_phi [s] for labels (default: the CSV's p_phi_s column)")->check(CLI::PositiveNumber);
  sub->add_option("--p-psi", o->p_psi_s, "True P_psi [s] for labels (default: the CSV's p_psi_s column)")->check(CLI::PositiveNumber);
  sub->add_option("--fold-period", o->fold_period_s, "Period [s] of the folded plot (default: the PDM best)")->check(CLI::NonNegativeNumber);
  sub->add_option("--min-ratio", o->min_ratio, "Lower bound of P_psi/P_phi for candidate pairs (eq. 6.5/6.6)")->check(CLI::PositiveNumber)->capture_default_str();
  auto run = [o, &global]() {
    (void)global;
    analysis::CsvCurve c = analysis::read_series_csv(o->csv, o->band);
    if (o->weights == "none" && c.series.weighted()) {
      c.series.sigma.clear();
      c.unweighted_because = "--weights none";
    }
    analysis::AnalysisOptions ao;
    ao.quantity = o->quantity;
    ao.detrend_order = o->detrend;
    ao.peaks.max_peaks = o->peaks;
    ao.peaks.fap_threshold = o->fap;
    ao.peaks.estimator = o->method == "fft" ? analysis::Estimator::fft : analysis::Estimator::lomb_scargle;
    ao.p_phi_s = o->p_phi_s ? o->p_phi_s : c.p_phi_s;
    ao.p_psi_s = o->p_psi_s ? o->p_psi_s : c.p_psi_s;
    ao.pair_min_ratio = o->min_ratio;
    if (ao.p_phi_s.has_value() != ao.p_psi_s.has_value())
      throw InputError(ErrorCode::missing_field, ao.p_phi_s ? "--p-psi" : "--p-phi", "labels need both P_phi and P_psi");
    const analysis::CurveAnalysis a = analysis::analyze_series(c.series, ao);
    std::string png_periodogram, png_folded;
    if (!o->no_plots && !a.result.periodogram.power.empty()) {
      const std::filesystem::path in(o->csv);
      const std::filesystem::path dir = o->plots.empty() ? in.parent_path() : std::filesystem::path(o->plots);
      if (!dir.empty()) std::filesystem::create_directories(dir);
      const std::string stem = in.stem().string();
      png_periodogram = (dir / (stem + "_periodogram.png")).string();
      png_folded = (dir / (stem + "_folded.png")).string();
      server::plots().write_periodogram_png(a, in.filename().string() + " (" + c.band + ")", png_periodogram);
      server::plots().write_phase_folded_png(a, o->fold_period_s, in.filename().string(), png_folded);
    }
    if (o->format == "json") {
      nlohmann::json j = analysis::to_json(a);
      j["file"] = o->csv;
      j["band"] = c.band;
      j["rows"] = c.rows;
      j["rows_skipped"] = c.skipped;
      j["weighted"] = c.series.weighted();
      if (!c.series.weighted()) j["unweighted_because"] = c.unweighted_because;
      if (!png_periodogram.empty()) j["plots"] = {{"periodogram", png_periodogram}, {"folded", png_folded}};
      std::cout << j.dump(2) << "\n";
    } else {
      print_table(a, c);
      if (!png_periodogram.empty()) std::printf("wrote %s and %s\n", png_periodogram.c_str(), png_folded.c_str());
    }
  };
  return {sub, run};
}

}  // namespace glint::cli
