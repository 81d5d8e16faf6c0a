#pragma once
// The two pictures of `glint analyze`: the periodogram with the extracted peaks marked (and
// labelled when the periods are known), and the curve folded on the dominant period's best
// fold (PDM) with the folded fit overlaid.
#include <string>

#include "server/analysis/analyze_curve.hpp"

namespace glint::analysis {

void write_periodogram_png(const CurveAnalysis& a, const std::string& title, const std::string& path);
/// Folds on `period_s` (0: default_fold_period_s).
void write_phase_folded_png(const CurveAnalysis& a, double period_s, const std::string& title, const std::string& path);
/// The period write_phase_folded_png uses for period_s = 0.
double default_fold_period_s(const CurveAnalysis& a);

}  // namespace glint::analysis
