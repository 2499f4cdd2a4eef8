// SPDX-License-Identifier: MIT
#pragma once
/// Fluid occupancy of the cavity: the SPH colour function of the fluid particles sampled on the
/// cavity mask's grid (cavity.vti, spacing dx/2, run coordinates). A cavity cell is wet where
///   C(x) = sum_j m_j / rho_j W(|x - x_j|, h) > 0.5
/// with the cubic spline of Eq. (3). Mold cells are never wet and never air. Next to the mold the
/// colour is divided by that of a full cavity (reference_colour) before the comparison.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle::analysis {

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
  /// m2 in 2D (per unit depth), m3 in 3D.
  Real cell_volume() const { return dimension == 2 ? spacing * spacing : spacing * spacing * spacing; }
  Index cavity_cells() const;
  Real cavity_volume() const { return Real(cavity_cells()) * cell_volume(); }
};

/// From cavity.vti (cell field `cavity`); throws InputError naming `file` when it is missing.
CavityMask cavity_mask_from_grid(const ImageGrid& grid, int dimension, const std::string& file);
/// An all-cavity box [lo, hi] at `spacing` (tests, synthetic cases); 2D ignores z.
CavityMask box_cavity(const Vec3& lo, const Vec3& hi, Real spacing, int dimension);
/// An ImageGrid with the mask's geometry and no fields (for writing results).
ImageGrid empty_image(const CavityMask& mask);

/// The particles of one snapshot that the analysis needs (fluid and inlet).
struct Particles {
  std::vector<Vec3> position;   ///< m, run coordinates
  std::vector<Vec3> velocity;   ///< m/s
  std::vector<Real> volume;     ///< m_j / rho_j (m3, or m2 per unit depth in 2D)
  std::vector<Real> mass;       ///< kg (2D: per unit depth, as the solver writes it)
  std::vector<int> kind;        ///< 0 fluid, 3 inlet
  std::size_t size() const { return position.size(); }
  /// Adds one particle (tests).
  void add(const Vec3& x, Real mass, Real density, const Vec3& v = Vec3::Zero(), int kind = 0);
  Real fluid_mass() const;
};

/// Fluid (kind 0) and inlet (kind 3) particles of a solver snapshot; InputError on missing fields.
Particles particles_from_cloud(const PointCloud& cloud, const std::string& file);

/// Cubic spline kernel, Eq. (3): W(q) with q = r/h, normalised in `dimension` (2 or 3)
/// (ladle/kernels/cubic_spline.hpp, the solver's kernel).
Real cubic_spline(Real r, Real h, int dimension);

/// Colour function of the fluid particles (kind 0) at every cavity cell centre (0 in mold
/// cells). Uses a cell list of bin size 2h over the particles; parallel over cells.
std::vector<float> colour_field(const CavityMask& mask, const Particles& particles, Real h);

/// The colour function of a completely filled cavity (the kernel integrated over the cavity
/// cells): 1 in the bulk, about 0.5 next to a flat wall, less in corners and along edges. Cells
/// farther than 2h + one cell from the mold (by `distance`, when known) are 1 without summing.
std::vector<float> reference_colour(const CavityMask& mask, Real h);

/// 1 where the cell is cavity and colour > threshold, else 0. With `reference` (same size), the
/// wall-corrected colour / reference is compared instead, so the kernel's truncation at the mold
/// wall does not leave a false dry film along walls, edges and corners.
std::vector<std::uint8_t> wet_cells(const CavityMask& mask, const std::vector<float>& colour, Real threshold = 0.5,
                                    const std::vector<float>* reference = nullptr);

}  // namespace ladle::analysis
