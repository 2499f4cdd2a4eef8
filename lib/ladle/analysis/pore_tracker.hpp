// SPDX-License-Identifier: MIT
#pragma once
/// Tracks pores across snapshots by cell overlap and gives them stable ids.
///  - a new pore overlapping no old pore is born (or split off, see below);
///  - each old pore continues into the largest new pore it overlaps;
///  - merge: several old pores continue into one new pore: it keeps the id of the largest old
///    pore (by volume) and records the others as merged into it;
///  - split: one old pore overlaps several new pores: the largest keeps the id, the others get
///    new ids and record "split from";
///  - closure: an old pore with no successor pore (filled, vented, or shrunk below resolution).
#include <string>
#include <vector>

#include "ladle/analysis/pores.hpp"

namespace ladle::analysis {

struct PoreSample {
  double time = 0;
  Region region;                 ///< volume, centroid, bbox at that time
  Real equivalent_diameter = 0;  ///< m
};

enum class PoreEventKind { Birth, Merge, Split, Closure };
const char* pore_event_name(PoreEventKind k);

struct PoreEvent {
  double time = 0;
  PoreEventKind kind = PoreEventKind::Birth;
  int pore = 0;              ///< the pore the event happened to (the survivor of a merge)
  std::vector<int> others;   ///< merge: the ids merged in; split: the id it split from
  std::string detail;        ///< closure: "filled", "vented" or "below_resolution"
};

struct TrackedPore {
  int id = 0;
  double birth_time = 0;
  double end_time = -1;        ///< time of closure or merge into another pore; < 0 while open
  bool open = true;            ///< present in the latest snapshot
  int split_from = -1;         ///< id of the pore it split off from, -1 if none
  int merged_into = -1;        ///< id of the pore it merged into, -1 if none
  std::vector<int> merged_from;
  std::string closure;         ///< "", "filled", "vented", "below_resolution", "merged"
  std::vector<PoreSample> history;
  Real max_volume = 0;
  const PoreSample& last() const { return history.back(); }
};

class PoreTracker {
 public:
  explicit PoreTracker(int dimension) : dimension_(dimension) {}
  /// Adds one snapshot. Returns the pore id for each region of `air` (-1 for non-pores).
  std::vector<int> update(double time, const AirRegions& air);
  const std::vector<TrackedPore>& pores() const { return pores_; }
  const std::vector<PoreEvent>& events() const { return events_; }
  const TrackedPore* find(int id) const;
  /// Ids of the pores open after the latest snapshot (still trapped).
  std::vector<int> open_ids() const;

 private:
  int dimension_;
  int next_id_ = 1;
  std::vector<TrackedPore> pores_;   ///< index = id - 1
  std::vector<PoreEvent> events_;
  std::vector<int> prev_cell_id_;    ///< pore id per cell in the previous snapshot, -1 none
  std::vector<int> prev_open_;       ///< ids open in the previous snapshot
};

}  // namespace ladle::analysis
