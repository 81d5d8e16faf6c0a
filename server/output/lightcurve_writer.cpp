#include "server/output/lightcurve_writer.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "dynamics/core/error.hpp"
#include "dynamics/util/temp_files.hpp"
#include "server/output/number_format.hpp"
#include "server/output/table_writer.hpp"

namespace glint::server {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFormat = "glint-lightcurve/1";

// A temporary name no other writer (thread or process) uses: <final>.<pid>-<n>.part.
std::string part_name(const std::string& path) {
  static std::atomic<std::uint64_t> counter{0};
  return path + "." + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".part";
}

void open_part(std::ofstream& f, const std::string& part) {
  register_temp_file(part);  // removed if a signal stops the run (dynamics/util/temp_files.hpp)
  f.open(part, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(ErrorCode::io_error, part, "cannot create this file");
}

std::string row_error(const LightCurveRow& row, const std::string& what) {
  return "light-curve row " + std::to_string(row.index) + ": " + what;
}

// The light-curve columns (visit_columns) as the cells of a table row, in either format.
struct RowCells {
  TableText::Row row;
  int epoch_decimals;
  void epoch(const ColumnName&, const LightCurveRow* r) { row.text(format_iso8601_utc(r->epoch, epoch_decimals)); }
  void value(const ColumnName&, const std::optional<double>& v) { row.number(v); }
  void flags(const ColumnName&, const LightCurveRow* r) { row.flag_set(r->flags, flag_names()); }
};
}  // namespace

LightCurveWriter::LightCurveWriter(LightCurveLayout layout, LightCurveWriterOptions options)
    : layout_(std::move(layout)), opt_(std::move(options)), dir_(opt_.out_dir.empty() ? "." : opt_.out_dir),
      columns_(lightcurve_columns(layout_)),
      csv_text_(TableFormat::csv, kFormat, columns_),
      json_text_(TableFormat::json, kFormat, columns_, {{"bands", nlohmann::json(layout_.bands)}}) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw InputError(ErrorCode::io_error, dir_, "cannot create the output folder");
  if (opt_.epoch_decimals < 0 || opt_.epoch_decimals > 9)
    throw InternalError("LightCurveWriter: epoch_decimals must be 0-9");
  if (opt_.write_csv) {
    csv_part_ = part_name(csv_path());
    open_part(csv_, csv_part_);
    csv_ << csv_text_.head();
  }
  if (opt_.write_json) {
    json_part_ = part_name(json_path());
    open_part(json_, json_part_);
    json_ << json_text_.head();
  }
  plot_.bands = layout_.bands;
  plot_.mag.resize(layout_.bands.size());
}

LightCurveWriter::~LightCurveWriter() {
  if (finished_) return;
  std::error_code ec;
  if (csv_.is_open()) csv_.close();
  if (json_.is_open()) json_.close();
  if (!csv_part_.empty()) fs::remove(csv_part_, ec), unregister_temp_file(csv_part_);
  if (!json_part_.empty()) fs::remove(json_part_, ec), unregister_temp_file(json_part_);
}

void LightCurveWriter::push(LightCurveRow row) {
  check_row(layout_, row);
  std::lock_guard<std::mutex> lk(mu_);
  if (aborted_) return;
  if (finished_) throw InternalError("LightCurveWriter: push after finish");
  if (row.index < next_ || pending_.count(row.index))
    throw InternalError(row_error(row, "index pushed twice"));
  const std::uint64_t index = row.index;
  const std::uint64_t before = next_;
  if (index == next_) {
    write_row(row);  // the common case in order: no buffering
    ++next_;
  } else {
    pending_.emplace(index, std::move(row));
    max_pending_ = std::max(max_pending_, pending_.size());
  }
  for (auto it = pending_.begin(); it != pending_.end() && it->first == next_; it = pending_.erase(it)) {
    write_row(it->second);
    ++next_;
  }
  if (next_ != before) advanced_.notify_all();
}

void LightCurveWriter::wait_for_slot(std::uint64_t index) {
  std::unique_lock<std::mutex> lk(mu_);
  advanced_.wait(lk, [&] { return finished_ || aborted_ || index < next_ + opt_.reorder_capacity; });
}

void LightCurveWriter::abort() noexcept {
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (finished_) return;
    aborted_ = true;
    // Nothing that looks finished, and nothing left behind: the temporary files go now.
    std::error_code ec;
    if (csv_.is_open()) csv_.close();
    if (json_.is_open()) json_.close();
    if (!csv_part_.empty()) fs::remove(csv_part_, ec), unregister_temp_file(csv_part_);
    if (!json_part_.empty()) fs::remove(json_part_, ec), unregister_temp_file(json_part_);
  }
  advanced_.notify_all();
}

std::string LightCurveWriter::csv_line(const LightCurveRow& r) const {
  std::string s;
  s.reserve(64 * columns_.size());
  RowCells cells{csv_text_.row(s, r.index), opt_.epoch_decimals};
  visit_columns(layout_, &r, cells);
  cells.row.end();
  return s;
}

std::string LightCurveWriter::json_object(const LightCurveRow& r) const {
  std::string s;
  s.reserve(80 * columns_.size());
  RowCells cells{json_text_.row(s, r.index), opt_.epoch_decimals};
  visit_columns(layout_, &r, cells);
  cells.row.end();
  return s;
}

void LightCurveWriter::write_row(const LightCurveRow& r) {
  if (opt_.write_csv) csv_ << csv_line(r);
  if (opt_.write_json) json_ << json_object(r);  // the separator included
  if ((opt_.write_csv && !csv_) || (opt_.write_json && !json_))
    throw ComputeError(ErrorCode::io_error, "writing the light curve in " + dir_ + " failed (disk full?)");
  if (opt_.collect_plot_series) {
    plot_.t_s.push_back(r.t_s);
    for (std::size_t b = 0; b < r.bands.size(); ++b)
      plot_.mag[b].push_back(r.bands[b].mag ? *r.bands[b].mag : std::numeric_limits<double>::quiet_NaN());
    plot_.flags.push_back(r.flags);
  }
}

void LightCurveWriter::finish(const nlohmann::json& metadata) {
  std::lock_guard<std::mutex> lk(mu_);
  if (finished_) throw InternalError("LightCurveWriter: finish called twice");
  if (aborted_) throw InternalError("LightCurveWriter: finish after abort");
  if (!pending_.empty())
    throw InternalError("LightCurveWriter: row " + std::to_string(next_) + " never arrived (" +
                           std::to_string(pending_.size()) + " rows after it are waiting)");
  if (opt_.expected_rows && next_ != *opt_.expected_rows)
    throw InternalError("LightCurveWriter: " + std::to_string(next_) + " rows written, " +
                           std::to_string(*opt_.expected_rows) + " expected");
  if (opt_.write_json) json_ << json_text_.tail(metadata);
  for (auto* f : {&csv_, &json_}) {
    if (!f->is_open()) continue;
    f->close();
    if (!*f) throw ComputeError(ErrorCode::io_error, "closing the light curve in " + dir_ + " failed");
  }
  auto place = [](const std::string& part, const std::string& path) {
    std::error_code ec;
    fs::rename(part, path, ec);
    unregister_temp_file(part);
    if (ec) throw ComputeError(ErrorCode::io_error, "cannot rename " + part + " to " + path + ": " + ec.message());
  };
  if (opt_.write_csv) place(csv_part_, csv_path());
  if (opt_.write_json) place(json_part_, json_path());
  finished_ = true;
}

std::uint64_t LightCurveWriter::rows_written() const {
  std::lock_guard<std::mutex> lk(mu_);
  return next_;
}

std::size_t LightCurveWriter::max_pending() const {
  std::lock_guard<std::mutex> lk(mu_);
  return max_pending_;
}

nlohmann::json make_run_metadata(const RunMetadata& m) {
  nlohmann::json j;
  j["scenario"] = m.scenario;
  j["glint_version"] = m.glint_version;
  j["seed"] = m.seed;
  j["threads"] = m.threads;
  nlohmann::json timings = nlohmann::json::object();
  double total = 0.0;
  for (const auto& [stage, s] : m.stage_timings_s) {
    timings[stage] = s;
    total += s;
  }
  j["stage_timings_s"] = timings;
  j["stage_timings_total_s"] = total;
  j["bands"] = m.bands.is_null() ? nlohmann::json::object() : m.bands;
  j["flags_vocabulary"] = flag_names();
  if (!m.extra.is_null()) j["extra"] = m.extra;
  return j;
}

nlohmann::json bands_metadata(const std::vector<render::Band>& bands, bool extinction_applied) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& b : bands)
    j[b.name] = {{"description", b.description},
                 {"system", render::to_string(b.system)},
                 {"sun_mag_1au", b.sun_mag_1au},
                 {"lambda_eff_um", render::metres_to_display_um(b.lambda_eff_m)},
                 {"lambda_pivot_um", render::metres_to_display_um(b.lambda_pivot_m)},
                 {"extinction_per_airmass", b.extinction_per_airmass},
                 {"extinction_applied", extinction_applied}};
  return j;
}

}  // namespace glint::server
