// SPDX-License-Identifier: MIT
#include "ladle/analysis/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "ladle/core/text.hpp"

namespace ladle::analysis {
namespace {

double highest_fill(const RunAnalysis& r) {
  double f = 0;
  for (const FillRow& row : r.fill) f = std::max(f, row.wet_fraction);
  return f;
}

CompareEntry entry_at(const RunAnalysis& r, size_t index, double fraction) {
  CompareEntry e;
  e.run = index;
  for (const FillRow& row : r.fill) {
    if (row.wet_fraction < fraction) continue;
    e.reaches = true;
    e.time = row.time;
    e.pores = row.pores;
    e.pore_volume = row.pore_volume;
    break;
  }
  for (const ColdShut& m : r.meetings) e.cold_shuts += m.cold && (!e.reaches || m.time <= e.time) ? 1 : 0;
  e.misruns = int(r.misruns.size());
  e.misrun_volume = r.misrun_volume();
  return e;
}

bool same_grid(const CavityMask& a, const CavityMask& b) {
  return a.dimension == b.dimension && a.cells == b.cells && std::abs(a.spacing - b.spacing) <= 1e-9 * a.spacing &&
         (a.origin - b.origin).norm() <= 1e-6 * a.spacing && a.inside == b.inside;
}

/// Whether two mold files hold the same bytes (the same path, or copies).
bool same_content(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  if (std::filesystem::weakly_canonical(a, ea) == std::filesystem::weakly_canonical(b, eb) && !ea && !eb) return true;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  if (!fa || !fb) return a == b;
  return std::equal(std::istreambuf_iterator<char>(fa), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(fb), std::istreambuf_iterator<char>());
}

/// Another cavity or another dx than the first run's. At the same dx the cavity grids are
/// compared (the same mold, sliced and scaled alike, whatever its file is called); across dx,
/// the mold files' contents.
void check_like(const std::vector<RunAnalysis>& runs, std::vector<std::string>& warnings) {
  const RunAnalysis& first = runs[0];
  for (size_t k = 1; k < runs.size(); ++k) {
    const RunAnalysis& r = runs[k];
    const bool same_dx = std::abs(r.dx - first.dx) <= 1e-9 * first.dx;
    const bool same_cavity = same_dx ? same_grid(r.mask, first.mask) : same_content(r.mold_file, first.mold_file);
    if (!same_cavity)
      warnings.push_back(r.case_file + ": another cavity than " + first.case_file + " (mold " + r.mold_file +
                         " against " + first.mold_file + ")");
    if (!same_dx)
      warnings.push_back(r.case_file + ": dx " + printf_string("%.4g", r.dx * 1e3) + " mm against " +
                         printf_string("%.4g", first.dx * 1e3) + " mm in " + first.case_file +
                         " (pores of a few dx differ with the resolution)");
  }
}

}  // namespace

size_t Comparison::ranked() const {
  return size_t(std::count_if(entries.begin(), entries.end(), [](const CompareEntry& e) { return e.reaches; }));
}

Comparison compare_runs(const std::vector<RunAnalysis>& runs, double at_fill) {
  Comparison c;
  if (runs.empty()) return c;
  c.named = at_fill > 0;
  if (c.named) {
    c.fill_fraction = at_fill;
  } else {
    c.fill_fraction = highest_fill(runs[0]);
    for (const RunAnalysis& r : runs) c.fill_fraction = std::min(c.fill_fraction, highest_fill(r));
  }
  check_like(runs, c.warnings);
  std::vector<CompareEntry> reached, missed;
  for (size_t k = 0; k < runs.size(); ++k) {
    CompareEntry e = entry_at(runs[k], k, c.fill_fraction);
    if (e.reaches) {
      reached.push_back(e);
      continue;
    }
    missed.push_back(e);
    c.warnings.push_back(runs[k].case_file + ": never reaches fill fraction " + printf_string("%.4f", c.fill_fraction) +
                         " (it ends at " + printf_string("%.4f", highest_fill(runs[k])) + "): not ranked");
  }
  std::stable_sort(reached.begin(), reached.end(), [&](const CompareEntry& a, const CompareEntry& b) {
    const RunAnalysis &ra = runs[a.run], &rb = runs[b.run];
    const double tol = 0.5 * std::max(ra.mask.cell_volume(), rb.mask.cell_volume());
    if (std::abs(a.misrun_volume - b.misrun_volume) > tol) return a.misrun_volume < b.misrun_volume;
    if (a.cold_shuts != b.cold_shuts) return a.cold_shuts < b.cold_shuts;
    if (std::abs(a.pore_volume - b.pore_volume) > tol) return a.pore_volume < b.pore_volume;
    if (a.time != b.time) return a.time < b.time;
    return ra.gate_excess() < rb.gate_excess();
  });
  c.entries = reached;
  c.entries.insert(c.entries.end(), missed.begin(), missed.end());
  return c;
}

}  // namespace ladle::analysis
