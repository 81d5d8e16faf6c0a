// Lomb-Scargle powers and FAPs against astropy, the FFT spectrum against numpy, on fixtures
// made by tests/reference/analysis/generate_analysis_fixtures.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server/analysis/fft_spectrum.hpp"
#include "server/analysis/lomb_scargle.hpp"

using namespace glint::analysis;

namespace {
std::string fixture(const std::string& name) { return std::string(GLINT_TEST_DIR) + "/reference/analysis/" + name; }

// Columns of a CSV (after '#' comments and the header line).
std::vector<std::vector<double>> read_csv(const std::string& name) {
  std::ifstream in(fixture(name));
  REQUIRE(in.good());
  std::string line;
  bool header = true;
  std::vector<std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    std::size_t c = 0;
    while (std::getline(ss, cell, ',')) {
      if (cols.size() <= c) cols.emplace_back();
      cols[c++].push_back(std::stod(cell));
    }
  }
  return cols;
}
}  // namespace

TEST_CASE("GLS power matches astropy LombScargle to 1e-6 (weighted and unweighted)", "[analysis][reference]") {
  const auto series = read_csv("ls_series.csv");
  const auto ref = read_csv("ls_power.csv");
  std::ifstream g(fixture("ls_grid.txt"));
  FrequencyGrid grid;
  g >> grid.f_min_hz >> grid.df_hz >> grid.count;
  REQUIRE(grid.count == ref[0].size());
  TimeSeries s{series[0], series[1], series[2]};
  const std::vector<double> pw = lomb_scargle_power(s, grid);
  TimeSeries u{series[0], series[1], {}};
  const std::vector<double> pu = lomb_scargle_power(u, grid);
  double worst_w = 0.0, worst_u = 0.0;
  for (std::size_t k = 0; k < grid.count; ++k) {
    REQUIRE(grid.at(k) == Approx(ref[0][k]).epsilon(1e-12));
    worst_w = std::max(worst_w, std::abs(pw[k] - ref[1][k]));
    worst_u = std::max(worst_u, std::abs(pu[k] - ref[2][k]));
  }
  INFO("max |dP| weighted " << worst_w << ", unweighted " << worst_u);
  CHECK(worst_w < 1e-6);
  CHECK(worst_u < 1e-6);
}

TEST_CASE("Baluev and single-frequency FAPs match astropy to 1e-6 relative", "[analysis][reference]") {
  const auto series = read_csv("ls_series.csv");
  const auto ref = read_csv("ls_fap.csv");
  std::ifstream g(fixture("ls_grid.txt"));
  FrequencyGrid grid;
  g >> grid.f_min_hz >> grid.df_hz >> grid.count;
  TimeSeries s{series[0], series[1], series[2]};
  TimeSeries u{series[0], series[1], {}};
  REQUIRE(ref.size() == 5);
  for (std::size_t i = 0; i < ref[0].size(); ++i) {
    INFO("power " << ref[0][i]);
    const double f_max = ref[4][i];  // astropy's f_max after snapping to its grid
    CHECK(f_max == Approx(grid.f_max_hz()).epsilon(1e-3));
    CHECK(false_alarm_probability(ref[0][i], s, f_max) == Approx(ref[1][i]).epsilon(1e-6));
    CHECK(false_alarm_probability(ref[0][i], u, f_max) == Approx(ref[2][i]).epsilon(1e-6));
    CHECK(false_alarm_single(ref[0][i], s.size()) == Approx(ref[3][i]).epsilon(1e-6));
  }
}

TEST_CASE("FFT power spectrum matches numpy.fft.rfft (zero padded 4x)", "[analysis][reference]") {
  const auto series = read_csv("fft_series.csv");
  const auto ref = read_csv("fft_spectrum.csv");
  TimeSeries s{series[0], series[1], {}};
  const Spectrum sp = fft_power_spectrum(s, 4);
  REQUIRE(sp.power.size() == ref[0].size());
  const double n = static_cast<double>(s.size());
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < sp.power.size(); ++k) {
    CHECK(sp.frequency_hz[k] == Approx(ref[0][k]).epsilon(1e-12).margin(1e-15));
    const double a_ref = 2.0 * ref[1][k] / n;
    worst = std::max(worst, std::abs(std::sqrt(sp.power[k]) - a_ref));
    peak = std::max(peak, a_ref);
  }
  INFO("max |dA| " << worst << " of peak amplitude " << peak);
  CHECK(worst < 1e-9 * peak);
}
