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
  return find_air_regions_with_open_cells(mask, wet, open_cells(mask, vents), dx);
}

AirRegions find_air_regions_with_open_cells(const CavityMask& mask, const std::vector<std::uint8_t>& wet,
                                            const std::vector<std::uint8_t>& open, Real dx) {
  AirRegions out;
  // The solver's split (voids/regions.hpp): a film or neck of dry cells thinner than about 2 dx,
  // which is a liquid film the colour reads as broken, joins no regions.
  const DryLabels dry = label_dry_regions(mask, dry_cells(mask, wet), film_cells(dx, mask.spacing));
  out.label = dry.label;
  auto regions = measure_regions(mask, out.label, dry.count);
  // Vented, as the solver has it: a core cell among open_cells (the grid's open border, or
  // reaching a vent box). Below resolution: fewer core cells than a (2 dx)^d block.
  std::vector<std::uint8_t> vented(size_t(dry.count), 0);
  std::vector<Index> core_cells(size_t(dry.count), 0);
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const int l = out.label[size_t(c)];
    if (l < 0 || !dry.core[size_t(c)]) continue;
    ++core_cells[size_t(l)];
    vented[size_t(l)] |= open[size_t(c)];
  }
  out.resolution_volume = std::pow(2.0 * dx, mask.dimension);
  out.min_pore_cells = Index(std::ceil(out.resolution_volume / mask.cell_volume() - 1e-9));
  for (int l = 0; l < dry.count; ++l) {
    AirRegion a;
    static_cast<Region&>(a) = regions[size_t(l)];
    a.kind = vented[size_t(l)]                              ? AirKind::Vented
             : core_cells[size_t(l)] < out.min_pore_cells ? AirKind::BelowResolution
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
