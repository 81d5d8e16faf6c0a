#pragma once
// What a survey leaves behind, and the one function that turns per-curve records into the
// summary (survey.csv, histogram_*.csv/png, survey.json). Unsharded runs and `survey merge`
// both call write_survey_summary on the same records in curve order, so their outputs are
// byte-identical. Nothing here holds timings or host details.
//
// DIR/manifest.json               survey fingerprint, canonical survey, shard ("i/N" or null)
// DIR/curves/curve_NNNNNN.json    result record of one curve: written last, atomically — a
//                                 curve is finished iff this file exists
// DIR/curves/curve_NNNNNN.csv     the light curve (--keep curves)
// DIR/spectra/curve_NNNNNN.csv    its GLS periodogram (both keep modes)
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "server/survey/survey_spec.hpp"

namespace glint::server {

std::string curve_stem(std::size_t index);  ///< "curve_000042"
/// Writes text to path via path.tmp + rename (never a half-written file under the final name).
void write_file_atomic(const std::string& path, const std::string& text);
std::string read_text_file(const std::string& path);

nlohmann::json make_manifest(const SurveySpec& spec, std::size_t shard_index, std::size_t shard_count, const std::string& keep);

/// Label of a record's peak `rank` (0-based) for the histograms: its harmonic label, or
/// "none" (no significant peak of that rank), or "unmatched".
std::string histogram_label(const nlohmann::json& record, std::size_t rank);

/// records: one per curve, in curve order.
void write_survey_summary(const SurveySpec& spec, const std::vector<nlohmann::json>& records, const std::string& out_dir);

}  // namespace glint::server
