#include "dynamics/core/error.hpp"
#include "server/pipeline/series_sink.hpp"

#include <limits>
#include <stdexcept>

namespace glint::server {

SeriesSink::SeriesSink(const LightCurveLayout& layout, std::uint64_t rows) : layout_(layout), present_(rows, false) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  series_.bands = layout_.bands;
  series_.t_s.assign(rows, nan);
  series_.mag.assign(layout_.bands.size(), std::vector<double>(rows, nan));
  series_.mag_sigma.assign(layout_.bands.size(), std::vector<double>(rows, nan));
  series_.flags.assign(rows, 0);
}

void SeriesSink::push(LightCurveRow row) {
  check_row(layout_, row);
  std::lock_guard<std::mutex> lk(mu_);
  if (aborted_) return;
  if (finished_) throw InternalError("SeriesSink: push after finish");
  if (row.index >= present_.size())
    throw InternalError("SeriesSink: row " + std::to_string(row.index) + " of a " + std::to_string(present_.size()) +
                           "-row series");
  if (present_[row.index]) throw InternalError("SeriesSink: row " + std::to_string(row.index) + " pushed twice");
  present_[row.index] = true;
  ++received_;
  const std::size_t i = row.index;
  series_.t_s[i] = row.t_s;
  series_.flags[i] = row.flags;
  for (std::size_t b = 0; b < row.bands.size(); ++b) {
    if (row.bands[b].mag) series_.mag[b][i] = *row.bands[b].mag;
    if (row.bands[b].mag_sigma) series_.mag_sigma[b][i] = *row.bands[b].mag_sigma;
  }
}

void SeriesSink::abort() noexcept {
  std::lock_guard<std::mutex> lk(mu_);
  if (finished_) return;
  aborted_ = true;
  // A cancelled series must not look like a (short) finished one: drop what arrived.
  series_.t_s.clear();
  series_.flags.clear();
  for (auto& m : series_.mag) m.clear();
  for (auto& m : series_.mag_sigma) m.clear();
}

void SeriesSink::finish(const nlohmann::json& metadata) {
  std::lock_guard<std::mutex> lk(mu_);
  if (aborted_) throw InternalError("SeriesSink: finish after abort");
  if (finished_) throw InternalError("SeriesSink: finish called twice");
  if (received_ != present_.size())
    throw InternalError("SeriesSink: " + std::to_string(received_) + " of " + std::to_string(present_.size()) +
                           " rows arrived");
  series_.metadata = metadata;
  finished_ = true;
}

bool SeriesSink::finished() const {
  std::lock_guard<std::mutex> lk(mu_);
  return finished_;
}

bool SeriesSink::aborted() const {
  std::lock_guard<std::mutex> lk(mu_);
  return aborted_;
}

}  // namespace glint::server
