// SPDX-License-Identifier: MIT
#include "ladle/analysis/particle_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ladle/core/error.hpp"

namespace ladle::analysis {

Raster render_particles(const CavityMask& mask, const PointCloud& snapshot, const ParticlePictureOptions& o) {
  const std::string file = "snapshot";
  const auto& kind = snapshot.require("kind", 1, file).values;
  const PointField& field = o.field == ParticleField::Speed ? snapshot.require("velocity", 3, file)
                                                            : snapshot.require("pressure", 1, file);
  auto value = [&](size_t i) {
    if (o.field == ParticleField::Pressure) return field.values[i];
    const double* v = &field.values[3 * i];
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  // 3D: the slab around the mid-plane of the mask.
  const bool three_d = mask.dimension == 3;
  const double z_mid = mask.origin.z() + 0.5 * mask.spacing * mask.cells[2];
  const double dx = 2.0 * mask.spacing;  // the mask is at dx/2
  auto in_view = [&](size_t i) { return kind[i] == 0 && (!three_d || std::abs(snapshot.points[i].z() - z_mid) < dx); };
  double lo = o.low, hi = o.high;
  if (!(hi > lo)) {
    lo = 1e300;
    hi = -1e300;
    for (size_t i = 0; i < snapshot.points.size(); ++i)
      if (in_view(i)) {
        lo = std::min(lo, value(i));
        hi = std::max(hi, value(i));
      }
    if (!(hi > lo)) { lo = 0; hi = 1; }
  }
  const int nx = mask.cells[0], ny = mask.cells[1];
  const double scale = double(o.max_side) / std::max(nx, ny);  // pixels per mask cell
  const int w = std::max(1, int(nx * scale)), h = std::max(1, int(ny * scale));
  const int bar_h = 40;
  Raster img(w, h + bar_h, Rgb{255, 255, 255});
  const int k_mid = three_d ? mask.cells[2] / 2 : 0;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const int i = std::min(nx - 1, int(px / scale)), j = std::min(ny - 1, int((h - 1 - py) / scale));
      if (!mask.inside[size_t(mask.index(i, j, k_mid))]) img.set(px, py, Rgb{150, 150, 150});
    }
  // A particle is a disc of diameter dx.
  const int radius = std::max(1, int(std::lround(0.5 * dx / mask.spacing * scale * 0.5)));
  for (size_t i = 0; i < snapshot.points.size(); ++i) {
    if (!in_view(i)) continue;
    const double t = std::clamp((value(i) - lo) / (hi - lo), 0.0, 1.0);
    const Rgb c = colour_map(t);
    const int cx = int((snapshot.points[i].x() - mask.origin.x()) / mask.spacing * scale);
    const int cy = h - 1 - int((snapshot.points[i].y() - mask.origin.y()) / mask.spacing * scale);
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dxp = -radius; dxp <= radius; ++dxp)
        if (dxp * dxp + dy * dy <= radius * radius) {
          const int x = cx + dxp, y = cy + dy;
          if (x >= 0 && x < w && y >= 0 && y < h) img.set(x, y, c);
        }
  }
  char low[64], high[64];
  const char* unit = o.field == ParticleField::Speed ? "M/S" : "PA";
  std::snprintf(low, sizeof low, "%.3g %s", lo, unit);
  std::snprintf(high, sizeof high, "%.3g %s", hi, unit);
  Raster bar = colour_bar(std::min(w, 320), low, high);
  img.blit(bar, 4, h + 2);
  if (!o.title.empty() && bar.height() + 14 <= bar_h) img.text(4, h + 2 + bar.height() + 2, o.title, Rgb{0, 0, 0}, 2);
  else if (!o.title.empty()) img.text(std::min(w, 320) + 12, h + 8, o.title, Rgb{0, 0, 0}, 2);
  return img;
}

}  // namespace ladle::analysis
