// SPDX-License-Identifier: MIT
#include "ladle/analysis/bubble_table.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "ladle/core/error.hpp"

namespace ladle::analysis {

std::vector<SolverBubble> read_bubbles_csv(const std::filesystem::path& file) {
  std::vector<SolverBubble> out;
  std::ifstream in(file);
  if (!in) return out;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("time_s,id,volume,pressure_Pa,air_mass_kg,x,y,z,event", 0) != 0)
        throw InputError(file.string(), "line " + std::to_string(number), "not the header of a bubbles.csv");
      header = true;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() == 8 && !line.empty() && line.back() == ',') cells.emplace_back();
    if (cells.size() != 9) throw InputError(file.string(), "line " + std::to_string(number), "needs 9 columns");
    if (!cells[8].empty()) continue;  // an event, not a snapshot's state
    SolverBubble b;
    try {
      size_t used = 0;
      auto number_at = [&](int k) {
        const double v = std::stod(cells[size_t(k)], &used);
        if (used != cells[size_t(k)].size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
      };
      b.time = number_at(0);
      b.id = int(number_at(1));
      b.volume = number_at(2);
      b.pressure = number_at(3);
      b.air_mass = number_at(4);
      b.centroid = Vec3(number_at(5), number_at(6), number_at(7));
    } catch (const std::exception&) {
      throw InputError(file.string(), "line " + std::to_string(number), "a column is not a finite number");
    }
    out.push_back(b);
  }
  return out;
}

std::vector<SolverBubble> largest_per_snapshot(const std::vector<SolverBubble>& bubbles,
                                               const std::function<bool(const SolverBubble&)>& select) {
  std::vector<SolverBubble> out;
  for (const SolverBubble& b : bubbles) {
    if (!select(b)) continue;
    if (!out.empty() && std::abs(out.back().time - b.time) < 1e-9) {
      if (b.volume > out.back().volume) out.back() = b;
    } else {
      out.push_back(b);
    }
  }
  return out;
}

const SolverBubble* bubble_of_pore(const std::vector<SolverBubble>& bubbles, double time, const Region& pore) {
  const SolverBubble* best = nullptr;
  double best_d2 = 0;
  for (const SolverBubble& b : bubbles) {
    if (std::abs(b.time - time) > 1e-9) continue;
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && b.centroid[a] >= pore.bbox_min[a] - 1e-12 && b.centroid[a] <= pore.bbox_max[a] + 1e-12;
    if (!inside) continue;
    const double d2 = (b.centroid - pore.centroid).squaredNorm();
    if (!best || d2 < best_d2) best = &b, best_d2 = d2;
  }
  return best;
}

}  // namespace ladle::analysis
