// SPDX-License-Identifier: MIT
#include "ladle/analysis/report.hpp"

#include "ladle/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "ladle/analysis/plot.hpp"
#include "ladle/analysis/raster.hpp"

namespace ladle::analysis {
namespace {

const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                          "#bcbd22", "#17becf"};

/// The fill-fraction plot's frame (one run's report and the comparison share it).
PlotSpec fill_fraction_plot(const std::string& id) {
  PlotSpec p;
  p.id = id;
  p.title = "Fill fraction over time";
  p.x_label = "time (s)";
  p.y_label = "fill fraction";
  p.y_min = 0.0;
  p.y_max = 1.0;
  return p;
}

std::string f(const char* spec, double v) { return std::isfinite(v) ? printf_string(spec, v) : "&ndash;"; }

const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:24px;max-width:1200px;color:#222}
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:4px;margin-top:2em}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#f2f2f2}td.l,th.l{text-align:left}figure{display:inline-block;margin:8px;vertical-align:top}
figcaption{font-size:.85em;color:#444;max-width:600px}img,svg.plot{max-width:100%;height:auto}
table{display:block;overflow-x:auto;max-width:100%}figure{max-width:100%}code{word-break:break-all}.warn{color:#b00;font-weight:bold}.note{color:#555;font-size:.9em}
.swatch{display:inline-block;width:12px;height:12px;border:1px solid #888;vertical-align:middle;margin:0 4px 0 12px}
</style>
)";

struct Units {
  double scale;
  const char* name;
};
Units vol_units(int dim) { return dim == 2 ? Units{1e6, "mm&sup2;"} : Units{1e9, "mm&sup3;"}; }

std::string centroid_mm(const Vec3& c, int dim) {
  std::string s = "(" + f("%.2f", c.x() * 1e3) + ", " + f("%.2f", c.y() * 1e3);
  if (dim == 3) s += ", " + f("%.2f", c.z() * 1e3);
  return s + ")";
}

std::string img(const Picture& p, int width_hint = 0) {
  std::ostringstream o;
  o << "<figure><img id=\"" << html_escape(p.id) << "\" alt=\"" << html_escape(p.caption) << "\" src=\""
    << png_data_uri(p.png) << "\"" << (width_hint ? " style=\"max-width:" + std::to_string(width_hint) + "px\"" : "")
    << "><figcaption>" << html_escape(p.caption) << "</figcaption></figure>\n";
  return o.str();
}

std::string fill_time_text(const RunAnalysis& r) {
  return r.time_filled >= 0 ? f("%.4g s", r.time_filled) : std::string("not reached");
}

/// A header-and-value row of the inputs and summary tables (both already HTML).
void table_row(std::ostream& o, const std::string& k, const std::string& v) {
  o << "<tr><th class=\"l\">" << k << "</th><td class=\"l\">" << v << "</td></tr>\n";
}

/// From the doctype to the introductory note under the title.
void write_report_head(std::ostream& o, const RunAnalysis& r) {
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"ladle_format_version\" content=\""
    << kFormatVersion << "\">\n<title>Ladle fill report: " << html_escape(r.case_name) << "</title>\n"
    << kStyle << "</head>\n<body>\n";
  o << "<h1 id=\"title\">Fill report: " << html_escape(r.case_name) << "</h1>\n";
  o << "<p class=\"note\">Ladle post-processing, format version " << kFormatVersion
    << ". Air is dry cavity cells (SPH colour function &le; 0.5 on a grid of " << f("%.3g", r.mask.spacing * 1e3)
    << " mm cells); entrapped pores are dry regions not connected to a vent.</p>\n";
}

void write_inputs_table(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  o << "<h2>Inputs</h2>\n<table id=\"table-inputs\">\n";
  table_row(o, "Case file", html_escape(r.case_file));
  table_row(o, "Mold", html_escape(r.mold_file));
  table_row(o, "Run", html_escape(r.run_dir));
  table_row(o, "Dimension", std::to_string(r.dimension) + "D");
  table_row(o, "Particle spacing dx", f("%.4g mm", r.dx * 1e3));
  table_row(o, "Smoothing length h", f("%.4g mm", r.h * 1e3));
  table_row(o, "Reference density", f("%.6g kg/m&sup3;", r.rho0));
  table_row(o, "Analysis grid", std::to_string(r.mask.cells[0]) + " &times; " + std::to_string(r.mask.cells[1]) +
                                    (r.dimension == 3 ? " &times; " + std::to_string(r.mask.cells[2]) : std::string()) +
                                    " cells of " + f("%.4g mm", r.mask.spacing * 1e3));
  table_row(o, "Cavity volume", f("%.6g ", r.mask.cavity_volume() * vu.scale) + vu.name);
  const std::string time_span =
      r.times.empty() ? std::string() : ", t = " + f("%.4g", r.times.front()) + " to " + f("%.4g s", r.times.back());
  table_row(o, "Snapshots", std::to_string(r.times.size()) + time_span);
  table_row(o, "Vents", std::to_string(r.vents));
  std::string gates;
  for (const auto& g : r.gate_names) gates += (gates.empty() ? "" : ", ") + html_escape(g);
  table_row(o, "Gates", gates.empty() ? "none" : gates);
  table_row(o, "Critical gate velocity", f("%.3g m/s", r.critical_gate_velocity));
  table_row(o, "Resolution limit",
            "air regions under " + std::to_string(r.min_pore_cells) + " cells (" + f("%.4g ", r.resolution_volume * vu.scale) +
                vu.name + " = (2 dx)<sup>" + std::to_string(r.dimension) +
                "</sup>) are below resolution: counted, not reported as pores");
  o << "</table>\n";
}

/// A gate's summary: its largest normal speed, flagged when over the critical velocity.
std::string gate_speed_text(const RunAnalysis& r, const GateSeries& g) {
  const double m = g.max_speed();
  const bool over = std::isfinite(m) && m > r.critical_gate_velocity;
  return "max normal speed " + f("%.3g m/s", m) +
         (over ? " <span class=\"warn\">exceeds the critical velocity for " +
                     f("%.3g s", g.time_above(r.times, r.critical_gate_velocity)) + "</span>"
               : std::string(" (below critical)"));
}

void write_summary_table(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  const auto trapped = r.trapped();
  o << "<h2>Summary</h2>\n<table id=\"table-summary\">\n";
  table_row(o, "Final fill fraction", f("%.4f", r.final_fill()) + " (mass check " +
                                          f("%.4f", r.fill.empty() ? 0.0 : r.fill.back().mass_fraction) + ")");
  table_row(o, "Fill time", fill_time_text(r) + " (fill fraction &ge; " + f("%.3g", r.fill_threshold) + ")");
  table_row(o, "Trapped pores at the end",
            std::to_string(trapped.size()) + ", total " + f("%.4g ", r.trapped_volume() * vu.scale) + vu.name);
  table_row(o, "Below-resolution air at the end",
            std::to_string(r.fill.empty() ? 0 : r.fill.back().below_resolution) + " region(s)");
  for (const auto& g : r.gates) table_row(o, "Gate " + html_escape(g.name), gate_speed_text(r, g));
  o << "</table>\n";
}

void write_fill_plot(std::ostream& o, const RunAnalysis& r) {
  o << "<h2>Fill fraction</h2>\n";
  PlotSpec p = fill_fraction_plot("plot-fill");
  PlotSeries wet{"wet cells / cavity", {}, {}, kPalette[0], false};
  PlotSeries mass{"fluid mass / rho0 / cavity", {}, {}, kPalette[1], true};
  for (const auto& row : r.fill) {
    wet.x.push_back(row.time), wet.y.push_back(row.wet_fraction);
    mass.x.push_back(row.time), mass.y.push_back(row.mass_fraction);
  }
  p.series = {wet, mass};
  p.reference_y = r.fill_threshold;
  p.reference_label = "filled";
  o << svg_line_plot(p);
}

/// The total pore volume and the first 9 pores' own volumes over time.
void write_pore_volume_plot(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  o << "<h2>Pore volume over time</h2>\n";
  PlotSpec p;
  p.id = "plot-pores";
  p.title = "Entrapped air pores";
  p.x_label = "time (s)";
  p.y_label = std::string("volume (") + (r.dimension == 2 ? "mm2" : "mm3") + ")";
  p.y_min = 0.0;
  int k = 0;
  PlotSeries total{"all pores", {}, {}, "#000000", true};
  for (const auto& row : r.fill) total.x.push_back(row.time), total.y.push_back(row.pore_volume * vu.scale);
  p.series.push_back(total);
  for (const auto& tp : r.tracker.pores()) {
    if (k >= 9) break;
    PlotSeries s{"pore " + std::to_string(tp.id), {}, {}, kPalette[k++ % 10], false};
    for (const auto& h : tp.history) s.x.push_back(h.time), s.y.push_back(h.region.volume * vu.scale);
    p.series.push_back(s);
  }
  o << svg_line_plot(p);
  if (r.tracker.pores().size() > 9) o << "<p class=\"note\">The plot shows the first 9 pores; the table lists all.</p>\n";
}

/// Only for a run with gates.
void write_gate_velocity_plot(std::ostream& o, const RunAnalysis& r) {
  o << "<h2>Gate velocity</h2>\n";
  PlotSpec p;
  p.id = "plot-gates";
  p.title = "Mean normal speed just inside each gate";
  p.x_label = "time (s)";
  p.y_label = "speed (m/s)";
  p.y_min = 0.0;
  int k = 0;
  for (const auto& g : r.gates) p.series.push_back({g.name, r.times, g.speed, kPalette[k++ % 10], false});
  p.reference_y = r.critical_gate_velocity;
  p.reference_label = "critical";
  o << svg_line_plot(p);
}

/// The snapshot pictures with their colour legend, the views, the animation and ParaView.
void write_fill_pictures(std::ostream& o, const RunAnalysis& r) {
  o << "<h2>The fill</h2>\n<p class=\"note\">Legend:<span class=\"swatch\" style=\"background:#2d6ec8\"></span>metal";
  if (r.pictures_rendered)
    o << "<span class=\"swatch\" style=\"background:#ffffff\"></span>vented air"
         "<span class=\"swatch\" style=\"background:linear-gradient(90deg,#7d32d7,#facd28,#cd1414)\"></span>entrapped pore "
         "(P = id), coloured by its air's gauge pressure, suction to compressed"
         "<span class=\"swatch\" style=\"background:#f07800\"></span>below resolution"
         "<span class=\"swatch\" style=\"background:#9ea3ad\"></span>mold"
      << (r.dimension == 3 ? ". 3D: the metal's surface over the translucent mold, isometric." : "") << "</p>\n";
  else
    o << "<span class=\"swatch\" style=\"background:#ebebeb\"></span>vented air"
         "<span class=\"swatch\" style=\"background:#e62828\"></span>entrapped pore (P = id)"
         "<span class=\"swatch\" style=\"background:#ffa500\"></span>below resolution"
         "<span class=\"swatch\" style=\"background:#6e6e6e\"></span>mold"
      << (r.dimension == 3 ? ". 3D: mid-plane slices normal to z, y and x." : "") << "</p>\n";
  if (!r.pictures_note.empty()) o << "<p class=\"note\" id=\"pictures-note\">" << html_escape(r.pictures_note) << "</p>\n";
  for (const auto& pic : r.pictures) o << img(pic);
  for (const auto& pic : r.view_pictures) o << img(pic);
  if (!r.animation.empty())
    o << "<figure><img id=\"img-animation\" alt=\"the fill, animated\" src=\"" << html_escape(r.animation)
      << "\"><figcaption>The fill, one frame per snapshot (<a href=\"" << html_escape(r.animation)
      << "\">" << html_escape(r.animation) << "</a>; PNG frames in pictures/frames/)</figcaption></figure>\n";
  if (!r.paraview_script.empty()) {
    const std::string name = std::filesystem::path(r.paraview_script).filename().string();
    o << "<p id=\"paraview\">The whole run in ParaView (particles, metal surface, pores, fill time, mold): "
         "<code>paraview --script="
      << html_escape(r.paraview_script) << "</code> (<a href=\"" << html_escape(name) << "\">" << html_escape(name)
      << "</a>)</p>\n";
  }
}

/// The fill-time picture and the table of the (at most 20) last-to-fill regions.
void write_last_to_fill(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  o << "<h2>Fill time and last-to-fill regions</h2>\n" << img(r.fill_time_picture);
  o << "<p class=\"note\">Last to fill: the latest " << f("%.3g", 100 * r.late_fraction)
    << " % of the cavity volume (never-wet cells count as latest). These are where vents and overflows belong.</p>\n";
  o << "<table id=\"table-late\"><tr><th>region</th><th>volume (" << vu.name << ")</th><th>centroid (mm)</th>"
       "<th>earliest fill time (s)</th><th>never-wet cells</th></tr>\n";
  for (size_t k = 0; k < r.late.size() && k < 20; ++k) {
    const auto& g = r.late[k];
    o << "<tr><td>L" << k + 1 << "</td><td>" << f("%.4g", g.volume * vu.scale) << "</td><td>"
      << centroid_mm(g.centroid, r.dimension) << "</td><td>" << f("%.4g", g.earliest_time) << "</td><td>"
      << g.never_filled_cells << "</td></tr>\n";
  }
  o << "</table>\n";
}

/// With hot metal: the temperature each cell filled at, the cold-shut candidates (fronts that
/// met below [post] cold_shut_temperature) and the misruns (analysis/hot_metal.hpp).
void write_hot_metal(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  if (!r.hot_metal) return;
  o << "<h2>Hot metal: fill temperature, cold shuts, misruns</h2>\n" << img(r.fill_temperature_picture);
  const int cold = r.cold_shuts();
  o << "<p class=\"note\">Cold-shut candidates: places where two metal fronts met with both below "
    << f("%.1f", r.cold_shut_temperature - 273.15) << " &deg;C ([post] cold_shut_temperature); " << cold << " of "
    << r.meetings.size() << " meetings. Misruns: cavity left dry behind a frozen front (at least half its metal border "
    << "at the coherency fraction) at the last snapshot.</p>\n";
  o << "<table id=\"table-meetings\"><tr><th>time (s)</th><th>centroid (mm)</th><th>temperatures (&deg;C)</th>"
       "<th class=\"l\">cold shut</th></tr>\n";
  for (const auto& m : r.meetings)
    o << "<tr><td>" << f("%.4g", m.time) << "</td><td>" << centroid_mm(m.centroid, r.dimension) << "</td><td>"
      << f("%.1f", m.temperature_a - 273.15) << ", " << f("%.1f", m.temperature_b - 273.15) << "</td><td class=\"l\">"
      << (m.cold ? "yes" : "no") << "</td></tr>\n";
  o << "</table>\n<table id=\"table-misruns\"><tr><th>misrun</th><th>volume (" << vu.name
    << ")</th><th>centroid (mm)</th><th>frozen border</th></tr>\n";
  for (size_t k = 0; k < r.misruns.size(); ++k)
    o << "<tr><td>M" << k + 1 << "</td><td>" << f("%.4g", r.misruns[k].volume * vu.scale) << "</td><td>"
      << centroid_mm(r.misruns[k].centroid, r.dimension) << "</td><td>" << f("%.0f", 100 * r.misruns[k].frozen_share)
      << " %</td></tr>\n";
  o << "</table>\n";
}

/// A pore's splits and merges, as the pore table's history cell.
std::string pore_history_text(const TrackedPore& p) {
  std::string hist;
  if (p.split_from >= 0) hist += "split from " + std::to_string(p.split_from) + "; ";
  if (!p.merged_from.empty()) {
    hist += "absorbed";
    for (int m : p.merged_from) hist += " " + std::to_string(m);
    hist += "; ";
  }
  if (p.merged_into >= 0) hist += "merged into " + std::to_string(p.merged_into) + "; ";
  return hist;
}

/// The gauge pressure of the solver's bubble in the pore's last sample (air/air_model.hpp).
std::string air_pressure_text(const RunAnalysis& r, const TrackedPore& p) {
  const SolverBubble* air = bubble_of_pore(r.bubbles, p.last().time, p.last().region);
  return air ? f("%.3g", (air->pressure - r.atmospheric_pressure) / 1e3) : std::string("&ndash;");
}

/// A link to the pore's close-up (render/post_pictures.hpp), or a dash where it has none.
std::string pore_picture_link(const RunAnalysis& r, int id) {
  const auto it = r.pore_pictures.find(id);
  if (it == r.pore_pictures.end()) return "&ndash;";
  return "<a href=\"" + html_escape(it->second) + "\">P" + std::to_string(id) + "</a>";
}

void write_pore_table(std::ostream& o, const RunAnalysis& r, const Units& vu) {
  o << "<h2>Pores</h2>\n<table id=\"table-pores\"><tr><th>id</th><th class=\"l\">status</th><th>born (s)</th>"
       "<th>ended (s)</th><th class=\"l\">history</th><th>max volume ("
    << vu.name << ")</th><th>last volume (" << vu.name << ")</th><th>eq. diameter (mm)</th><th>centroid (mm)</th>"
       "<th>air, last (kPa gauge)</th><th class=\"l\">close-up</th></tr>\n";
  for (const auto& p : r.tracker.pores()) {
    const std::string status = p.open ? "<span class=\"warn\">trapped</span>" : html_escape(p.closure);
    o << "<tr><td>" << p.id << "</td><td class=\"l\">" << status << "</td><td>" << f("%.4g", p.birth_time) << "</td><td>"
      << (p.end_time >= 0 ? f("%.4g", p.end_time) : std::string("&ndash;")) << "</td><td class=\"l\">"
      << pore_history_text(p) << "</td><td>" << f("%.4g", p.max_volume * vu.scale) << "</td><td>"
      << f("%.4g", p.last().region.volume * vu.scale) << "</td><td>" << f("%.3g", p.last().equivalent_diameter * 1e3)
      << "</td><td>" << centroid_mm(p.last().region.centroid, r.dimension) << "</td><td>" << air_pressure_text(r, p)
      << "</td><td class=\"l\">" << pore_picture_link(r, p.id) << "</td></tr>\n";
  }
  o << "</table>\n";
  if (r.tracker.pores().empty()) o << "<p>No entrapped air pore at any snapshot.</p>\n";
}

}  // namespace

std::string render_report_html(const RunAnalysis& r) {
  const Units vu = vol_units(r.dimension);
  std::ostringstream o;
  write_report_head(o, r);
  write_inputs_table(o, r, vu);
  write_summary_table(o, r, vu);
  write_fill_plot(o, r);
  write_pore_volume_plot(o, r, vu);
  if (!r.gates.empty()) write_gate_velocity_plot(o, r);
  write_fill_pictures(o, r);
  write_last_to_fill(o, r, vu);
  write_hot_metal(o, r, vu);
  write_pore_table(o, r, vu);
  o << "</body>\n</html>\n";
  return o.str();
}

namespace {
double max_gate_speed(const RunAnalysis& r) {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (const auto& g : r.gates)
    if (std::isfinite(g.max_speed())) m = std::isnan(m) ? g.max_speed() : std::max(m, g.max_speed());
  return m;
}
}  // namespace

std::string compare_csv(const std::vector<RunAnalysis>& runs, const Comparison& c) {
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << "\n";
  o << "rank,case,case_file,trapped_pores,trapped_volume_si,fill_time_s,final_fill_fraction,max_gate_speed_m_per_s,"
       "gate_velocity_excess_m_per_s,compared_at_fill_fraction,time_at_fill_s,pores_at_fill,pore_volume_at_fill_si,"
       "misruns,misrun_volume_si,cold_shuts,cold_shuts_at_fill\n";
  for (size_t k = 0; k < c.entries.size(); ++k) {
    const CompareEntry& e = c.entries[k];
    const auto& r = runs[e.run];
    const double m = max_gate_speed(r);
    char b[256];
    std::snprintf(b, sizeof b, ",%zu,%.9g,%s,%.6f,%.6g,%.6g,%.6f,", r.trapped().size(), r.trapped_volume(),
                  r.time_filled >= 0 ? std::to_string(r.time_filled).c_str() : "", r.final_fill(), std::isnan(m) ? 0.0 : m,
                  r.gate_excess(), c.fill_fraction);
    o << (e.reaches ? std::to_string(k + 1) : "") << ',' << r.case_name << ',' << r.case_file << b;
    if (e.reaches) o << f("%.6g", e.time) << ',' << e.pores << ',' << f("%.9g", e.pore_volume);
    else o << ",,";
    o << ',' << e.misruns << ',' << f("%.9g", e.misrun_volume) << ',' << r.cold_shuts() << ',';
    if (e.reaches) o << e.cold_shuts;
    o << '\n';
  }
  return o.str();
}

std::string render_compare_html(const std::vector<RunAnalysis>& runs, const Comparison& c) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"ladle_format_version\" content=\""
    << kFormatVersion << "\">\n<title>Ladle run comparison</title>\n" << kStyle << "</head>\n<body>\n";
  o << "<h1 id=\"title\">Run comparison (" << runs.size() << " runs)</h1>\n";
  o << "<p class=\"note\" id=\"compare-basis\">Compared at fill fraction " << f("%.4f", c.fill_fraction)
    << (c.named ? " (named with --at-fill)" : " (the last that every run reaches)")
    << ", each run at its first snapshot there: ranked by the misruns' volume at the run's end (less is "
       "better; a misrun is judged where the flow stopped), then the cold-shut candidates there (fewer), then the "
       "entrapped air there (less), then the time to get there (shorter), then gate-velocity excess over the critical "
       "velocity (smaller). The columns after the air there are each run's end. Format version "
    << kFormatVersion << ".</p>\n";
  if (!c.warnings.empty()) {
    o << "<ul id=\"compare-warnings\">\n";
    for (const std::string& w : c.warnings) o << "<li class=\"warn\">Not comparable: " << html_escape(w) << "</li>\n";
    o << "</ul>\n";
  }
  const int dim = runs.empty() ? 3 : runs[0].dimension;
  const Units vu = vol_units(dim);
  o << "<table id=\"table-ranking\"><tr><th>rank</th><th class=\"l\">case</th><th>misruns at the end</th>"
       "<th>misrun volume ("
    << vu.name << ")</th><th>time at the fraction (s)</th><th>cold shuts there</th><th>pores there</th><th>air there ("
    << vu.name << ")</th><th>trapped pores at the end</th><th>trapped volume at the end (" << vu.name
    << ")</th><th>fill time (s)</th><th>final fill</th><th>max gate speed (m/s)</th><th>critical (m/s)</th>"
       "<th>excess (m/s)</th></tr>\n";
  for (size_t k = 0; k < c.entries.size(); ++k) {
    const CompareEntry& e = c.entries[k];
    const auto& r = runs[e.run];
    o << "<tr><td>" << (e.reaches ? std::to_string(k + 1) : "&ndash;") << "</td><td class=\"l\">"
      << html_escape(r.case_name) << "<br><span class=\"note\">" << html_escape(r.case_file) << "</span></td><td"
      << (e.misruns > 0 ? " class=\"warn\"" : "") << ">" << e.misruns << "</td><td>"
      << f("%.4g", e.misrun_volume * vu.scale) << "</td>";
    if (e.reaches)
      o << "<td>" << f("%.4g", e.time) << "</td><td" << (e.cold_shuts > 0 ? " class=\"warn\"" : "") << ">"
        << e.cold_shuts << "</td><td>" << e.pores << "</td><td>" << f("%.4g", e.pore_volume * vu.scale) << "</td>";
    else
      o << "<td class=\"warn\" colspan=\"4\">never reaches it</td>";
    o << "<td>" << r.trapped().size() << "</td><td>" << f("%.4g", r.trapped_volume() * vu.scale) << "</td><td>"
      << (r.time_filled >= 0 ? f("%.4g", r.time_filled) : "not reached") << "</td><td>" << f("%.4f", r.final_fill())
      << "</td><td>" << f("%.3g", max_gate_speed(r)) << "</td><td>" << f("%.3g", r.critical_gate_velocity) << "</td><td"
      << (r.gate_excess() > 0 ? " class=\"warn\"" : "") << ">" << f("%.3g", r.gate_excess()) << "</td></tr>\n";
  }
  o << "</table>\n";
  std::vector<size_t> idx;
  for (const CompareEntry& e : c.entries) idx.push_back(e.run);
  PlotSpec p = fill_fraction_plot("plot-compare-fill");
  PlotSpec q;
  q.id = "plot-compare-pores";
  q.title = "Entrapped air volume over time";
  q.x_label = "time (s)";
  q.y_label = std::string("volume (") + (dim == 2 ? "mm2" : "mm3") + ")";
  q.y_min = 0.0;
  PlotSpec w = q;  // like with like: the air against the fill fraction
  w.id = "plot-compare-pores-fill";
  w.title = "Entrapped air volume against the fill fraction";
  w.x_label = "fill fraction";
  int k = 0;
  for (size_t i : idx) {
    const auto& r = runs[i];
    PlotSeries s{r.case_name, {}, {}, kPalette[k % 10], false};
    PlotSeries v = s, u = s;
    ++k;
    for (const auto& row : r.fill) {
      s.x.push_back(row.time), s.y.push_back(row.wet_fraction);
      v.x.push_back(row.time), v.y.push_back(row.pore_volume * vu.scale);
      u.x.push_back(row.wet_fraction), u.y.push_back(row.pore_volume * vu.scale);
    }
    p.series.push_back(s);
    q.series.push_back(v);
    w.series.push_back(u);
  }
  o << "<h2>Fill fraction</h2>\n" << svg_line_plot(p) << "<h2>Entrapped air</h2>\n" << svg_line_plot(w)
    << svg_line_plot(q);
  o << "<h2>Fill time of each run</h2>\n";
  k = 0;
  for (size_t i : idx) {
    Picture pic = runs[i].fill_time_picture;
    pic.id = "img-compare-" + std::to_string(++k);
    pic.caption = std::to_string(k) + ". " + runs[i].case_name + ": " + pic.caption;
    o << img(pic, 400);
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace ladle::analysis
