// SPDX-License-Identifier: MIT
#pragma once
/// The solver's bubbles (run/bubbles.csv of ladle-solve, air/air_model.hpp): each pore of a
/// snapshot is matched with the bubble whose centroid lies in its bounding box, so the pore
/// report gives the air's pressure and mass beside the pore's shape.
#include <filesystem>
#include <functional>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/voids/regions.hpp"

namespace ladle::analysis {

struct SolverBubble {
  double time = 0;
  int id = 0;
  double volume = 0;    ///< m3 (2D: m2)
  double pressure = 0;  ///< Pa, absolute
  double air_mass = 0;  ///< kg (2D: kg/m)
  Vec3 centroid = Vec3::Zero();
};

/// The snapshot rows (event empty) of bubbles.csv; none when the file is missing (a run with
/// [air] model = "none"). A malformed line is an InputError naming the file and the line.
std::vector<SolverBubble> read_bubbles_csv(const std::filesystem::path& file);

/// One pore followed through a run by where it lies, whatever ids the tracker gives it when it
/// vents and closes again: at each snapshot time of `bubbles` (in file order, which is time
/// order), the largest bubble by volume that `select` accepts; snapshots with none are skipped.
std::vector<SolverBubble> largest_per_snapshot(const std::vector<SolverBubble>& bubbles,
                                               const std::function<bool(const SolverBubble&)>& select);

/// The bubble of `bubbles` at `time` (to 1e-9 s) whose centroid lies in `pore`'s bounding box,
/// the one nearest the pore's centroid when several do; null when none.
const SolverBubble* bubble_of_pore(const std::vector<SolverBubble>& bubbles, double time, const Region& pore);

}  // namespace ladle::analysis
