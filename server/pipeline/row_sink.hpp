#pragma once
// Where the rows of a light curve go. The pipeline pushes one LightCurveRow per epoch from its
// worker threads, then finishes (with the run's metadata) or aborts (a failure or a
// cancellation). Sinks: LightCurveWriter (files, the CLI), SeriesSink (memory, the survey
// analysis); the service adds a job sink. Every sink checks the row contract (check_row).
#include <nlohmann/json.hpp>

#include <cstdint>

#include "server/output/lightcurve_row.hpp"

namespace glint::server {

class RowSink {
 public:
  virtual ~RowSink() = default;
  /// Thread-safe; rows arrive in any order, each index once.
  virtual void push(LightCurveRow row) = 0;
  /// Optional back-pressure for sinks that restore epoch order with a bounded buffer: blocks
  /// until row `index` may be computed. The scheduler calls it before computing row `index`
  /// (indices claimed in ascending order); it must return promptly after abort().
  virtual void wait_for_slot(std::uint64_t /*index*/) {}
  /// A failure or cancellation: wake every wait_for_slot, ignore later pushes, and leave
  /// nothing that looks finished (no final file names, no complete-looking result).
  virtual void abort() noexcept = 0;
  /// Every row arrived: make the result final. Throws if rows are missing or after abort().
  virtual void finish(const nlohmann::json& metadata) = 0;
};

}  // namespace glint::server
