// SPDX-License-Identifier: MIT
#include "ladle/analysis/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ladle::analysis {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
/// "Nice" tick step for a range.
double tick_step(double span, int target) {
  if (!(span > 0)) return 1;
  const double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}
}  // namespace

std::string svg_line_plot(const PlotSpec& p) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : p.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (p.reference_y) y0 = std::min(y0, *p.reference_y), y1 = std::max(y1, *p.reference_y);
  if (x0 > x1) x0 = 0, x1 = 1;
  if (y0 > y1) y0 = 0, y1 = 1;
  if (!p.y_max) y1 += 0.05 * (y1 - y0);  // headroom
  if (p.y_min) y0 = *p.y_min;
  if (p.y_max) y1 = std::max(*p.y_max, y1);
  if (x1 - x0 < 1e-300) x1 = x0 + 1;
  if (y1 - y0 < 1e-300) y1 = y0 + 1;
  const double L = 70, R = 20, T = 30, B = 50;
  const double W = p.width - L - R, H = p.height - T - B;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * W; };
  auto Y = [&](double y) { return T + H - (y - y0) / (y1 - y0) * H; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" << html_escape(p.id) << "\" class=\"plot\" width=\""
    << p.width << "\" height=\"" << p.height << "\" viewBox=\"0 0 " << p.width << ' ' << p.height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<title>" << html_escape(p.title) << "</title>\n";
  o << "<rect x=\"0\" y=\"0\" width=\"" << p.width << "\" height=\"" << p.height << "\" fill=\"white\"/>\n";
  o << "<text x=\"" << px(L + W / 2) << "\" y=\"18\" text-anchor=\"middle\" font-weight=\"bold\">" << html_escape(p.title)
    << "</text>\n";
  // Ticks and grid.
  const double sx = tick_step(x1 - x0, 6), sy = tick_step(y1 - y0, 5);
  for (double t = std::ceil(x0 / sx - 1e-9) * sx; t <= x1 + 1e-9 * sx; t += sx)
    o << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(T) << "\" x2=\"" << px(X(t)) << "\" y2=\"" << px(T + H)
      << "\" stroke=\"#ddd\"/><text x=\"" << px(X(t)) << "\" y=\"" << px(T + H + 16) << "\" text-anchor=\"middle\">"
      << num(std::abs(t) < 1e-12 * sx ? 0.0 : t) << "</text>\n";
  for (double t = std::ceil(y0 / sy - 1e-9) * sy; t <= y1 + 1e-9 * sy; t += sy)
    o << "<line x1=\"" << px(L) << "\" y1=\"" << px(Y(t)) << "\" x2=\"" << px(L + W) << "\" y2=\"" << px(Y(t))
      << "\" stroke=\"#ddd\"/><text x=\"" << px(L - 6) << "\" y=\"" << px(Y(t) + 4) << "\" text-anchor=\"end\">"
      << num(std::abs(t) < 1e-12 * sy ? 0.0 : t) << "</text>\n";
  o << "<rect x=\"" << px(L) << "\" y=\"" << px(T) << "\" width=\"" << px(W) << "\" height=\"" << px(H)
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << px(L + W / 2) << "\" y=\"" << px(p.height - 10) << "\" text-anchor=\"middle\">"
    << html_escape(p.x_label) << "</text>\n";
  o << "<text x=\"16\" y=\"" << px(T + H / 2) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << px(T + H / 2)
    << ")\">" << html_escape(p.y_label) << "</text>\n";
  if (p.reference_y) {
    o << "<line x1=\"" << px(L) << "\" y1=\"" << px(Y(*p.reference_y)) << "\" x2=\"" << px(L + W) << "\" y2=\""
      << px(Y(*p.reference_y)) << "\" stroke=\"#d62728\" stroke-dasharray=\"6 4\"/>\n";
    o << "<text x=\"" << px(L + W - 4) << "\" y=\"" << px(Y(*p.reference_y) - 4) << "\" text-anchor=\"end\" fill=\"#d62728\">"
      << html_escape(p.reference_label) << "</text>\n";
  }
  int legend = 0;
  for (const auto& s : p.series) {
    std::string pts;
    auto flush = [&]() {
      if (pts.empty()) return;
      o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"2\""
        << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << " points=\"" << pts << "\"/>\n";
      pts.clear();
    };
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts += px(X(s.x[i])) + "," + px(Y(std::clamp(s.y[i], y0, y1))) + " ";
    }
    flush();
    const double ly = T + 14 + 16 * legend++;
    o << "<line x1=\"" << px(L + 10) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(L + 30) << "\" y2=\"" << px(ly - 4)
      << "\" stroke=\"" << s.colour << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"5 3\"" : "")
      << "/><text x=\"" << px(L + 36) << "\" y=\"" << px(ly) << "\">" << html_escape(s.name) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace ladle::analysis
