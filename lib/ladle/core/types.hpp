// SPDX-License-Identifier: MIT
#pragma once
/// Basic numeric types shared by every module. Lengths are metres, times seconds, SI throughout.
/// A 2D run stores its particles in the x-y plane with z = 0, so one code path serves 2D and 3D.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

namespace ladle {

using Real = double;
using Vec3 = Eigen::Vector3d;
using Index = std::int64_t;

/// Element-wise streams over particles (a few flops each: predictor, corrector, kick, permute,
/// cell-of pass), or over a cavity grid's cells (the air model's passes), go parallel only above
/// this many elements: waking a passive-waiting thread costs tens of microseconds, more than
/// 30 000 particles' worth of such a loop (the seed fill's 2-thread integrate phase took 11 s
/// against 5 s on one).
inline constexpr std::size_t kParallelStream = 32768;

/// floor(u) as an integer, for |u| < 2^31: without SSE4.1 std::floor is a call into libm, and
/// the cell lookups of the air model and the colour function make one per particle or cell.
inline std::int64_t floor_index(double u) {
  const auto t = static_cast<std::int64_t>(u);  // truncates towards zero
  return t - (u < static_cast<double>(t) ? 1 : 0);
}

/// Version written into every output file (FieldData `ladle_format_version`, JSON key).
inline constexpr int kFormatVersion = 1;

}  // namespace ladle
