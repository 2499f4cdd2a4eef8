// SPDX-License-Identifier: MIT
#include "ladle/analysis/particle_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ladle/core/error.hpp"

namespace ladle::analysis {

namespace {

/// One view: the picture plane's axes (a, b) and, in 3D, the depth axis c looked along (the
/// particles nearest the eye are drawn last, farther ones darker).
struct View {
  int a = 0, b = 1, c = 2;
  bool eye_at_high_c = true;  ///< looking from +c towards -c (top view) or from -c (side view)
  std::string label;
};

Raster render_view(const CavityMask& mask, const PointCloud& snapshot, const std::vector<size_t>& fluid,
                   const std::vector<double>& value, double lo, double hi, const View& v, int max_side) {
  const bool three_d = mask.dimension == 3;
  const int na = mask.cells[size_t(v.a)], nb = mask.cells[size_t(v.b)], nc = three_d ? mask.cells[size_t(v.c)] : 1;
  const double scale = double(max_side) / std::max(na, nb);  // pixels per mask cell
  const int w = std::max(1, int(na * scale)), h = std::max(1, int(nb * scale));
  Raster img(w, h, Rgb{255, 255, 255});
  // The mold grey, the cavity white: in 3D its silhouette along the depth axis.
  std::vector<std::uint8_t> cavity(size_t(na) * size_t(nb), 0);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      for (int k = 0; k < nc && !cavity[size_t(j) * na + i]; ++k) {
        std::array<int, 3> ijk{};
        ijk[size_t(v.a)] = i;
        ijk[size_t(v.b)] = j;
        ijk[size_t(v.c)] = k;
        if (mask.inside[size_t(mask.index(ijk[0], ijk[1], ijk[2]))]) cavity[size_t(j) * na + i] = 1;
      }
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const int i = std::min(na - 1, int(px / scale)), j = std::min(nb - 1, int((h - 1 - py) / scale));
      if (!cavity[size_t(j) * na + i]) img.set(px, py, Rgb{150, 150, 150});
    }
  // Far particles first; depth in [0, 1], 0 nearest the eye.
  const double c0 = mask.origin[v.c], c_extent = std::max(mask.spacing * nc, 1e-300);
  auto depth = [&](size_t i) {
    if (!three_d) return 0.0;
    const double t = (snapshot.points[i][v.c] - c0) / c_extent;
    return std::clamp(v.eye_at_high_c ? 1.0 - t : t, 0.0, 1.0);
  };
  std::vector<size_t> order(fluid.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (three_d) std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return depth(fluid[x]) > depth(fluid[y]); });
  // A particle is a disc of diameter dx/2 (the mask is at dx/2): neighbours stay apart.
  const int radius = std::max(1, int(std::lround(0.5 * scale)));
  for (size_t k : order) {
    const size_t i = fluid[k];
    const double t = std::clamp((value[k] - lo) / (hi - lo), 0.0, 1.0);
    Rgb c = colour_map(t);
    if (three_d) {
      const double shade = 1.0 - 0.45 * depth(i);
      c = Rgb{std::uint8_t(c.r * shade), std::uint8_t(c.g * shade), std::uint8_t(c.b * shade)};
    }
    const int cx = int((snapshot.points[i][v.a] - mask.origin[v.a]) / mask.spacing * scale);
    const int cy = h - 1 - int((snapshot.points[i][v.b] - mask.origin[v.b]) / mask.spacing * scale);
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dxp = -radius; dxp <= radius; ++dxp)
        if (dxp * dxp + dy * dy <= radius * radius) {
          const int x = cx + dxp, y = cy + dy;
          if (x >= 0 && x < w && y >= 0 && y < h) img.set(x, y, c);
        }
  }
  if (!v.label.empty()) img.text(4, 4, v.label, Rgb{0, 0, 0}, 2);
  return img;
}

}  // namespace

ParticleValues particle_values(const PointCloud& snapshot, const ParticlePictureOptions& o) {
  const std::string file = "snapshot";
  const auto& kind = snapshot.require("kind", 1, file).values;
  const PointField& field = o.field == ParticleField::Speed      ? snapshot.require("velocity", 3, file)
                            : o.field == ParticleField::Pressure ? snapshot.require("pressure", 1, file)
                                                                 : snapshot.require("temperature", 1, file);
  ParticleValues out;
  for (size_t i = 0; i < snapshot.points.size(); ++i) {
    if (kind[i] != 0) continue;
    out.fluid.push_back(i);
    if (o.field == ParticleField::Pressure) {
      out.value.push_back(field.values[i]);
    } else if (o.field == ParticleField::Temperature) {
      out.value.push_back(field.values[i] - 273.15);  // K in the snapshot
    } else {
      const double* v = &field.values[3 * i];
      out.value.push_back(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
  }
  double lo = o.low, hi = o.high;
  if (!(hi > lo)) {
    // The 0.5 and 99.5 percentiles, not min and max: a handful of particles at an impact
    // (or at the tension floor) would otherwise take the whole scale and hide the hydrostatic
    // gradient. Particles beyond take the end colours.
    lo = 0.0;
    hi = 1.0;
    if (!out.value.empty()) {
      std::vector<double> sorted = out.value;
      const size_t n = sorted.size();
      const size_t ilo = static_cast<size_t>(std::floor(0.005 * double(n - 1)));
      const size_t ihi = static_cast<size_t>(std::ceil(0.995 * double(n - 1)));
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(ilo), sorted.end());
      lo = sorted[ilo];
      std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(ihi), sorted.end());
      hi = sorted[ihi];
    }
    if (!(hi > lo)) { lo = 0; hi = 1; }
  }
  out.low = lo;
  out.high = hi;
  return out;
}

Raster render_particles(const CavityMask& mask, const PointCloud& snapshot, const ParticlePictureOptions& o) {
  const ParticleValues pv = particle_values(snapshot, o);
  const std::vector<size_t>& fluid = pv.fluid;
  const std::vector<double>& value = pv.value;
  const double lo = pv.low, hi = pv.high;
  // 2D: the plane. 3D: the whole fill seen from above (x-y) and from the front (x-z), side by side.
  std::vector<Raster> views;
  if (mask.dimension == 2) {
    views.push_back(render_view(mask, snapshot, fluid, value, lo, hi, View{0, 1, 2, true, ""}, o.max_side));
  } else {
    const int side = o.max_side / 2;
    views.push_back(render_view(mask, snapshot, fluid, value, lo, hi, View{0, 1, 2, true, "TOP"}, side));
    views.push_back(render_view(mask, snapshot, fluid, value, lo, hi, View{0, 2, 1, false, "FRONT"}, side));
  }
  const int gap = 8, bar_h = 40;
  int w = 0, h = 0;
  for (const auto& v : views) {
    w += v.width() + (w > 0 ? gap : 0);
    h = std::max(h, v.height());
  }
  Raster img(w, h + bar_h, Rgb{255, 255, 255});
  int x = 0;
  for (const auto& v : views) {
    img.blit(v, x, 0);
    x += v.width() + gap;
  }
  char low[64], high[64];
  const char* unit = o.field == ParticleField::Speed ? "M/S" : o.field == ParticleField::Pressure ? "PA" : "C";
  std::snprintf(low, sizeof low, "%.3g %s", lo, unit);
  std::snprintf(high, sizeof high, "%.3g %s", hi, unit);
  Raster bar = colour_bar(std::min(w, 320), low, high);
  img.blit(bar, 4, h + 2);
  if (!o.title.empty() && bar.height() + 14 <= bar_h) img.text(4, h + 2 + bar.height() + 2, o.title, Rgb{0, 0, 0}, 2);
  else if (!o.title.empty()) img.text(std::min(w, 320) + 12, h + 8, o.title, Rgb{0, 0, 0}, 2);
  return img;
}

}  // namespace ladle::analysis
