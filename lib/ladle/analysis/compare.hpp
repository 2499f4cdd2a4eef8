// SPDX-License-Identifier: MIT
#pragma once
/// Several runs of one mold ranked like with like (ladle-post --compare): each run at the same
/// fill fraction, the last that every run reaches or one the user names (--at-fill), so that a
/// run stopped early (little metal, so little air) does not rank above a longer one. Where runs
/// are not comparable (another mold, another dx, a run that never reaches the fraction) the
/// comparison says so. With hot metal, a misrun (the casting is scrap) ranks below any run
/// without one, and cold-shut candidates (a seam) come before the air.
#include <string>
#include <vector>

#include "ladle/analysis/run_analysis.hpp"

namespace ladle::analysis {

/// One run at the comparison's fill fraction: its first snapshot there or past it.
struct CompareEntry {
  size_t run = 0;         ///< index into the runs
  bool reaches = false;   ///< its wet fraction reaches the comparison's fraction
  double time = -1;       ///< s, of that snapshot (< 0: never reached)
  int pores = 0;          ///< entrapped pores in it
  Real pore_volume = 0;   ///< entrapped air in it, m3 (2D: m2)
  /// Hot metal: cold-shut candidates seen by that snapshot (by the run's end where it never
  /// reaches the fraction), and the misruns at the run's end (a misrun is judged where the flow
  /// stopped, whatever the fraction).
  int cold_shuts = 0;
  int misruns = 0;
  Real misrun_volume = 0;  ///< m3 (2D: m2)
};

struct Comparison {
  double fill_fraction = 0;  ///< where the runs are compared
  bool named = false;        ///< given by the user; else the last fraction that every run reaches
  /// The runs that reach it, best first: less misrun volume at the end, then fewer cold-shut
  /// candidates there, then less entrapped air there, then sooner there, then less gate-velocity
  /// excess (volumes within half a cell count as equal); then those that do not, in the order given.
  std::vector<CompareEntry> entries;
  /// One line each: where runs are not comparable.
  std::vector<std::string> warnings;
  size_t ranked() const;
};

/// `at_fill` in (0, 1], or <= 0 for the last fraction every run reaches.
Comparison compare_runs(const std::vector<RunAnalysis>& runs, double at_fill);

}  // namespace ladle::analysis
