// SPDX-License-Identifier: MIT
#pragma once
/// Self-contained HTML reports: inline SVG plots, PNG pictures as base64 data URIs, no script,
/// no external resource. Element ids: plot-fill, plot-pores, plot-gates, img-fill-N,
/// img-fill-time, table-pores, table-summary; compare report: table-ranking, plot-compare-fill.
#include <string>
#include <vector>

#include "ladle/analysis/run_analysis.hpp"

namespace ladle::analysis {

std::string render_report_html(const RunAnalysis& run);

/// Ranks runs of the same mold by trapped air volume, then fill time, then gate-velocity excess.
/// Returns the indices of `runs`, best first.
std::vector<size_t> rank_runs(const std::vector<RunAnalysis>& runs);
std::string render_compare_html(const std::vector<RunAnalysis>& runs);
std::string compare_csv(const std::vector<RunAnalysis>& runs);

}  // namespace ladle::analysis
