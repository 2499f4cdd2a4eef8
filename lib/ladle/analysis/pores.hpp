// SPDX-License-Identifier: MIT
#pragma once
/// Air in one snapshot: the regions of dry cavity cells, split as the solver splits its bubbles
/// (voids/regions.hpp, label_dry_regions: the face-connected components of the dry cells opened
/// by dx, each with the dry cells of its films and necks that it reaches first). A region whose
/// core touches a vent box or the grid's open border is vented air (it escapes); otherwise it is
/// entrapped air, a pore, unless its core is smaller than a (2 dx)^d block of cells, the
/// resolution limit of the SPH colour function ("below resolution": counted, not reported as a
/// pore). A region's size counts all its dry cells.
#include <cstdint>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/voids/regions.hpp"
#include "ladle/core/types.hpp"

namespace ladle::analysis {

using ladle::Box;
using ladle::label_components;
using ladle::measure_regions;
using ladle::Region;

enum class AirKind { Pore, Vented, BelowResolution };
const char* air_kind_name(AirKind k);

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

/// Classifies the dry cavity cells of one snapshot. `dx` is the particle spacing; `open` the
/// cells of voids/regions.hpp open_cells, which do not change from snapshot to snapshot.
AirRegions find_air_regions_with_open_cells(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                                            const std::vector<std::uint8_t>& open, Real dx);
/// The same with the open cells of the open `vents`.
AirRegions find_air_regions(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                            const std::vector<Box>& vents, Real dx);

/// Diameter of the sphere (3D) or circle (2D) of the given volume (area).
Real equivalent_diameter(Real volume, int dimension);

}  // namespace ladle::analysis
