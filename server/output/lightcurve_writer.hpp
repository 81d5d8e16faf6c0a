#pragma once
// Streaming light-curve writers: lightcurve.csv and lightcurve.json in one pass.
// Rows may arrive from parallel workers in any order; a reorder buffer writes them in epoch
// order as soon as the next index is present, so memory is bounded by how far out of order
// the workers run (reported as max_pending()), not by the number of epochs. A worker that
// claims epoch indices in ascending order (an atomic counter) and calls wait_for_slot(i)
// before computing epoch i keeps the buffer below `reorder_capacity` rows; this cannot
// deadlock, because the worker holding the oldest unwritten index never waits. Files are
// written under temporary names and renamed on finish(), so an interrupted run leaves no file that
// looks complete; the temporary names are unique per writer (<name>.<pid>-<n>.part), so two
// writers never share one. Number text: number_format.hpp (byte-identical for identical doubles).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <map>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>

#include "renderer/photometry/band.hpp"
#include "server/output/lightcurve_row.hpp"
#include "server/output/plot_series.hpp"
#include "server/pipeline/row_sink.hpp"

namespace glint::server {

struct LightCurveWriterOptions {
  std::string out_dir;                   ///< existing or creatable folder
  bool write_csv = true;                 ///< lightcurve.csv
  bool write_json = true;                ///< lightcurve.json
  bool collect_plot_series = true;       ///< keep PlotSeries for lightcurve.png
  std::optional<std::uint64_t> expected_rows;  ///< if set, finish() checks the count
  int epoch_decimals = 6;                ///< fractional digits of epoch_utc (0-9)
  std::size_t reorder_capacity = 1024;   ///< wait_for_slot() bound [rows]
};

class LightCurveWriter final : public RowSink {
 public:
  /// Creates out_dir if needed; throws InputError(ErrorCode::io_error, <the folder or file>, ...) if it cannot.
  LightCurveWriter(LightCurveLayout layout, LightCurveWriterOptions options);
  /// Without finish(): closes and removes the .part files.
  ~LightCurveWriter() override;
  LightCurveWriter(const LightCurveWriter&) = delete;
  LightCurveWriter& operator=(const LightCurveWriter&) = delete;

  /// Thread-safe. Throws InternalError for a row that breaks the contract (check_row, or a
  /// duplicate or already written index).
  void push(LightCurveRow row) override;
  /// Blocks until row `index` is within reorder_capacity of the oldest unwritten row (or the
  /// writer is aborted). Only for workers that claim indices in ascending order (an atomic
  /// counter); never from tbb::parallel_for bodies, whose ranges are not claimed in order.
  void wait_for_slot(std::uint64_t index) override;
  /// Gives up (a worker failed, or the run was cancelled): removes the temporary files, wakes
  /// every wait_for_slot, ignores later pushes. finish() then throws.
  void abort() noexcept override;

  /// Writes `metadata` as the "metadata" member of lightcurve.json (see make_run_metadata),
  /// closes the files and renames them into place. Throws InternalError if rows are missing.
  void finish(const nlohmann::json& metadata) override;

  const LightCurveLayout& layout() const { return layout_; }
  std::uint64_t rows_written() const;
  std::size_t max_pending() const;  ///< high-water mark of the reorder buffer [rows]
  /// The series collected for the plot (valid after finish()).
  const PlotSeries& plot_series() const { return plot_; }
  PlotSeries& plot_series() { return plot_; }
  std::string csv_path() const { return dir_ + "/lightcurve.csv"; }
  std::string json_path() const { return dir_ + "/lightcurve.json"; }

 private:
  void write_row(const LightCurveRow& row);  // caller holds mu_
  std::string csv_line(const LightCurveRow& row) const;
  std::string json_object(const LightCurveRow& row) const;

  LightCurveLayout layout_;
  LightCurveWriterOptions opt_;
  std::string dir_;
  std::vector<std::string> columns_;
  std::ofstream csv_, json_;
  std::string csv_part_, json_part_;  // temporary names until finish()
  mutable std::mutex mu_;
  std::condition_variable advanced_;
  std::map<std::uint64_t, LightCurveRow> pending_;
  std::uint64_t next_ = 0;
  std::size_t max_pending_ = 0;
  bool finished_ = false;
  bool aborted_ = false;
  PlotSeries plot_;
};

/// Inputs of the "metadata" object of lightcurve.json.
struct RunMetadata {
  nlohmann::json scenario;  ///< the input scenario, echoed
  std::string glint_version;
  std::uint64_t seed = 0;
  int threads = 0;
  std::vector<std::pair<std::string, double>> stage_timings_s;  ///< e.g. {"geometry", 0.8}
  nlohmann::json bands;     ///< per band: system, sun_mag_1au, extinction_per_airmass, applied
  nlohmann::json extra;     ///< anything else the pipeline reports (object or null)
};
nlohmann::json make_run_metadata(const RunMetadata& meta);
/// RunMetadata::bands for the bands used: {"V": {"description", "system", "sun_mag_1au",
/// "lambda_eff_um", "lambda_pivot_um", "extinction_per_airmass", "extinction_applied"}, ...}.
nlohmann::json bands_metadata(const std::vector<render::Band>& bands, bool extinction_applied);

}  // namespace glint::server
