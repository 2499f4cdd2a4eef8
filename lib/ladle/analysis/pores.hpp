// SPDX-License-Identifier: MIT
#pragma once
/// Air in one snapshot: face-connected components of dry cavity cells. A component touching a
/// vent box is vented air (it escapes); otherwise it is entrapped air, a pore, unless it is
/// smaller than a (2 dx)^d block of cells, the resolution limit of the SPH colour function
/// ("below resolution": counted, not reported as a pore).
#include <cstdint>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/core/types.hpp"

namespace ladle {
struct CaseConfig;
}

namespace ladle::analysis {

/// Axis-aligned box in run coordinates.
struct Box {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
};

/// The case's vent boxes in run coordinates (2D: projected with config.to_run).
std::vector<Box> vent_boxes_in_run(const CaseConfig& config);

enum class AirKind { Pore, Vented, BelowResolution };
const char* air_kind_name(AirKind k);

/// One connected region of cells.
struct Region {
  Index cells = 0;
  Real volume = 0;                          ///< m3 (2D: m2)
  Vec3 centroid = Vec3::Zero();             ///< m
  Vec3 bbox_min = Vec3::Zero(), bbox_max = Vec3::Zero();  ///< m, cell faces
};

struct AirRegion : Region {
  AirKind kind = AirKind::Pore;
};

struct AirRegions {
  std::vector<int> label;          ///< per cell: index into `regions`, -1 for wet or mold cells
  std::vector<AirRegion> regions;
  Index min_pore_cells = 0;        ///< components with fewer cells are below resolution
  Real resolution_volume = 0;      ///< (2 dx)^d, m3 (2D: m2)
  int count(AirKind k) const;
  Real volume(AirKind k) const;
};

/// Face-connected components of the cells where `select` is non-zero. Returns the label per cell
/// (-1 where not selected) and sets `count`.
std::vector<int> label_components(const CavityMask& mask, const std::vector<std::uint8_t>& select, int* count);

/// Size, centroid and bounding box of each labelled region.
std::vector<Region> measure_regions(const CavityMask& mask, const std::vector<int>& label, int count);

/// Classifies the dry cavity cells of one snapshot. `dx` is the particle spacing.
AirRegions find_air_regions(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                            const std::vector<Box>& vents, Real dx);

/// Diameter of the sphere (3D) or circle (2D) of the given volume (area).
Real equivalent_diameter(Real volume, int dimension);

}  // namespace ladle::analysis
