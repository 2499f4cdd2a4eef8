// SPDX-License-Identifier: MIT
#pragma once
/// Gate velocity: the mean normal speed of the particles just inside each gate (a slab of depth
/// ~1.5 dx after the gate plane, within the gate patch), compared with the critical velocity.
#include <string>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/core/types.hpp"

namespace ladle {
struct CaseConfig;
}

namespace ladle::analysis {

/// A gate in run coordinates.
struct GatePatch {
  std::string name;
  Vec3 centre = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();   ///< unit, into the cavity
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitZ();  ///< unit in-plane directions (2D: only u)
  Real half_u = 0, half_v = 0;   ///< m, half extents (rectangle)
  bool circle = false;
  Real radius = 0;               ///< m, circle
  int dimension = 3;
  /// True where `x` lies above the patch (inside its outline, ignoring the normal offset).
  bool covers(const Vec3& x) const;
};

std::vector<GatePatch> gate_patches_in_run(const CaseConfig& config);

struct GateSample {
  double speed = 0;   ///< m/s, mean of v . n; NaN when no particle is in the slab
  int particles = 0;
};

/// Mean normal speed of the fluid and inlet particles with 0 < (x - c) . n <= depth.
GateSample gate_normal_speed(const GatePatch& gate, const Particles& particles, Real depth);

}  // namespace ladle::analysis
