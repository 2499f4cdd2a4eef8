// SPDX-License-Identifier: MIT
#pragma once
/// Inline SVG line plots for the reports (no script, no external resource).
#include <optional>
#include <string>
#include <vector>

namespace ladle::analysis {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;      ///< NaN in y breaks the line
  std::string colour = "#1f77b4";
  bool dashed = false;
};

struct PlotSpec {
  std::string id;                ///< the svg element's id
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::optional<double> y_min, y_max;
  std::optional<double> reference_y;   ///< a horizontal dashed line (limit)
  std::string reference_label;
  int width = 640, height = 340;
};

/// An `<svg>` element with axes, ticks, the series and a legend.
std::string svg_line_plot(const PlotSpec& spec);

/// Escapes & < > " for HTML and SVG text.
std::string html_escape(const std::string& s);

}  // namespace ladle::analysis
