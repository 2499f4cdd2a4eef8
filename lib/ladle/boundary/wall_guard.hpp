// SPDX-License-Identifier: MIT
#pragma once
/// The wall guard: the cavity's signed distance, the wall-contact put-back and the leak test.
///
/// The composite wall keeps fluid off the surface, but it has a trap the seed paper does not
/// mention: a particle that reaches the site of a Type II ghost (dx/2 inside the wall, on the
/// continued lattice) feels no force from it, grad W(0) = 0, and the ghosts around it balance;
/// the Lennard-Jones layer of Eq. (16) (r0 = dx/4 at a dx/2 spacing) leaves gaps at the
/// midpoints. So a particle whose centre crossed the surface by less than dx is put back at r0
/// inside the cavity along the distance's gradient, and its velocity into the wall is removed
/// (a "wall contact"). One that went beyond dx (through a gap, or a wall thinner than the ghost
/// layers), or left the domain's box, is a leak: the caller removes and records it.
///
/// The guard reads and writes one particle at a time (position and the two velocities), so it
/// is tested alone and serves any particle range, on any rank.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/neighbors/cell_grid.hpp"

namespace ladle {

/// Cell-centred samples of the signed distance to the mold surface, positive inside the
/// cavity (the mesher's `signed_distance` field of cavity.vti).
struct DistanceImage {
  Vec3 origin = Vec3::Zero();            ///< m, corner of cell (0,0,0)
  Real spacing = 1.0;                    ///< m
  std::array<int, 3> cells = {1, 1, 1};  ///< 1 along z in 2D
  std::vector<double> values;            ///< m, x fastest
  std::int64_t index(int i, int j, int k) const { return (std::int64_t(k) * cells[1] + j) * cells[0] + i; }
};

/// The distance image as the guard keeps it, in tiles of 4 x 4 x 4 cells (4 x 4 in 2D). A tile
/// whose samples all lie farther than `band` from the surface keeps one number: the sample
/// nearest to zero, its sign kept, so a lower bound of the distance inside the cavity and an
/// upper bound outside. With band > 2.2 dx every sample that a put-back, its gradient or the
/// leak test reads at a particle within dx of the surface is the image's own (the eight
/// corners of a sample lie within a cell's diagonal of it, sqrt(3) dx/2 at spacing dx/2, and
/// the gradient's probes dx/4 farther: 2.12 dx at most); a particle farther off reads only
/// samples of its own sign beyond 1.26 dx, so it gets the same answer, and a run's results
/// are those of the whole image, bit for bit. Most of a large mold's box is farther off.
class TiledDistance {
 public:
  static constexpr int kTile = 4;
  TiledDistance(const DistanceImage& image, double band);
  /// The image's place and size (its samples are the tiles').
  const Vec3& origin() const { return origin_; }
  Real spacing() const { return spacing_; }
  const std::array<int, 3>& cells() const { return cells_; }
  double at(int i, int j, int k) const {
    const int ti = i / kTile, tj = j / kTile, tk = k / tile_z_;
    const size_t t = (size_t(tk) * size_t(tiles_[1]) + size_t(tj)) * size_t(tiles_[0]) + size_t(ti);
    const std::int32_t slot = slot_[t];
    if (slot < 0) return bound_[t];
    const int local = ((k - tk * tile_z_) * kTile + (j - tj * kTile)) * kTile + (i - ti * kTile);
    return values_[size_t(slot) * size_t(tile_cells_) + size_t(local)];
  }
  size_t tiles() const { return slot_.size(); }
  size_t stored_tiles() const { return values_.size() / size_t(tile_cells_); }
  size_t memory_bytes() const;

 private:
  Vec3 origin_;
  Real spacing_;
  std::array<int, 3> cells_;
  std::array<int, 3> tiles_ = {0, 0, 0};
  int tile_z_ = 1;      ///< cells of a tile along z: 1 in 2D
  int tile_cells_ = 0;
  std::vector<std::int32_t> slot_;  ///< per tile: its place in values_, or -1 (bound_ holds it)
  std::vector<double> bound_;        ///< per tile not stored
  std::vector<double> values_;       ///< the stored tiles' samples, one tile after another
};

enum class WallContact : std::uint8_t {
  None,     ///< inside the cavity: untouched
  PutBack,  ///< crossed the surface by less than dx: moved back to r0 inside, normal velocity removed
  Leak,     ///< beyond dx outside, or outside the box: to be removed
};

struct WallGuardGeometry {
  int dimension = 2;
  Real dx = 1e-3;
  Real put_back = 0.25e-3;  ///< m inside the surface (the Lennard-Jones r0)
  int periodic_axis = -1;   ///< not tested against the box (positions wrap)
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< the box particles must stay in
  Real cell_size = 1e-3;    ///< of the deep-inside lookup
};

class WallGuard {
 public:
  /// Without a distance image only the box is checked.
  WallGuard(const WallGuardGeometry& geometry, std::optional<DistanceImage> distance);

  /// Trilinear (bilinear in 2D) sample of the signed distance at p; +inf without an image,
  /// -inf outside the image.
  double signed_distance(const Vec3& p) const;
  /// Tests one particle after its drift; a put-back moves x and removes the velocity into the wall,
  /// and sets `depth` (if given) to how far x had crossed the surface.
  WallContact check(Vec3& x, Vec3& v_half, Vec3& v, double* depth = nullptr) const;
  bool has_distance() const { return distance_.has_value(); }
  size_t memory_bytes() const;

 private:
  WallGuardGeometry geometry_;
  std::optional<TiledDistance> distance_;
  /// Per lookup cell: every point of the cell lies inside the cavity with a margin, so a
  /// particle there needs no distance sample. Empty: sample everywhere.
  CellGrid cells_;
  std::vector<std::uint8_t> deep_inside_;
};

}  // namespace ladle
