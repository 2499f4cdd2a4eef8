// SPDX-License-Identifier: MIT
#pragma once
/// The numerical sound speed chosen for the user (issue 16). Weak compressibility keeps the
/// density error near (|v| / c0)², so c0 ≥ 10 |v|max keeps it near 1 % (Monaghan 1994,
/// J. Comput. Phys. 110, 399, section 3; the rule DualSPHysics applies with its "coefsound").
/// `sound_speed = "auto"` takes ten times the fastest speed the case can reach, from its mesh.
#include <string>

#include "ladle/core/types.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle {

struct SolverSettings;

inline constexpr Real kSoundSpeedFactor = 10.0;  ///< c0 / |v|max

/// The fastest speed a case's flow is expected to reach, and what sets it.
struct ExpectedSpeed {
  Real speed = 0.0;    ///< m/s
  std::string source;  ///< for messages: "gate 'sprue': 1 m/s plus a free fall of 0.1 m"

  /// What "auto" chooses: kSoundSpeedFactor × speed, rounded up to 0.1 m/s.
  Real auto_sound_speed() const;
};

/// The largest of, in run coordinates (gravity g along ĝ, heights measured against ĝ):
/// - each gate: its top scheduled speed v and a free fall from the gate to the mold's lowest
///   wall particle, √(v² + 2 g Δz) (energy: metal from a gate cannot go faster);
/// - the initial fluid: the dam-break front's speed 2√(g H) over its height H (Ritter's
///   solution; DualSPHysics' "collapse speed"), and its free fall √(2 g Δz) from its top to the
///   mold's bottom;
/// - with neither, a free fall over the mold's height.
ExpectedSpeed expected_top_speed(const SolverSettings& s, const PointCloud& mesh, const std::string& mesh_file);

}  // namespace ladle
