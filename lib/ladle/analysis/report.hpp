// SPDX-License-Identifier: MIT
#pragma once
/// HTML reports: inline SVG plots, PNG pictures as base64 data URIs, no script. A run's report
/// links what ladle-post's renderer wrote beside it (the animation, the pores' close-ups,
/// post/pictures/) and the ParaView script. Element ids: plot-fill, plot-pores, plot-gates,
/// img-fill-N, img-fill-time, img-view-NAME, img-animation, pictures-note, paraview,
/// table-pores, table-summary; compare report: compare-basis, compare-warnings, table-ranking,
/// plot-compare-fill.
#include <string>
#include <vector>

#include "ladle/analysis/compare.hpp"
#include "ladle/analysis/run_analysis.hpp"

namespace ladle::analysis {

std::string render_report_html(const RunAnalysis& run);

/// The compare report and table of `runs` in the order and at the fill fraction of `comparison`
/// (analysis/compare.hpp), its warnings included.
std::string render_compare_html(const std::vector<RunAnalysis>& runs, const Comparison& comparison);
std::string compare_csv(const std::vector<RunAnalysis>& runs, const Comparison& comparison);

}  // namespace ladle::analysis
