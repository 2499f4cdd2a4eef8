// SPDX-License-Identifier: MIT
#pragma once
/// Connected regions of cavity cells (face neighbours) and their size, centroid and bounding
/// box; vent boxes in run coordinates. ladle-post's pores and fill-time regions and the solver's
/// bubbles are these regions.
#include <cmath>
#include <cstdint>
#include <vector>

#include "ladle/core/case_types.hpp"
#include "ladle/voids/cavity_grid.hpp"

namespace ladle {

/// Whether cell centre `x` lies within `tol` of `box` (along the axes of `dimension`).
bool near_box(const Vec3& x, const Box& box, Real tol, int dimension);
/// Whether cell c reaches the vent `box`: its centre within a cell (its half-width and half a
/// cell more) of the box, so that a box drawn in the mold just beyond the cavity wall still
/// catches the air against that wall.
inline bool near_vent(const CavityMask& mask, Index c, const Box& box) {
  return near_box(mask.centre(c), box, mask.spacing, mask.dimension);
}
/// The cavity cells where air is at the atmosphere's pressure: on the grid's open border, or
/// reaching one of the open `vents` (near_vent). A region of dry cells with one of them is
/// vented, in the solver (air/air_model.hpp) and in ladle-post alike.
std::vector<std::uint8_t> open_cells(const CavityMask& mask, const std::vector<Box>& vents);

/// One connected region of cells.
struct Region {
  Index cells = 0;
  Real volume = 0;                          ///< m3 (2D: m2)
  Vec3 centroid = Vec3::Zero();             ///< m
  Vec3 bbox_min = Vec3::Zero(), bbox_max = Vec3::Zero();  ///< m, cell faces
};

/// Face-connected components of the cells where `select` is non-zero. Returns the label per cell
/// (-1 where not selected) and sets `count`.
std::vector<int> label_components(const CavityMask& mask, const std::vector<std::uint8_t>& select, int* count);

/// Size, centroid and bounding box of each labelled region.
std::vector<Region> measure_regions(const CavityMask& mask, const std::vector<int>& label, int count);

/// Dry cavity cells: cavity and not wet.
std::vector<std::uint8_t> dry_cells(const CavityMask& mask, const std::vector<std::uint8_t>& wet);

/// The morphological opening of `dry` by a box of `radius` cells (erosion, then dilation, kept
/// within `dry`; mold cells count as not dry): necks and films of dry cells narrower than
/// 2 radius + 1 cells go. The colour function reads a liquid film of one or two particles as a
/// broken one, so the dry cells seem to run through it; air does not get through it. The
/// solver's bubbles are the regions of the opened cells (radius = dx in cells: films and necks
/// thinner than about 2 dx do not join regions), and so are ladle-post's pores (label_dry_regions).
std::vector<std::uint8_t> open_dry_cells(const CavityMask& mask, const std::vector<std::uint8_t>& dry, int radius);

/// The dry cells split into regions as the solver's bubbles split them: the cores are the
/// components of the opened dry cells (open_dry_cells, `radius`), numbered as label_components
/// numbers them, and every other dry cell joins the core it reaches first through dry cells
/// (breadth-first from all cores at once, a layer at a time, cells in index order), so that a
/// film or neck splits between the regions on its two sides. Dry cells that reach no core form
/// regions of their own, numbered after the cores.
struct DryLabels {
  std::vector<int> label;          ///< per cell: the region, -1 where not dry
  std::vector<std::uint8_t> core;  ///< per cell: dry and kept by the opening
  int count = 0;                   ///< regions
  int cores = 0;                   ///< regions [0, cores) have a core; the rest do not
};
DryLabels label_dry_regions(const CavityMask& mask, const std::vector<std::uint8_t>& dry, int radius);
/// The cells within `radius` cells (a box) of a marked cell.
std::vector<std::uint8_t> dilate_cells(const CavityMask& mask, const std::vector<std::uint8_t>& mark, int radius);
/// open_dry_cells' radius for particle spacing dx on a grid of `spacing`: one dx.
inline int film_cells(Real dx, Real spacing) { return int(std::lround(dx / spacing)); }

}  // namespace ladle
