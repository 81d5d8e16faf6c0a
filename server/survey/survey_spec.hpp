#pragma once
// A survey (`glint.survey/1`, docs/surveys.md, assets/schema/survey-1.schema.json): a base
// scenario and variations, each variation a list of values that become JSON merge patches
// (RFC 7386) of the base scenario. Curves are the product (or zip) of the variations; every
// curve renders with the survey seed and its own curve index in the sampling key, so its noise
// is a pure function of (seed, curve index). Everything here is a pure function of
// the document, so every shard of a survey sees the same curves.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace glint::server {

struct SurveyAxis {
  std::string parameter;                 ///< "pole", "p_phi_s", "site", ...
  std::string pointer;                   ///< "/variations/2"
  std::vector<std::string> columns;      ///< survey.csv columns of this axis
  std::vector<nlohmann::json> patches;   ///< one merge patch per value
  std::vector<std::vector<std::string>> cells;  ///< per value, one cell per column
};

struct SurveyAnalysisSpec {
  std::string band;                  ///< default: the base scenario's first band
  std::string quantity = "mag";      ///< "mag" | "flux"
  int detrend_order = 2;             ///< -1 none
  int max_peaks = 5;
  std::string estimator = "lomb-scargle";  ///< | "fft"
  double fap_threshold = 0.01;
  double samples_per_peak = 5.0;
};

struct SurveySpec {
  std::string name, description;
  nlohmann::json base;   ///< the base scenario document (resolved if given as a path)
  std::uint64_t seed = 1;
  std::string combine = "product";  ///< | "zip"
  std::vector<SurveyAxis> axes;
  SurveyAnalysisSpec analysis;
  nlohmann::json source;            ///< the survey document as given
  std::size_t curve_count() const;
};

struct SurveyCurve {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  nlohmann::json scenario;                  ///< base + patches, with render.seed = the survey seed
  std::vector<std::string> columns, cells;  ///< the varied parameters for survey.csv
};

/// True if the document declares "schema": "glint.survey/1".
bool is_survey_document(const nlohmann::json& document);
/// Strict parse; InputError naming the JSON pointer. `base_dir` resolves a base given as a path.
/// The base scenario is parsed as a scenario (errors under "/base").
SurveySpec parse_survey(const nlohmann::json& document, const std::string& base_dir);
SurveySpec load_survey_file(const std::string& path);
/// Curve `index` < curve_count().
SurveyCurve survey_curve(const SurveySpec& spec, std::size_t index);
/// Uniform [0, 1) from (seed, stream, draw): counter-based, so any draw is reproducible alone.
double survey_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t draw);
/// Point i of an N-point Fibonacci lattice on the sphere: (ra_deg in [0, 360), dec_deg).
std::pair<double, double> fibonacci_direction(std::size_t i, std::size_t n);
/// Hex fingerprint of the survey (FNV-1a 64 of the canonical source dump without the `name`
/// and `description` prose of the survey and its base), used to refuse resuming or merging
/// outputs of a different survey.
std::string survey_fingerprint(const SurveySpec& spec);

}  // namespace glint::server
