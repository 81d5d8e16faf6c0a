#pragma once
// Per-path-class accounting of a render's estimate: a developer's tool for finding where the
// variance of an epoch comes from (bench_variance --trace-paths).
//
// Each sample's light is split by the path that carried it: the parts of its vertices (with
// "w" for a statistically wrinkled vertex and the continuation's technique: "c" toward a mirror
// image of the Sun, "g" toward a lit glossy face, "s" toward the source face of the mirror
// footprint the first vertex was drawn on, nothing for BRDF sampling; "f" before the first
// part: that vertex was drawn on a mirror footprint) and the event that
// found the Sun ("N" next-event estimation, "S" a continuation ray that met the Sun's disk, "L"
// the last vertex's ray to it) with its depth: "4/3/c4/N2" is observer → part 4 → part 3 →
// (aimed at a mirror image) part 4 → next-event estimation of the Sun from depth 2. Per class
// the sum of the samples' contributions to the intensity and of their squares: the class's
// share of the second moment says where a heavy tail lives (docs/renderer.md; the session-26
// sail-base class held 67–95% of it on the survey's worst epochs).
//
// Off unless enable() was called: then every hook is one relaxed atomic load. On, it locks a
// mutex per sample, so traced renders are slow; it never changes what is rendered. The light
// is counted before the direct-light control variate is subtracted.
#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

namespace glint::render::path_trace {

namespace detail {
extern std::atomic<bool> on;
void begin_sample();
void vertex(unsigned part, bool wrinkled);
void technique(char t);
void light(char event, int depth, double value);
void end_sample(double scale);
}  // namespace detail

/// Start (or stop) recording; reset() clears what was recorded.
void enable(bool on = true);
inline bool enabled() { return detail::on.load(std::memory_order_relaxed); }
void reset();

// Hooks of the path tracer (inline no-ops unless enabled()).
inline void begin_sample() { if (enabled()) detail::begin_sample(); }
inline void vertex(unsigned part, bool wrinkled) { if (enabled()) detail::vertex(part, wrinkled); }
inline void technique(char t) { if (enabled()) detail::technique(t); }  ///< 'c' mirror image, 'g' glossy face, 's' footprint source, 'f' drawn on a footprint
inline void light(char event, int depth, double value) { if (enabled()) detail::light(event, depth, value); }
/// The sample's contributions to the intensity are its light × scale [m² per unit of L].
inline void end_sample(double scale) { if (enabled()) detail::end_sample(scale); }

struct ClassTotal {
  std::string path;
  double sum = 0.0, sum2 = 0.0;  ///< Σ and Σ² of the samples' contributions [m²]
  long long samples = 0;
};
/// The classes recorded so far, largest Σ² first.
std::vector<ClassTotal> classes();
/// The top `n` classes with their shares of Σ and Σ².
void print(std::FILE* out, int n);

}  // namespace glint::render::path_trace
