#pragma once
// An in-memory sink: the compact series of a light curve (t, magnitude and its 1σ per band,
// flags), about 8 (1 + 2 bands) + 4 bytes per epoch. What the survey analysis consumes;
// nothing is written to disk. Rows may arrive in any order (each lands at its index).
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "server/output/lightcurve_row.hpp"
#include "server/pipeline/row_sink.hpp"

namespace glint::server {

struct LightCurveSeries {
  std::vector<std::string> bands;              ///< band names, as in the layout
  std::vector<double> t_s;                     ///< [s] since the first epoch, by epoch index
  std::vector<std::vector<double>> mag;        ///< [band][epoch] magnitude, NaN where there is none
  std::vector<std::vector<double>> mag_sigma;  ///< [band][epoch] 1σ of mag, NaN where there is none
  std::vector<std::uint32_t> flags;            ///< kFlag* bits per epoch
  nlohmann::json metadata;                     ///< what finish() received
};

class SeriesSink final : public RowSink {
 public:
  /// A series of `rows` epochs of `layout`.
  SeriesSink(const LightCurveLayout& layout, std::uint64_t rows);

  /// Thread-safe. InternalError for a row breaking the contract (check_row), an index out of
  /// range or pushed twice. Ignored after abort().
  void push(LightCurveRow row) override;
  void abort() noexcept override;
  /// InternalError if a row is missing or after abort().
  void finish(const nlohmann::json& metadata) override;

  bool finished() const;
  bool aborted() const;
  /// The series (complete only once finished()).
  const LightCurveSeries& series() const { return series_; }

 private:
  LightCurveLayout layout_;
  mutable std::mutex mu_;
  LightCurveSeries series_;
  std::vector<bool> present_;
  std::uint64_t received_ = 0;
  bool finished_ = false, aborted_ = false;
};

}  // namespace glint::server
