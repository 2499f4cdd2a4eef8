// SPDX-License-Identifier: MIT
/// The 2D implementation of SurfaceQuery: the slice's closed outlines in run coordinates.
/// Inside by crossing number (a ray towards +x, half-open rule on y), closest point over the
/// segments of a uniform bucket grid, searched in growing rings around the query.
#include <algorithm>
#include <cmath>
#include <limits>

#include "ladle/geometry/mold_surface.hpp"

namespace ladle::geometry {
namespace {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  Real len2 = ab.squaredNorm();
  Real t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

class PolylineQuery final : public SurfaceQuery {
 public:
  PolylineQuery(const std::vector<std::vector<Vec3>>& outlines, Real cell) : cell_(cell) {
    for (const auto& o : outlines)
      for (size_t k = 0; k < o.size(); ++k) segments_.push_back({o[k], o[(k + 1) % o.size()]});
    lo_ = Vec3::Constant(std::numeric_limits<Real>::max());
    Vec3 hi = -lo_;
    for (const auto& [a, b] : segments_) {
      lo_ = lo_.cwiseMin(a).cwiseMin(b);
      hi = hi.cwiseMax(a).cwiseMax(b);
    }
    nx_ = std::max(1, int(std::ceil((hi.x() - lo_.x()) / cell_)) + 1);
    ny_ = std::max(1, int(std::ceil((hi.y() - lo_.y()) / cell_)) + 1);
    buckets_.resize(size_t(nx_) * ny_);
    rows_.resize(size_t(ny_));
    for (size_t s = 0; s < segments_.size(); ++s) {
      const auto& [a, b] = segments_[s];
      int i0 = cx(std::min(a.x(), b.x())), i1 = cx(std::max(a.x(), b.x()));
      int j0 = cy(std::min(a.y(), b.y())), j1 = cy(std::max(a.y(), b.y()));
      for (int j = j0; j <= j1; ++j) {
        rows_[j].push_back(int(s));
        for (int i = i0; i <= i1; ++i) buckets_[size_t(j) * nx_ + i].push_back(int(s));
      }
    }
  }

  bool inside(const Vec3& p) const override {
    if (p.y() < lo_.y() - cell_ || p.y() > lo_.y() + ny_ * cell_) return false;
    bool in = false;
    for (int s : rows_[cy(p.y())]) {
      const auto& [a, b] = segments_[s];
      if ((a.y() > p.y()) != (b.y() > p.y())) {
        Real x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (x > p.x()) in = !in;
      }
    }
    return in;
  }

  Vec3 closest_point(const Vec3& p) const override {
    int ci = int(std::floor((p.x() - lo_.x()) / cell_)), cj = int(std::floor((p.y() - lo_.y()) / cell_));
    Real best = std::numeric_limits<Real>::max();
    Vec3 best_point = p;
    int max_ring = std::max({nx_, ny_, std::abs(ci) + nx_, std::abs(cj) + ny_});
    auto search = [&](int i, int j) {
      if (i < 0 || i >= nx_) return;
      for (int s : buckets_[size_t(j) * nx_ + i]) {
        Vec3 c = closest_on_segment(p, segments_[s].first, segments_[s].second);
        Real d = (c - p).squaredNorm();
        if (d < best) {
          best = d;
          best_point = c;
        }
      }
    };
    for (int r = 0; r <= max_ring; ++r) {
      // The ring's border only, row by row and along each row in turn: its top and bottom rows
      // whole, the rows between at their two ends. (Walking the whole square and skipping its
      // inside cost r^2 a ring: 60 s for the fluidity channel's cavity mask, far from its walls.)
      for (int j = cj - r; j <= cj + r; ++j) {
        if (j < 0 || j >= ny_) continue;
        if (std::abs(j - cj) == r) {
          for (int i = ci - r; i <= ci + r; ++i) search(i, j);
        } else {
          search(ci - r, j);
          if (r > 0) search(ci + r, j);
        }
      }
      // Every cell not yet searched lies at least r cells away from the query's cell.
      if (best < std::numeric_limits<Real>::max() && std::sqrt(best) <= r * cell_) break;
    }
    return best_point;
  }

 private:
  int cx(Real x) const { return std::clamp(int(std::floor((x - lo_.x()) / cell_)), 0, nx_ - 1); }
  int cy(Real y) const { return std::clamp(int(std::floor((y - lo_.y()) / cell_)), 0, ny_ - 1); }

  Real cell_;
  Vec3 lo_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::pair<Vec3, Vec3>> segments_;
  std::vector<std::vector<int>> buckets_;
  std::vector<std::vector<int>> rows_;  // segments by y band, for the crossing number
};

}  // namespace

std::unique_ptr<SurfaceQuery> make_polyline_query(const std::vector<std::vector<Vec3>>& outlines, Real cell) {
  return std::make_unique<PolylineQuery>(outlines, cell);
}

}  // namespace ladle::geometry
