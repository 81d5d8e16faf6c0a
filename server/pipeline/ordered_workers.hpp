#pragma once
// The epoch scheduler of a light curve: runs compute(i) for every epoch i on workers of the
// shared executor so that rows reach the sink nearly in order. Workers claim epoch indices from
// one atomic counter (ascending) and call sink.wait_for_slot(i) before computing, so an ordered
// sink's memory stays bounded whatever the epoch count; this cannot deadlock, because the
// worker holding the oldest unfinished index never waits. Rows are pushed in whatever order
// they finish; ordered sinks restore epoch order, so results do not depend on the thread count.
#include <cstdint>
#include <functional>

#include "server/pipeline/executor.hpp"
#include "server/pipeline/row_sink.hpp"
#include "server/pipeline/run_control.hpp"

namespace glint::server {

/// compute(i) for every i in [0, n) on up to `workers` (>= 1) threads of `executor` (the
/// process-wide one if null), each row pushed to `sink`, `control` told after each row.
/// A compute that throws: the others stop claiming, the sink is aborted and the first exception
/// is rethrown. `control` cancelled: each worker stops after the epoch it holds, the sink is
/// aborted and RunCancelled is thrown. The sink is not finished here (the caller adds metadata).
void compute_rows_ordered(std::uint64_t n, int workers, RowSink& sink,
                          const std::function<LightCurveRow(std::uint64_t)>& compute, RunControl* control = nullptr,
                          Executor* executor = nullptr);

}  // namespace glint::server
