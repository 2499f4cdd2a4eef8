// SPDX-License-Identifier: MIT
#pragma once
/// The cavity on its uniform grid (cavity.vti of ladle-mesh, spacing dx/2, run coordinates) and
/// the wet/dry rule that both the solver's air model and ladle-post apply to it. A cavity cell
/// is wet where the SPH colour function of the fluid particles
///   C(x) = sum_j m_j / rho_j W(|x - x_j|, h) > 0.5
/// with the cubic spline of Eq. (3) of the seed paper. Next to the mold the colour is divided by
/// that of a full cavity (reference_colour) first. Mold cells are never wet and never air.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle {

/// The cavity mask on its uniform grid, in run coordinates (2D: x-y plane, one cell along z).
struct CavityMask {
  Vec3 origin = Vec3::Zero();            ///< m, corner of cell (0,0,0)
  Real spacing = 1.0;                    ///< m
  std::array<int, 3> cells = {1, 1, 1};
  int dimension = 3;
  std::vector<std::uint8_t> inside;      ///< 1 cavity, 0 mold; size n_cells()
  std::vector<float> distance;           ///< m, signed distance to the mold (optional; empty = unknown)

  Index n_cells() const { return Index(cells[0]) * cells[1] * cells[2]; }
  Index index(int i, int j, int k) const { return (Index(k) * cells[1] + j) * cells[0] + i; }
  std::array<int, 3> ijk(Index c) const {
    return {int(c % cells[0]), int((c / cells[0]) % cells[1]), int(c / (Index(cells[0]) * cells[1]))};
  }
  /// Cell centre; z = 0 in 2D (where the particles are).
  Vec3 centre(Index c) const;
  Vec3 centre(int i, int j, int k) const {
    return {origin.x() + spacing * (i + 0.5), origin.y() + spacing * (j + 0.5),
            dimension == 2 ? 0.0 : origin.z() + spacing * (k + 0.5)};
  }
  /// m2 in 2D (per unit depth), m3 in 3D.
  Real cell_volume() const { return dimension == 2 ? spacing * spacing : spacing * spacing * spacing; }
  /// m in 2D (per unit depth), m2 in 3D.
  Real face_area() const { return dimension == 2 ? spacing : spacing * spacing; }
  Index cavity_cells() const;
  Real cavity_volume() const { return Real(cavity_cells()) * cell_volume(); }
  /// Whether cell (i, j, k) lies on the grid's outer layer (along the axes the dimension has).
  bool on_border(int i, int j, int k) const;
};

/// From cavity.vti (cell field `cavity`); throws InputError naming `file` when it is missing.
CavityMask cavity_mask_from_grid(const ImageGrid& grid, int dimension, const std::string& file);
/// An all-cavity box [lo, hi] at `spacing` (tests, synthetic cases); 2D ignores z.
CavityMask box_cavity(const Vec3& lo, const Vec3& hi, Real spacing, int dimension);

/// Colour function of the points `x` with volumes m/rho at every cavity cell centre (0 in mold
/// cells). Each point adds its kernel to the cells within 2h, in the order of a cell list of bin
/// size 2h over the points (so a cell's sum does not depend on the thread count); parallel over
/// slabs of cells.
std::vector<float> colour_field(const CavityMask& mask, std::span<const Vec3> x, std::span<const Real> volume, Real h);

/// The colour function of a completely filled cavity (the kernel integrated over the cavity
/// cells): 1 in the bulk, about 0.5 next to a flat wall, less in corners and along edges. Cells
/// farther than 2h + one cell from the mold (by `distance`, when known) are 1 without summing.
std::vector<float> reference_colour(const CavityMask& mask, Real h);

/// 1 where the cell is cavity and colour > threshold, else 0. With `reference` (same size), the
/// wall-corrected colour / reference is compared instead, so the kernel's truncation at the mold
/// wall does not leave a false dry film along walls, edges and corners.
std::vector<std::uint8_t> wet_cells(const CavityMask& mask, const std::vector<float>& colour, Real threshold = 0.5,
                                    const std::vector<float>* reference = nullptr);

}  // namespace ladle
