// SPDX-License-Identifier: MIT
#pragma once
/// Basic numeric types shared by every module. Lengths are metres, times seconds, SI throughout.
/// A 2D run stores its particles in the x-y plane with z = 0, so one code path serves 2D and 3D.
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace ladle {

using Real = double;
using Vec3 = Eigen::Vector3d;
using Index = std::int64_t;

/// Version written into every output file (FieldData `ladle_format_version`, JSON key).
inline constexpr int kFormatVersion = 1;

}  // namespace ladle
