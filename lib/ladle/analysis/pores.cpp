// SPDX-License-Identifier: MIT
#include "ladle/analysis/pores.hpp"

#include <cmath>
#include <numbers>

#include "ladle/io/case_config.hpp"

namespace ladle::analysis {

std::vector<Box> vent_boxes_in_run(const CaseConfig& config) {
  std::vector<Box> out;
  for (const auto& v : config.vents) {
    Vec3 a = config.to_run(v.min), b = config.to_run(v.max);
    Box box{a.cwiseMin(b), a.cwiseMax(b)};
    if (config.dimension == 2) {
      box.min.z() = -1.0;
      box.max.z() = 1.0;
    }
    out.push_back(box);
  }
  return out;
}

const char* air_kind_name(AirKind k) {
  switch (k) {
    case AirKind::Pore: return "pore";
    case AirKind::Vented: return "vented";
    case AirKind::BelowResolution: return "below_resolution";
  }
  return "?";
}

int AirRegions::count(AirKind k) const {
  int n = 0;
  for (const auto& r : regions) n += r.kind == k ? 1 : 0;
  return n;
}

Real AirRegions::volume(AirKind k) const {
  Real v = 0;
  for (const auto& r : regions)
    if (r.kind == k) v += r.volume;
  return v;
}

std::vector<int> label_components(const CavityMask& mask, const std::vector<std::uint8_t>& select, int* count) {
  const Index n = mask.n_cells();
  std::vector<int> label(size_t(n), -1);
  std::vector<Index> stack;
  int next = 0;
  const int nx = mask.cells[0], ny = mask.cells[1], nz = mask.cells[2];
  for (Index seed = 0; seed < n; ++seed) {
    if (!select[size_t(seed)] || label[size_t(seed)] >= 0) continue;
    const int id = next++;
    label[size_t(seed)] = id;
    stack.push_back(seed);
    while (!stack.empty()) {
      const Index c = stack.back();
      stack.pop_back();
      auto [i, j, k] = mask.ijk(c);
      auto visit = [&](int a, int b, int e) {
        if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz) return;
        const Index m = mask.index(a, b, e);
        if (select[size_t(m)] && label[size_t(m)] < 0) {
          label[size_t(m)] = id;
          stack.push_back(m);
        }
      };
      visit(i - 1, j, k), visit(i + 1, j, k), visit(i, j - 1, k), visit(i, j + 1, k);
      if (nz > 1) visit(i, j, k - 1), visit(i, j, k + 1);
    }
  }
  if (count) *count = next;
  return label;
}

std::vector<Region> measure_regions(const CavityMask& mask, const std::vector<int>& label, int count) {
  std::vector<Region> r(static_cast<size_t>(count));
  const Real half = 0.5 * mask.spacing;
  for (auto& g : r) {
    g.bbox_min = Vec3::Constant(1e300);
    g.bbox_max = Vec3::Constant(-1e300);
  }
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const int l = label[size_t(c)];
    if (l < 0) continue;
    Region& g = r[size_t(l)];
    const Vec3 x = mask.centre(c);
    ++g.cells;
    g.centroid += x;
    g.bbox_min = g.bbox_min.cwiseMin(x - Vec3::Constant(half));
    g.bbox_max = g.bbox_max.cwiseMax(x + Vec3::Constant(half));
  }
  for (auto& g : r) {
    if (g.cells > 0) g.centroid /= Real(g.cells);
    g.volume = Real(g.cells) * mask.cell_volume();
    if (mask.dimension == 2) g.bbox_min.z() = g.bbox_max.z() = 0.0;
  }
  return r;
}

AirRegions find_air_regions(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                            const std::vector<Box>& vents, Real dx) {
  AirRegions out;
  std::vector<std::uint8_t> dry(wet.size());
  for (size_t c = 0; c < wet.size(); ++c) dry[c] = mask.inside[c] && !wet[c];
  int count = 0;
  out.label = label_components(mask, dry, &count);
  auto regions = measure_regions(mask, out.label, count);
  // Vented: some cell of the component lies within half a cell of a vent box (so a vent box
  // drawn in the mold just beyond the cavity wall still catches the air against that wall).
  std::vector<std::uint8_t> vented(size_t(count), 0);
  const Real tol = mask.spacing;  // cell half-width + half a cell of tolerance
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const int l = out.label[size_t(c)];
    if (l < 0 || vented[size_t(l)]) continue;
    const Vec3 x = mask.centre(c);
    for (const auto& b : vents) {
      bool in = true;
      for (int a = 0; a < mask.dimension; ++a)
        if (x[a] + tol < b.min[a] || x[a] - tol > b.max[a]) in = false;
      if (in) {
        vented[size_t(l)] = 1;
        break;
      }
    }
  }
  out.resolution_volume = std::pow(2.0 * dx, mask.dimension);
  out.min_pore_cells = Index(std::ceil(out.resolution_volume / mask.cell_volume() - 1e-9));
  for (int l = 0; l < count; ++l) {
    AirRegion a;
    static_cast<Region&>(a) = regions[size_t(l)];
    a.kind = vented[size_t(l)] ? AirKind::Vented
             : a.cells < out.min_pore_cells ? AirKind::BelowResolution
                                            : AirKind::Pore;
    out.regions.push_back(a);
  }
  return out;
}

Real equivalent_diameter(Real volume, int dimension) {
  if (dimension == 2) return std::sqrt(4.0 * volume / std::numbers::pi);
  return std::cbrt(6.0 * volume / std::numbers::pi);
}

}  // namespace ladle::analysis
