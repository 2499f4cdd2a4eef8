// SPDX-License-Identifier: MIT
#pragma once
/// Fill time: per cavity cell, the first snapshot time at which it was wet; and the regions
/// that fill last (the latest ~5 % of the cavity volume), where vents and overflows belong.
#include <cstdint>
#include <limits>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/analysis/pores.hpp"

namespace ladle::analysis {

class FillTimeField {
 public:
  explicit FillTimeField(const CavityMask& mask);
  /// Records a snapshot: cells wet for the first time get fill time `time`.
  void add(double time, const std::vector<std::uint8_t>& wet);
  /// Per cell: first wet time (s); NaN for mold cells and cavity cells never wet.
  const std::vector<double>& times() const { return time_; }

 private:
  std::vector<double> time_;
};

struct LateRegion : Region {
  double earliest_time = 0;    ///< s, the earliest fill time in the region (NaN if never filled)
  Index never_filled_cells = 0;
};

/// The last-filling cells: cavity cells ranked by fill time (never-wet cells last), the latest
/// `fraction` of the cavity volume (ties included), split into face-connected components,
/// largest first. `labels` (optional) gets the component per cell, -1 elsewhere.
std::vector<LateRegion> last_to_fill(const CavityMask& mask, const std::vector<double>& fill_time,
                                     double fraction = 0.05, std::vector<int>* labels = nullptr);

}  // namespace ladle::analysis
