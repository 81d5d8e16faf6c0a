#include "server/scenario/scenario_check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "dynamics/attitude/attitude_config.hpp"
#include "dynamics/attitude/attitude_source.hpp"
#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "dynamics/geometry/geometry.hpp"
#include "dynamics/orbit/orbit_propagator.hpp"
#include "dynamics/orbit/tle.hpp"
#include "dynamics/site/site.hpp"
#include "renderer/integrator/make_render_engine.hpp"
#include "renderer/model/articulation.hpp"
#include "renderer/photometry/band.hpp"
#include "server/pipeline/attitude_setup.hpp"
#include "server/pipeline/scenario_objects.hpp"

namespace glint::server {
namespace {

// Element sets farther than this from the span get a warning (SGP4 accuracy degrades by km/day).
constexpr double kTleAgeWarn_days = 30.0;
// Orbit samples checked over the span before the first epoch: SGP4 failures (decay, e ≥ 1)
// persist once reached, so a sample after the failure finds it.
constexpr std::size_t kOrbitSamples = 2048;


// Re-raises an error from a layer with the scenario's JSON pointer in front, keeping its code.
[[noreturn]] void rethrow_at(const InputError& e, const std::string& pointer) {
  std::string where = e.where().empty() ? pointer : pointer + " (" + e.where() + ")";
  throw InputError(e.code(), where, e.message());
}

std::shared_ptr<const OrbitPropagator> check_orbit(const OrbitSpec& orbit) {
  if (orbit.kind != OrbitSpec::Kind::tle) return make_orbit(orbit);
  try {
    Tle tle = parse_tle(orbit.tle_lines);
    return make_orbit_from_tle(tle);  // SGP4 initialisation rejects impossible elements
  } catch (const InputError& e) {
    rethrow_at(e, "/orbit/tle");
  } catch (const ComputeError& e) {
    throw InputError(ErrorCode::invalid_tle, "/orbit/tle", std::string("SGP4 cannot initialise these elements: ") + e.what());
  }
}

Site check_observer(const ObserverSpec& obs, const std::string& assets_dir) {
  if (!obs.site) return make_site(obs, assets_dir);  // custom coordinates name their own fields
  try {
    return make_site(obs, assets_dir);
  } catch (const InputError& e) {
    throw InputError(e.code(), "/observer/site", e.message());
  }
}

std::vector<render::Band> check_render(const RenderSpec& render, const std::string& assets_dir) {
  auto all = render::load_bands(assets_dir);
  std::vector<render::Band> bands;
  for (std::size_t i = 0; i < render.bands.size(); ++i)
    bands.push_back(render::find_band(all, render.bands[i], "/render/bands/" + std::to_string(i)));
  try {
    render::validate_engine_settings(render.engine, render);
  } catch (const InputError& e) {
    // The renderer names the settings by their scenario keys ("render.engine" for the engine).
    const std::string key = e.where() == "render.engine" ? "engine" : e.where();
    throw InputError(e.code(), "/render/" + key, e.message());
  }
  return bands;
}

// Epoch offsets the run evaluates: each epoch, and ± half an exposure around it.
struct Span {
  double first_s, last_s;
};
Span time_span(const TimeSpec& t) { return {t.offsets_s.front() - 0.5 * t.exposure_s, t.offsets_s.back() + 0.5 * t.exposure_s}; }

std::string iso(const Epoch& t) { return format_iso8601_utc(t); }

// SGP4 failures that come from the elements leaving the physical range as the orbit decays
// (status 1, 2, 3, 4, 6). They persist once reached, so the epochs from the first failing one on
// are kept as rows flagged `decayed` (issue #11, item 9); any other failure refuses the scenario.
bool is_decay(ErrorCode c) {
  return c == ErrorCode::sgp4_decayed || c == ErrorCode::sgp4_mean_eccentricity || c == ErrorCode::sgp4_mean_motion ||
         c == ErrorCode::sgp4_perturbed_eccentricity || c == ErrorCode::sgp4_semi_latus_rectum;
}

struct OrbitOverSpan {
  double tau_first = 0.0, tau_last = 0.0;  ///< [s] light times at the first and last computable epoch
  std::optional<std::size_t> decay_index;  ///< first epoch the orbit cannot reach (decay)
};

// The orbit propagates over the whole span (SGP4 errors, e.g. a TLE far from the span, appear
// before the first epoch rather than mid-run), and the light times at both ends. A decay inside
// the span is located exactly (the first epoch whose exposure or light-time margin the orbit
// cannot reach), by bisection between samples, so the answer is the same for any thread count.
OrbitOverSpan check_orbit_over_span(const Scenario& s, std::shared_ptr<const OrbitPropagator> orbit, const Site& site) {
  const std::string where = s.orbit.kind == OrbitSpec::Kind::tle ? "/orbit/tle" : "/orbit/state";
  const Span span = time_span(s.time);
  const std::vector<double>& t_s = s.time.offsets_s;
  const double half_exposure_s = 0.5 * s.time.exposure_s;
  const double age_days = std::max(std::abs(s.time.start + span.first_s - orbit->epoch()),
                                   std::abs(s.time.start + span.last_s - orbit->epoch())) / 86400.0;
  if (age_days > kTleAgeWarn_days)
    log::warn("scenario: the orbit's epoch ", iso(orbit->epoch()), " is ", std::round(age_days), " days from the span (",
              iso(s.time.start), "); predictions degrade with the element set's age");
  GeometryCalculator geometry(orbit, site);
  auto refuse = [&](double t, const ComputeError& e) {
    throw InputError(ErrorCode::out_of_range, where, "the orbit cannot be propagated to " + iso(s.time.start + t) + " (" + e.what() +
                                                   "); its epoch is " + iso(orbit->epoch()) +
                                                   " — use elements closer to the span, or a span before the decay");
  };
  // Light time at instant t, after checking the orbit reaches t - 1 s (the emission time) too.
  auto light_time_at = [&](double t) {
    orbit->state_gcrs(s.time.start + t - 1.0);
    return geometry.at(s.time.start + t).light_time_s;
  };
  // Epoch i is computable if its whole exposure is.
  std::optional<ComputeError> failure;
  auto epoch_ok = [&](std::size_t i) {
    try {
      light_time_at(t_s[i] - half_exposure_s);
      light_time_at(t_s[i] + half_exposure_s);
      return true;
    } catch (const ComputeError& e) {
      if (!is_decay(e.code())) refuse(t_s[i], e);
      failure = e;
      return false;
    }
  };

  OrbitOverSpan r;
  const std::size_t n_epochs = t_s.size();
  const std::size_t n = std::min<std::size_t>(kOrbitSamples, n_epochs);
  std::size_t last_good = 0;  // epoch index of the last sample that propagated
  for (std::size_t k = 0; k <= n; ++k) {
    // Samples at epochs spread over the span, then its end (incl. the exposure and light time).
    const std::size_t i = k == n ? n_epochs : k * n_epochs / std::max<std::size_t>(n, 1);
    const double t = k == n ? span.last_s : t_s[i];
    try {
      const double tau = light_time_at(t);
      if (k == 0) r.tau_first = tau;
      r.tau_last = tau;
      if (k < n) last_good = i;
    } catch (const ComputeError& e) {
      if (k == 0 || !is_decay(e.code())) refuse(t, e);
      // Decay between epoch last_good (reached) and epoch i (not, or the span's end): bisect.
      std::size_t lo = last_good, hi = i;
      if (!epoch_ok(lo)) {
        if (lo == 0) refuse(t_s[0], *failure);
        hi = lo;
        lo = 0;
      }
      while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        (epoch_ok(mid) ? lo : hi) = mid;
      }
      if (hi == n_epochs) break;  // only beyond the last exposure: every epoch is computable
      r.decay_index = hi;
      r.tau_last = light_time_at(t_s[lo]);
      log::warn("scenario: the orbit cannot be propagated to ", iso(s.time.start + t_s[hi]), " (",
                failure ? failure->what() : e.what(), "): epochs ", hi, " to ", n_epochs - 1, " of ", n_epochs,
                " are kept as rows flagged decayed");
      break;
    }
  }
  return r;
}

// Joint tables are on the light curve's time axis (t_s of the CSV) and must cover every
// instant the run evaluates, exposure included.
void check_articulation_tables(const Scenario& s) {
  const Span span = time_span(s.time);
  for (const auto& [joint, spec] : s.object.articulation) {
    if (spec.law != ArticulationSpec::Law::table) continue;
    const double lo = spec.table_t_s.front(), hi = spec.table_t_s.back();
    if (lo > span.first_s || hi < span.last_s) {
      std::ostringstream os;
      os << "the table covers t_s in [" << lo << ", " << hi << "] s but the run needs [" << span.first_s << ", "
         << span.last_s << "] s (t_s of the light curve, exposures included)";
      throw InputError(ErrorCode::out_of_range, "/object/articulation/" + joint + "/t_s", os.str());
    }
  }
}

// A tabulated attitude must cover the emission times of every epoch.
void check_attitude_table(const Scenario& s, const AttitudeConfig& cfg, std::pair<double, double> tau) {
  if (cfg.model != AttitudeModel::tabulated) return;
  std::shared_ptr<TabulatedSource> table;
  try {
    table = TabulatedSource::load_csv(cfg.file);
  } catch (const InputError& e) {
    rethrow_at(e, "/attitude/file");
  }
  const Span span = time_span(s.time);
  const Epoch need_first = s.time.start + span.first_s - tau.first, need_last = s.time.start + span.last_s - tau.second;
  if (need_first < table->first_epoch() || table->last_epoch() < need_last)
    throw InputError(ErrorCode::out_of_range, "/attitude/file",
                     "the attitude table covers " + iso(table->first_epoch()) + " to " + iso(table->last_epoch()) +
                         " but the run needs " + format_iso8601_utc(need_first, 3) + " to " + format_iso8601_utc(need_last, 3) +
                         " (emission times: epochs minus the light time, exposures included)");
}

// What the run meets before its first epoch on the curve side (span, tables).
void check_curve_span(const Scenario& s, CurveReferences& r) {
  const OrbitOverSpan orbit = check_orbit_over_span(s, r.orbit, r.site);
  r.decay_index = orbit.decay_index;
  check_articulation_tables(s);
  const AttitudeConfig cfg = parse_attitude_config(s.attitude.settings, "/attitude");  // its own strict reader
  check_attitude_table(s, cfg, {orbit.tau_first, orbit.tau_last});
}

// The dense-history budget, before any integration (the pipeline checks it again when it builds the source).
void check_attitude_budget(const Scenario& s, const render::Model& model, std::shared_ptr<const OrbitPropagator> orbit) {
  if (s.attitude.model != AttitudeModel::perturbed) return;
  AttitudeSetup setup = make_attitude_setup(s, model, render::default_angles(model), orbit);
  InitialAttitude init = setup.config.initial;
  if (init.elements) init = resolve_elements(*init.elements, setup.body, setup.environment.get(), s.time.start);
  const double span_s = s.time.offsets_s.back() + 0.5 * s.time.exposure_s + 1.0;
  check_dense_budget(setup.config, init.omega0_B_radps.norm(), span_s);
}

}  // namespace

ObjectReferences check_object_references(const Scenario& scenario, const std::string& assets_dir) {
  ObjectReferences r;
  r.bands = check_render(scenario.render, assets_dir);
  r.model = load_configured_model(scenario.object, assets_dir);                   // model, joints, parts
  r.materials = load_materials_for(r.model, scenario.object, assets_dir);         // every material exists
  return r;
}

CurveReferences check_curve_references(const Scenario& scenario, const std::string& assets_dir) {
  CurveReferences r{check_orbit(scenario.orbit), check_observer(scenario.observer, assets_dir), std::nullopt};
  parse_attitude_config(scenario.attitude.settings, "/attitude");  // its own strict reader
  check_curve_span(scenario, r);
  return r;
}

ScenarioReferences check_scenario_references(const Scenario& scenario, const std::string& assets_dir) {
  // The historical order of the checks (first error reported): orbit, observer, render, object, attitude.
  std::shared_ptr<const OrbitPropagator> orbit = check_orbit(scenario.orbit);
  Site site = check_observer(scenario.observer, assets_dir);
  ObjectReferences object = check_object_references(scenario, assets_dir);
  parse_attitude_config(scenario.attitude.settings, "/attitude");
  CurveReferences curve{std::move(orbit), std::move(site), std::nullopt};
  check_curve_span(scenario, curve);
  check_attitude_budget(scenario, object.model, curve.orbit);
  return {std::move(object), std::move(curve)};
}

}  // namespace glint::server
