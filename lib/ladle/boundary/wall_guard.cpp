// SPDX-License-Identifier: MIT
#include "ladle/boundary/wall_guard.hpp"

#include <algorithm>
#include <cmath>

namespace ladle {

WallGuard::WallGuard(const WallGuardGeometry& geometry, std::optional<DistanceImage> distance)
    : geometry_(geometry), distance_(std::move(distance)) {
  if (!distance_) return;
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
  const DistanceImage& g = *distance_;
  const int dimension = geometry_.dimension;
  double f[3];
  int i0[3];
  for (int a = 0; a < 3; ++a) {
    if (a >= dimension || g.cells[static_cast<size_t>(a)] == 1) {
      i0[a] = 0;
      f[a] = 0;
      continue;
    }
    double s = (p[a] - g.origin[a]) / g.spacing - 0.5;
    int n = g.cells[static_cast<size_t>(a)];
    if (s < 0 || s > n - 1) return -1e300;  // outside the image: outside the mold's box
    i0[a] = std::min(int(std::floor(s)), n - 2);
    f[a] = s - i0[a];
  }
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    if ((dj && g.cells[1] == 1) || (dk && g.cells[2] == 1)) continue;
    double w = (di ? f[0] : 1 - f[0]) * (g.cells[1] == 1 ? 1.0 : (dj ? f[1] : 1 - f[1])) *
               (g.cells[2] == 1 ? 1.0 : (dk ? f[2] : 1 - f[2]));
    sum += w * g.values[static_cast<size_t>(g.index(i0[0] + di, i0[1] + dj, i0[2] + dk))];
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
  return (distance_ ? distance_->values.capacity() * sizeof(double) : 0) + cells_.memory_bytes() +
         deep_inside_.capacity();
}

}  // namespace ladle
