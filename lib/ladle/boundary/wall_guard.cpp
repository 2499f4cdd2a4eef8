// SPDX-License-Identifier: MIT
#include "ladle/boundary/wall_guard.hpp"

#include <algorithm>
#include <cmath>

namespace ladle {

TiledDistance::TiledDistance(const DistanceImage& image, double band)
    : origin_(image.origin), spacing_(image.spacing), cells_(image.cells) {
  tile_z_ = cells_[2] == 1 ? 1 : kTile;
  tile_cells_ = kTile * kTile * tile_z_;
  const std::array<int, 3> size = {kTile, kTile, tile_z_};
  for (int a = 0; a < 3; ++a) tiles_[size_t(a)] = (cells_[size_t(a)] + size[size_t(a)] - 1) / size[size_t(a)];
  const size_t n_tiles = size_t(tiles_[0]) * size_t(tiles_[1]) * size_t(tiles_[2]);
  slot_.assign(n_tiles, -1);
  bound_.assign(n_tiles, 0.0);
  // Visits the image's cells of tile (ti, tj, tk) with their place in the tile.
  auto for_each_cell = [&](int ti, int tj, int tk, auto&& f) {
    for (int k = tk * tile_z_; k < std::min((tk + 1) * tile_z_, cells_[2]); ++k)
      for (int j = tj * kTile; j < std::min((tj + 1) * kTile, cells_[1]); ++j)
        for (int i = ti * kTile; i < std::min((ti + 1) * kTile, cells_[0]); ++i)
          f(image.values[size_t(image.index(i, j, k))], ((k - tk * tile_z_) * kTile + (j - tj * kTile)) * kTile + (i - ti * kTile));
  };
  std::int32_t stored = 0;
  size_t t = 0;
  for (int tk = 0; tk < tiles_[2]; ++tk)
    for (int tj = 0; tj < tiles_[1]; ++tj)
      for (int ti = 0; ti < tiles_[0]; ++ti, ++t) {
        double nearest = 0.0;
        bool near_surface = false, first = true;
        for_each_cell(ti, tj, tk, [&](double v, int) {
          near_surface = near_surface || std::abs(v) < band;
          if (first || std::abs(v) < std::abs(nearest)) nearest = v;
          first = false;
        });
        if (near_surface) slot_[t] = stored++;
        else bound_[t] = nearest;
      }
  // A second pass copies the stored tiles into storage of their exact size: growing it tile by
  // tile would, at start-up, hold up to twice that beside the whole image.
  values_.assign(size_t(stored) * size_t(tile_cells_), 0.0);
  t = 0;
  for (int tk = 0; tk < tiles_[2]; ++tk)
    for (int tj = 0; tj < tiles_[1]; ++tj)
      for (int ti = 0; ti < tiles_[0]; ++ti, ++t)
        if (slot_[t] >= 0)
          for_each_cell(ti, tj, tk, [&](double v, int local) {
            values_[size_t(slot_[t]) * size_t(tile_cells_) + size_t(local)] = v;
          });
}

size_t TiledDistance::memory_bytes() const {
  return slot_.capacity() * sizeof(std::int32_t) + (bound_.capacity() + values_.capacity()) * sizeof(double);
}

WallGuard::WallGuard(const WallGuardGeometry& geometry, std::optional<DistanceImage> distance)
    : geometry_(geometry) {
  if (!distance) return;
  distance_.emplace(*distance, 3.0 * geometry_.dx);  // 3 dx: above the 2.2 dx of wall_guard.hpp
  distance.reset();
  const int d = geometry_.dimension;
  // A (bi/tri)linear sample of a distance image changes by at most sqrt(d) per unit length,
  // so a cell whose centre lies deeper than sqrt(d) half-diagonals (plus dx to spare) is
  // inside everywhere. Most of the fluid is in such cells: the test then costs a lookup, not
  // a distance sample (8 % of a 2D dam break's step before).
  cells_.configure(geometry_.lo, geometry_.hi, geometry_.cell_size, d, geometry_.periodic_axis, 2);
  deep_inside_.assign(size_t(cells_.n_cells()), 0);
  for (int c = 0; c < cells_.n_cells(); ++c) {
    Vec3 lower, upper;
    cells_.cell_box(c, lower, upper);
    if (d == 2) lower.z() = upper.z() = 0.5 * (lower.z() + upper.z());
    const double half_diagonal = 0.5 * (upper - lower).norm();
    const double depth = signed_distance(0.5 * (lower + upper));
    deep_inside_[size_t(c)] = depth > std::sqrt(double(d)) * half_diagonal + geometry_.dx;
  }
}

double WallGuard::signed_distance(const Vec3& p) const {
  if (!distance_) return 1e300;
  const TiledDistance& g = *distance_;
  const std::array<int, 3>& cells = g.cells();
  const int dimension = geometry_.dimension;
  double f[3];
  int i0[3];
  for (int a = 0; a < 3; ++a) {
    if (a >= dimension || cells[static_cast<size_t>(a)] == 1) {
      i0[a] = 0;
      f[a] = 0;
      continue;
    }
    double s = (p[a] - g.origin()[a]) / g.spacing() - 0.5;
    int n = cells[static_cast<size_t>(a)];
    if (s < 0 || s > n - 1) return -1e300;  // outside the image: outside the mold's box
    i0[a] = std::min(int(std::floor(s)), n - 2);
    f[a] = s - i0[a];
  }
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    if ((dj && cells[1] == 1) || (dk && cells[2] == 1)) continue;
    double w = (di ? f[0] : 1 - f[0]) * (cells[1] == 1 ? 1.0 : (dj ? f[1] : 1 - f[1])) *
               (cells[2] == 1 ? 1.0 : (dk ? f[2] : 1 - f[2]));
    sum += w * g.at(i0[0] + di, i0[1] + dj, i0[2] + dk);
  }
  return sum;
}

WallContact WallGuard::check(Vec3& x, Vec3& v_half, Vec3& v, double* depth) const {
  const WallGuardGeometry& g = geometry_;
  for (int a = 0; a < g.dimension; ++a)
    if (a != g.periodic_axis && (x[a] < g.lo[a] || x[a] > g.hi[a])) return WallContact::Leak;
  if (!deep_inside_.empty() && deep_inside_[size_t(cells_.cell_of(x))]) return WallContact::None;
  const double dist = signed_distance(x);
  if (dist < -g.dx) return WallContact::Leak;
  if (dist >= 0.0) return WallContact::None;
  const double probe = 0.25 * g.dx;  // the distance image is at dx/2: central differences over it
  Vec3 grad = Vec3::Zero();
  for (int a = 0; a < g.dimension; ++a) {
    Vec3 e = Vec3::Zero();
    e[a] = probe;
    grad[a] = signed_distance(x + e) - signed_distance(x - e);
  }
  if (!(grad.norm() > 0) || !std::isfinite(grad.norm())) return WallContact::None;  // no direction: the wall forces act
  const Vec3 normal = grad.normalized();
  if (depth) *depth = -dist;
  x += (g.put_back - dist) * normal;
  const double vn = v_half.dot(normal);
  if (vn < 0) v_half -= vn * normal;
  const double vn_now = v.dot(normal);
  if (vn_now < 0) v -= vn_now * normal;
  return WallContact::PutBack;
}

size_t WallGuard::memory_bytes() const {
  return (distance_ ? distance_->memory_bytes() : 0) + cells_.memory_bytes() +
         deep_inside_.capacity();
}

}  // namespace ladle
