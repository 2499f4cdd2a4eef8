// SPDX-License-Identifier: MIT
// ladle-seed-measure CASE.toml: the numbers docs/seed-reproduction.md compares with the seed
// paper, measured from a finished run's snapshots (run/particles.pvd):
//  - first snapshot with fluid under the bar's underside (y >= 54 mm - 1.5 dx): over the gate
//    (|x| <= 5 mm, the jet) and beside the stem (10 <= |x| <= 25 mm, the rising level);
//  - the level in the side bands 30 <= |x| <= 45 mm, as band fluid area / band width
//    (no voids assumed), and when it passes y = 54 mm and y = 130 mm;
//  - the speed at the top of the mound over the gate (mean of the 3 highest particles, |x| <= 5 mm);
//  - with the air model (run/bubbles.csv), the two lower pores (issue 15's target: each keeps
//    at least 90 % of its air at closure until 0.43 s): on each side of the jet, the largest
//    bubble under the bar (centroid y < 54 mm) of at least 300 dx^2, from the first snapshot
//    that has one; its air mass, area and gauge pressure then and at the last snapshot, and the
//    least air it held in between, as shares of the first.
// Prints JSON on stdout.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "ladle/analysis/bubble_table.hpp"
#include "ladle/io/case_config.hpp"
#include "ladle/io/point_cloud.hpp"

using namespace ladle;

namespace {

/// The lower pore on one side (`left`: x < 0) from the solver's bubbles; null when none closed.
nlohmann::json lower_pore(const std::vector<analysis::SolverBubble>& bubbles, bool left, double dx,
                          double atmosphere) {
  const double bar = 0.054, least_area = 300 * dx * dx;
  const auto largest = analysis::largest_per_snapshot(bubbles, [&](const analysis::SolverBubble& b) {
    return b.centroid.y() < bar && (b.centroid.x() < 0) == left && b.volume >= least_area;
  });
  if (largest.empty()) return nullptr;
  const auto& first = largest.front();
  const auto& last = largest.back();
  double least_air = 1;
  for (const auto& b : largest) least_air = std::min(least_air, b.air_mass / first.air_mass);
  auto state = [&](const analysis::SolverBubble& b) {
    return nlohmann::json{{"time_s", b.time},          {"id", b.id},
                          {"area_m2", b.volume},       {"air_mass_kg_per_m", b.air_mass},
                          {"gauge_pressure_Pa", b.pressure - atmosphere}, {"centroid_m", {b.centroid.x(), b.centroid.y()}}};
  };
  return {{"first", state(first)},
          {"last", state(last)},
          {"air_kept_at_last", last.air_mass / first.air_mass},
          {"area_kept_at_last", last.volume / first.volume},
          {"least_air_kept", least_air}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ladle-seed-measure CASE.toml\n");
    return 2;
  }
  const CaseConfig c = read_case(argv[1]);
  const auto series = read_pvd(c.run_dir() / "particles.pvd");
  const double dx = c.dx, bar = 0.054;
  nlohmann::json j, levels = nlohmann::json::array();
  double jet_reach = -1, side_reach = -1, level_54 = -1, level_130 = -1;
  for (const auto& [t, file] : series) {
    const PointCloud s = read_vtp(file);
    const auto& kind = s.require("kind", 1, file.string()).values;
    const auto& vel = s.require("velocity", 3, file.string()).values;
    double band_particles = 0;
    std::vector<std::pair<double, double>> mound;  // (y, speed) over the gate
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (kind[i] != 0) continue;
      const double ax = std::abs(s.points[i].x()), y = s.points[i].y();
      const bool under_bar = y >= bar - 1.5 * dx && y < bar;
      if (under_bar && ax <= 0.005 && jet_reach < 0) jet_reach = t;
      if (under_bar && ax >= 0.010 && ax <= 0.025 && side_reach < 0) side_reach = t;
      if (ax >= 0.030 && ax <= 0.045 && y > 0) band_particles += 1;
      if (ax <= 0.005 && y > 0)
        mound.emplace_back(y, std::hypot(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]));
    }
    const double level = band_particles * dx * dx / 0.030;
    if (level >= bar && level_54 < 0) level_54 = t;
    if (level >= 0.130 && level_130 < 0) level_130 = t;
    std::sort(mound.begin(), mound.end(), [](auto& a, auto& b) { return a.first > b.first; });
    double top_speed = 0, top_y = 0;
    const size_t n = std::min<size_t>(3, mound.size());
    for (size_t k = 0; k < n; ++k) {
      top_speed += mound[k].second / double(n);
      top_y += mound[k].first / double(n);
    }
    levels.push_back({{"time_s", t}, {"side_level_m", level}, {"mound_top_y_m", top_y}, {"mound_top_speed_m_s", top_speed}});
  }
  j["case"] = c.name;
  j["output_interval_s"] = c.output_interval;
  j["jet_reaches_bar_s"] = jet_reach;
  j["level_beside_stem_reaches_bar_s"] = side_reach;
  j["side_level_reaches_54mm_s"] = level_54;
  j["side_level_reaches_130mm_s"] = level_130;
  j["series"] = levels;
  const auto bubbles = analysis::read_bubbles_csv(c.run_dir() / "bubbles.csv");
  if (!bubbles.empty() && c.dimension == 2) {
    const double atmosphere = c.air.atmospheric_pressure;
    j["lower_pores"] = {{"left", lower_pore(bubbles, true, dx, atmosphere)},
                        {"right", lower_pore(bubbles, false, dx, atmosphere)}};
  }
  std::printf("%s\n", j.dump(2).c_str());
  return 0;
}
