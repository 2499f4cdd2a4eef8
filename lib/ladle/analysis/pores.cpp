// SPDX-License-Identifier: MIT
#include "ladle/analysis/pores.hpp"

#include <cmath>
#include <numbers>


namespace ladle::analysis {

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

AirRegions find_air_regions(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                            const std::vector<Box>& vents, Real dx) {
  AirRegions out;
  const std::vector<std::uint8_t> dry = dry_cells(mask, wet);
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
    for (const auto& b : vents)
      if (near_box(x, b, tol, mask.dimension)) {
        vented[size_t(l)] = 1;
        break;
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
