// SPDX-License-Identifier: MIT
#include "ladle/air/air_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <omp.h>

#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/voids/regions.hpp"

namespace ladle {

namespace {

/// The faces that cell c = (i, j, k) shares with mold cells (a face on the grid's edge is open,
/// not mold).
int mold_faces(const CavityMask& m, Index c, int i, int j, int k) {
  const Index sy = m.cells[0], sz = Index(m.cells[0]) * m.cells[1];
  auto mold = [&](bool in_grid, Index n) { return in_grid && !m.inside[size_t(n)] ? 1 : 0; };
  int faces = mold(i > 0, c - 1) + mold(i + 1 < m.cells[0], c + 1) + mold(j > 0, c - sy) +
              mold(j + 1 < m.cells[1], c + sy);
  if (m.dimension == 3) faces += mold(k > 0, c - sz) + mold(k + 1 < m.cells[2], c + sz);
  return faces;
}

/// The bit of AirModel::grid_edge_ that says cell c has no neighbour along axis a in direction s.
constexpr std::uint8_t edge_bit(int a, int s) { return std::uint8_t(1u << (2 * a + (s > 0 ? 1 : 0))); }

}  // namespace

AirModel::AirModel(const AirSettings& settings, CavityMask mask, Real dx, Real h, Real liquid_stiffness,
                   Real liquid_tension)
    : settings_(settings), mask_(std::move(mask)), dx_(dx), h_(h), stiffness_(liquid_stiffness),
      tension_(liquid_tension) {
  reference_ = reference_colour(mask_, h_);
  const Index n = mask_.n_cells();
  // A vent with an area is an orifice: the air it touches stays a bubble, Eq. (A5); the others
  // are open.
  std::vector<Box> open_vents;
  for (size_t v = 0; v < settings_.vents.size(); ++v)
    if (orifice_area(v) <= 0) open_vents.push_back(settings_.vents[v]);
  open_cell_ = open_cells(mask_, open_vents);
  for (Index c = 0; c < n; ++c)
    for (size_t v = 0; v < settings_.vents.size(); ++v)
      if (mask_.inside[size_t(c)] && orifice_area(v) > 0 && near_vent(mask_, c, settings_.vents[v]))
        orifice_cells_.push_back({c, int(v)});
  grid_edge_.assign(size_t(n), 0);
  for (Index c = 0; c < n; ++c) {
    const auto ijk = mask_.ijk(c);
    for (int a = 0; a < mask_.dimension; ++a)
      grid_edge_[size_t(c)] |= std::uint8_t((ijk[a] == 0 ? edge_bit(a, -1) : 0) | (ijk[a] == mask_.cells[a] - 1 ? edge_bit(a, 1) : 0));
  }
  // The cavity cells with a mold cell beside them: the only ones from which a spread into the
  // mold starts.
  for (Index c = 0; c < n; ++c) {
    if (!mask_.inside[size_t(c)]) continue;
    auto [i, j, k] = mask_.ijk(c);
    if (mold_faces(mask_, c, i, j, k) > 0) wall_cells_.push_back(c);
  }
  // Regions below (2 dx)^d are below resolution, as in ladle-post. A bubble carries a pressure
  // once it holds a kernel support (a disc or ball of radius 2h): the colour smears the surface
  // over 2h on either side, so a smaller bubble has no dry core and its measured volume swings
  // with every particle that passes it.
  min_bubble_cells_ = Index(std::ceil(std::pow(2.0 * dx_, mask_.dimension) / mask_.cell_volume() - 1e-9));
  film_cells_ = film_cells(dx_, mask_.spacing);
  const Real support = 2.0 * h_;
  resolution_volume_ = mask_.dimension == 2 ? std::numbers::pi * support * support
                                            : 4.0 / 3.0 * std::numbers::pi * support * support * support;
  tracker_ = BubbleTracker(settings_.atmospheric_pressure, settings_.atmospheric_density(), settings_.kappa,
                           mask_.cell_volume());
  // W and grad W(x - x_c) at the offsets of the cells within 2h: x - x_c = -offset * spacing.
  const CubicSpline kernel(h_, mask_.dimension);
  reach_ = int(std::ceil(2.0 * h_ / mask_.spacing));
  inverse_spacing_ = 1.0 / mask_.spacing;
  const int kr = mask_.dimension == 3 ? reach_ : 0;
  for (int dk = -kr; dk <= kr; ++dk)
    for (int dj = -reach_; dj <= reach_; ++dj)
      for (int di = -reach_; di <= reach_; ++di) {
        const Vec3 r = -mask_.spacing * Vec3(di, dj, dk);
        if (r.norm() < 2.0 * h_) stencil_.push_back({di, dj, dk, kernel.w(r.norm()), kernel.grad_factor(r.norm()) * r});
      }
}

DryRegions AirModel::classify(const std::vector<std::uint8_t>& dry) const {
  DryRegions out;
  int count = 0;
  out.label = label_components(mask_, dry, &count);
  const size_t nr = size_t(count);
  out.cells.assign(nr, 0);
  out.centroid.assign(nr, Vec3::Zero());
  out.wall_faces.assign(nr, 0);
  std::vector<std::uint8_t> open(nr, 0);
  const int nx = mask_.cells[0], ny = mask_.cells[1], nz = mask_.cells[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Index c = mask_.index(i, j, k);
        const int l = out.label[size_t(c)];
        if (l < 0) continue;
        ++out.cells[size_t(l)];
        out.centroid[size_t(l)] += mask_.centre(i, j, k);
        open[size_t(l)] |= open_cell_[size_t(c)];
        out.wall_faces[size_t(l)] += mold_faces(mask_, c, i, j, k);
      }
  // The orifice vents each region touches, each counted once.
  if (!orifice_cells_.empty()) {
    out.vent_area.assign(nr, 0.0);
    std::vector<std::uint8_t> touched(nr * settings_.vents.size(), 0);
    for (const auto& [c, v] : orifice_cells_) {
      const int l = out.label[size_t(c)];
      if (l < 0) continue;
      std::uint8_t& t = touched[size_t(l) * settings_.vents.size() + size_t(v)];
      if (!t) out.vent_area[size_t(l)] += orifice_area(size_t(v));
      t = 1;
    }
  }
  out.kind.resize(nr);
  for (size_t r = 0; r < nr; ++r) {
    out.centroid[r] /= Real(out.cells[r]);
    out.kind[r] = open[r] ? DryKind::Vented
                  : out.cells[r] < min_bubble_cells_ ? DryKind::BelowResolution
                                                     : DryKind::Bubble;
  }
  return out;
}

void AirModel::leak_through_walls(Real elapsed) {
  if (settings_.permeability <= 0 || elapsed <= 0) return;
  const Real p_atm = settings_.atmospheric_pressure;
  const Real conductance = settings_.permeability / (AirSettings::kAirViscosity * settings_.wall_thickness) /
                           (2.0 * AirSettings::kAirGasConstant * settings_.temperature);
  for (Bubble& b : tracker_.bubbles()) {
    const Real area = Real(b.wall_faces) * mask_.face_area();
    wall_leak_mass_ += let_out(b, conductance * area * (b.pressure * b.pressure - p_atm * p_atm) * elapsed);  // Eq. (A4)
  }
}

Real AirModel::let_out(Bubble& b, Real out) const {
  const Real at_atm = tracker_.atmospheric_density() * b.volume;
  // Explicit, and never past the atmosphere's state: the flow stops there.
  const Real m = out > 0 ? std::max(b.air_mass - out, std::min(b.air_mass, at_atm))
                         : std::min(b.air_mass - out, std::max(b.air_mass, at_atm));
  const Real left = b.air_mass - m;
  b.air_mass = m;
  b.pressure = tracker_.pressure(m, b.volume);
  return left;
}

void AirModel::detect(std::span<const Vec3> x, std::span<const Real> volume, Real time) {
  if (detected_) leak_through_walls(time - last_time_);
  const std::vector<float> colour = colour_field(mask_, x, volume, h_);
  const std::vector<std::uint8_t> dry =
      open_dry_cells(mask_, dry_cells(mask_, wet_cells(mask_, colour, 0.5, &reference_)), film_cells_);
  tracker_.update(classify(dry), time, events_);
  build_fields(&colour);
  last_time_ = time;
  detected_ = true;
}

namespace {

/// Breadth-first layers from the cells `seeds` (in index order; each holds its value, != `unset`)
/// into the cells that `may_enter` allows, `layers` deep: each reached cell takes the value of
/// the cell it was reached from, and its layer goes to `depth`. Deterministic: cells in index
/// order per layer.
template <class MayEnter>
void spread(const CavityMask& m, const std::vector<std::uint8_t>& edge, std::vector<Index> front,
            std::vector<int>& value, std::vector<std::uint8_t>& depth, int layers, int unset, MayEnter may_enter) {
  std::vector<Index> next;
  const Index stride[3] = {1, Index(m.cells[0]), Index(m.cells[0]) * m.cells[1]};
  for (int layer = 1; layer <= layers && !front.empty(); ++layer) {
    next.clear();
    for (Index c : front) {
      for (int a = 0; a < m.dimension; ++a)
        for (int s : {-1, 1}) {
          if (edge[size_t(c)] & edge_bit(a, s)) continue;
          const Index n = c + s * stride[a];
          if (value[size_t(n)] != unset || !may_enter(n)) continue;
          value[size_t(n)] = value[size_t(c)];
          depth[size_t(n)] = std::uint8_t(layer);
          next.push_back(n);
        }
    }
    front.swap(next);
  }
}

/// The cells where `value` != `unset` that have a neighbour spread() may enter (unset, and
/// `may_enter`), in index order: the seeds of a spread. The other set cells would reach no cell
/// in its first layer, nor later (a cell once set stays set), so the spread is the same from
/// these alone; they are found in parallel, where the spread's first layer scanned every set cell
/// serially (the bubbles' cells, most of them inside).
template <class MayEnter>
std::vector<Index> spread_seeds(const CavityMask& m, const std::vector<std::uint8_t>& edge,
                                const std::vector<int>& value, int unset, MayEnter may_enter) {
  const Index n = Index(value.size());
  const Index stride[3] = {1, Index(m.cells[0]), Index(m.cells[0]) * m.cells[1]};
  std::vector<std::vector<Index>> parts;
#pragma omp parallel if (n > Index(kParallelStream))
  {
#pragma omp single
    parts.resize(size_t(omp_get_num_threads()));
    std::vector<Index>& mine = parts[size_t(omp_get_thread_num())];
    // Static: each thread a contiguous range, in thread order, so the parts join in index order.
#pragma omp for schedule(static)
    for (Index c = 0; c < n; ++c) {
      if (value[size_t(c)] == unset) continue;
      bool open = false;
      for (int a = 0; a < m.dimension && !open; ++a)
        for (int s : {-1, 1}) {
          if (edge[size_t(c)] & edge_bit(a, s)) continue;
          const Index q = c + s * stride[a];
          if (value[size_t(q)] == unset && may_enter(q)) {
            open = true;
            break;
          }
        }
      if (open) mine.push_back(c);
    }
  }
  std::vector<Index> out;
  for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  return out;
}

}  // namespace

void AirModel::build_fields(const std::vector<float>* colour) {
  const Index n = mask_.n_cells();
  const auto& tags = tracker_.cell_tags();
  auto& bubbles = tracker_.bubbles();
  const bool fresh_regions = colour != nullptr;
  field_.clear();
  live_.clear();
  if (fresh_regions) source_weight_.clear();
  if (bubbles.empty() || Index(tags.size()) != n) return;
  std::vector<int> owner;
  std::vector<std::uint8_t> depth(size_t(n), 0);
  // The band: the bubble's cells and the cavity cells within 2h, which hold its surface's
  // whole colour transition; the fields reach 2h past it.
  owner.assign(size_t(n), -1);
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
  for (Index c = 0; c < n; ++c)
    if (tags[size_t(c)] >= 0) owner[size_t(c)] = tags[size_t(c)];
  auto in_cavity = [&](Index c) { return mask_.inside[size_t(c)] != 0; };
  spread(mask_, grid_edge_, spread_seeds(mask_, grid_edge_, owner, -1, in_cavity), owner, depth, reach_, -1, in_cavity);
  std::vector<std::uint8_t> in_band(size_t(n), 0);
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
  for (Index c = 0; c < n; ++c) in_band[size_t(c)] = owner[size_t(c)] >= 0;
  auto anywhere = [](Index) { return true; };
  spread(mask_, grid_edge_, spread_seeds(mask_, grid_edge_, owner, -1, anywhere), owner, depth, 2 * reach_ + 1, -1,
         anywhere);
  const Real vc = mask_.cell_volume();
  auto corrected = [&](Index c) {
    const float ref = reference_[size_t(c)];
    return ref > 0.05f && ref < 1.0f ? ref : 1.0f;
  };
  if (fresh_regions) {
    // B_b's weights: the band's dry fraction 1 - C/C_ref, and in the mold cells that of their
    // nearest cavity cell (the ghosts beside dry cells see no fluid; those beside wet ones do).
    source_weight_.assign(size_t(n), 0.0f);
    // (Every cavity cell seeds the spread, so that a mold cell takes its nearest one; those
    // outside the band seed no weight.)
    std::vector<int> nearest(size_t(n), -1);
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
    for (Index c = 0; c < n; ++c)
      if (mask_.inside[size_t(c)]) nearest[size_t(c)] = in_band[size_t(c)] ? int(c) : -2;
    std::vector<std::uint8_t> mold_depth(size_t(n), 0);
    spread(mask_, grid_edge_, wall_cells_, nearest, mold_depth, reach_, -1, [&](Index c) { return !mask_.inside[size_t(c)]; });
    // (Cells outside the band, -2, seed no weight: the test below skips them as -1.)
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
    for (Index c = 0; c < n; ++c) {
      const int from = nearest[size_t(c)];
      if (from < 0 || owner[size_t(c)] != owner[size_t(from)]) continue;
      source_weight_[size_t(c)] = float(std::clamp(1.0 - (*colour)[size_t(from)] / corrected(from), 0.0, 1.0));
    }
    for (Bubble& b : bubbles) {
      b.detected_volume = 0;
      b.liquid_pending = true;
    }
    // V_b(t_d): the wall-corrected dry fraction 1 - C/C_ref integrated over the band.
    for (Index c = 0; c < n; ++c)
      if (in_band[size_t(c)])
        bubbles[size_t(owner[size_t(c)])].detected_volume += vc * (1.0 - (*colour)[size_t(c)] / corrected(c));
  }
  field_.assign(size_t(n), FieldCell{});
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
  for (Index c = 0; c < n; ++c) field_[size_t(c)].owner = owner[size_t(c)];
  const auto& cells = mask_.cells;
  // The sums change only within 2h of a change of owner, weight or band: elsewhere S_b is the
  // cell's weight (the kernel sums to 1 over the grid) and grad S_b is 0.
  std::vector<std::uint8_t> change(size_t(n), 0);
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < n; ++c) {
    if (owner[size_t(c)] < 0) continue;
    const Index stride[3] = {1, Index(cells[0]), Index(cells[0]) * cells[1]};
    for (int a = 0; a < mask_.dimension && !change[size_t(c)]; ++a)
      for (int sgn : {-1, 1}) {
        if (grid_edge_[size_t(c)] & edge_bit(a, sgn)) {
          change[size_t(c)] = 1;
          break;
        }
        const Index m = c + sgn * stride[a];
        if (owner[size_t(m)] != owner[size_t(c)] || source_weight_[size_t(m)] != source_weight_[size_t(c)] ||
            in_band[size_t(m)] != in_band[size_t(c)] || reference_[size_t(m)] != reference_[size_t(c)]) {
          change[size_t(c)] = 1;
          break;
        }
      }
  }
  // ... and only where a cell of non-zero weight is within reach (elsewhere both are exactly 0).
  std::vector<std::uint8_t> weighted(size_t(n), 0);
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
  for (Index c = 0; c < n; ++c) weighted[size_t(c)] = source_weight_[size_t(c)] != 0.0f;
  std::vector<std::uint8_t> compute = dilate_cells(mask_, change, reach_);
  const std::vector<std::uint8_t> near_weight = dilate_cells(mask_, weighted, reach_);
#pragma omp parallel for schedule(static) if (n > Index(kParallelStream))
  for (Index c = 0; c < n; ++c) compute[size_t(c)] = compute[size_t(c)] && near_weight[size_t(c)];
  sum_fields(owner, compute);
  mark_live_cells();
}

/// S_b and grad S_b at the cells of `owner` >= 0: where `compute` is set, the stencil sums of
/// the weights of the same bubble within 2h; elsewhere the cell's weight times the kernel's sum
/// over the grid, and no gradient.
void AirModel::sum_fields(const std::vector<int>& owner, const std::vector<std::uint8_t>& compute) {
  const auto& cells = mask_.cells;
  const Real vc = mask_.cell_volume();
  Real kernel_sum = 0;
  for (const Offset& o : stencil_) kernel_sum += vc * o.w;
  // Linear offsets of the stencil, for the cells at least reach_ cells from the grid's edge.
  const Index sy = cells[0], sz = Index(cells[0]) * cells[1];
  std::vector<Index> linear(stencil_.size());
  for (size_t o = 0; o < stencil_.size(); ++o) linear[o] = stencil_[o].di + stencil_[o].dj * sy + stencil_[o].dk * sz;
  const int kr = mask_.dimension == 3 ? reach_ : 0;
  // The stencil's weights and gradients as arrays, for the blocks below.
  const size_t ns = stencil_.size();
  std::vector<Real> kw(ns), kgx(ns), kgy(ns), kgz(ns);
  for (size_t q = 0; q < ns; ++q)
    kw[q] = stencil_[q].w, kgx[q] = stencil_[q].grad.x(), kgy[q] = stencil_[q].grad.y(), kgz[q] = stencil_[q].grad.z();
  auto one_cell = [&](Index c) {
    const int b = owner[size_t(c)];
    if (b < 0) return;
    FieldCell& out = field_[size_t(c)];
    if (!compute[size_t(c)]) {
      out.s = float(source_weight_[size_t(c)] * kernel_sum);
      return;
    }
    auto [i, j, k] = mask_.ijk(c);
    const bool interior = i >= reach_ && j >= reach_ && k >= kr && i + reach_ < cells[0] && j + reach_ < cells[1] &&
                          k + kr < cells[2];
    Real sum = 0;
    Vec3 f = Vec3::Zero();
    for (size_t q = 0; q < ns; ++q) {
      const Offset& o = stencil_[q];
      Index m = c + linear[q];
      if (!interior) {
        const int p = i + o.di, r = j + o.dj, t = k + o.dk;
        if (p < 0 || r < 0 || t < 0 || p >= cells[0] || r >= cells[1] || t >= cells[2]) continue;
        m = mask_.index(p, r, t);
      }
      if (owner[size_t(m)] != b) continue;
      const Real w = source_weight_[size_t(m)];
      if (w == 0) continue;
      sum += w * vc * o.w;
      f += w * vc * o.grad;
    }
    out.s = float(sum);
    const Eigen::Vector3f g = f.cast<float>();
    out.grad[0] = g.x(), out.grad[1] = g.y(), out.grad[2] = g.z();
  };
  // Eight interior cells of a row at once, each summed in the stencil's order as one_cell sums
  // it (a cell of another bubble, or of zero weight, adds an exact zero, so the sums are the
  // same): contiguous loads and no branch in the inner loop (11 % faster than one_cell on the
  // seed fill, 2026-12-17).
  constexpr int kLanes = 8;
  auto block = [&](Index c0) {
    int b[kLanes];
    bool any = false;
    for (int l = 0; l < kLanes; ++l) {
      b[l] = owner[size_t(c0 + l)];
      any = any || (b[l] >= 0 && compute[size_t(c0 + l)]);
    }
    if (!any) {
      for (int l = 0; l < kLanes; ++l) one_cell(c0 + l);
      return;
    }
    Real sum[kLanes] = {}, fx[kLanes] = {}, fy[kLanes] = {}, fz[kLanes] = {};
    const int* own = owner.data();
    const float* weight = source_weight_.data();
    for (size_t q = 0; q < ns; ++q) {
      const Index m0 = c0 + linear[q];
      const Real wq = kw[q], gx = kgx[q], gy = kgy[q], gz = kgz[q];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        const Real w = Real(weight[m0 + l]) * Real(own[m0 + l] == b[l]);  // a product, not a branch
        const Real t = w * vc;
        sum[l] += t * wq;
        fx[l] += t * gx;
        fy[l] += t * gy;
        fz[l] += t * gz;
      }
    }
    for (int l = 0; l < kLanes; ++l) {
      const Index c = c0 + l;
      if (b[l] < 0) continue;
      if (!compute[size_t(c)]) {
        one_cell(c);
        continue;
      }
      FieldCell& out = field_[size_t(c)];
      out.s = float(sum[l]);
      out.grad[0] = float(fx[l]), out.grad[1] = float(fy[l]), out.grad[2] = float(fz[l]);
    }
  };
  const Index rows = Index(cells[1]) * cells[2];
#pragma omp parallel for schedule(dynamic, 8)
  for (Index row = 0; row < rows; ++row) {
    const int j = int(row % cells[1]), k = int(row / cells[1]);
    const Index c_row = row * cells[0];
    const bool row_interior = j >= reach_ && k >= kr && j + reach_ < cells[1] && k + kr < cells[2];
    int i = 0;
    if (row_interior)
      for (i = reach_; i + kLanes + reach_ <= cells[0]; i += kLanes) block(c_row + i);
    // The cells of the row's ends (and of the rows near the grid's edge) one at a time.
    for (int e = 0; e < cells[0]; ++e)
      if (!row_interior || e < reach_ || e >= i) one_cell(c_row + e);
  }
}

void AirModel::mark_live_cells() {
  std::vector<std::uint8_t> live(field_.size(), 0);
#pragma omp parallel for schedule(static) if (field_.size() > kParallelStream)
  for (size_t c = 0; c < field_.size(); ++c) {
    const FieldCell& f = field_[c];
    live[c] = f.owner >= 0 && (f.s != 0.0f || f.grad[0] != 0.0f || f.grad[1] != 0.0f || f.grad[2] != 0.0f);
  }
  live_ = dilate_cells(mask_, live, 1);
}

int AirModel::interpolate(const Vec3& x, Real* s, Vec3* f) const {
  return mask_.dimension == 3 ? interpolate_in<3>(x, s, f) : interpolate_in<2>(x, s, f);
}

template <int D>
int AirModel::interpolate_in(const Vec3& x, Real* s, Vec3* f) const {
  if (field_.empty()) return -1;
  const auto& cells = mask_.cells;
  int i0[3] = {0, 0, 0}, near[3] = {0, 0, 0};
  Real w1[3] = {0, 0, 0};
  for (int a = 0; a < D; ++a) {
    const Real u = (x[a] - mask_.origin[a]) * inverse_spacing_ - 0.5;
    i0[a] = int(floor_index(u));
    w1[a] = u - Real(i0[a]);
    near[a] = i0[a] + (w1[a] >= 0.5 ? 1 : 0);
    if (near[a] < 0 || near[a] >= cells[a]) return -1;
  }
  const Index nearest = mask_.index(near[0], near[1], near[2]);
  // Far from every non-zero S_b and grad S_b, the particle adds nothing and is not pushed.
  if (!live_[size_t(nearest)]) return -1;
  const int b = field_[size_t(nearest)].owner;
  if (b < 0) return -1;
  // Multi-linear between the 2^D cell centres around x, over those of the same bubble.
  const Index stride[3] = {1, Index(cells[0]), Index(cells[0]) * cells[1]};
  const Index base = Index(i0[0]) + Index(i0[1]) * stride[1] + Index(i0[2]) * stride[2];
  bool whole = true;  // all 2^D corners in the grid
  for (int a = 0; a < D; ++a) whole = whole && i0[a] >= 0 && i0[a] + 1 < cells[a];
  Real wsum = 0, sv = 0, fx = 0, fy = 0, fz = 0;
  for (int corner = 0; corner < (1 << D); ++corner) {
    Real w = 1;
    Index c = base;
    bool in_grid = true;
    for (int a = 0; a < D; ++a) {
      const int up = (corner >> a) & 1;
      w *= up ? w1[a] : 1 - w1[a];
      c += up * stride[a];
      if (!whole) in_grid = in_grid && i0[a] + up >= 0 && i0[a] + up < cells[a];
    }
    if (!in_grid) continue;
    const FieldCell& cell = field_[size_t(c)];
    if (cell.owner != b) continue;
    wsum += w;
    sv += w * cell.s;
    fx += w * cell.grad[0];
    fy += w * cell.grad[1];
    if (D == 3) fz += w * cell.grad[2];
  }
  const Real inv = 1.0 / wsum;  // wsum > 0: the nearest corner is one of them
  *s = sv * inv;
  *f = Vec3(fx * inv, fy * inv, fz * inv);
  return b;
}

void AirModel::push_fluid(const Vec3* x, const Real* m, const Real* rho, Vec3* a, size_t n, const Vec3* inlet_x,
                          const Real* inlet_inside, size_t ni) {
  auto& bubbles = tracker_.bubbles();
  if (bubbles.empty() || field_.empty()) return;
  // The fluid, then the inlet layers: they cross the gate steadily (the fluid grows a layer at
  // a time), so the bubbles' volumes see the metal enter smoothly. They are not pushed.
  const size_t total = n + ni, nb = bubbles.size();
  particle_owner_.resize(total);
  particle_force_.resize(n);
  // Eq. (A2)'s sums by fixed blocks of particles, each in particle order, then the blocks in
  // order: the same for every thread count, in one parallel region with the push.
  constexpr size_t kBlock = 256;
  const size_t blocks = (total + kBlock - 1) / kBlock;
  block_liquid_.assign(blocks * nb, 0.0);
  bubble_liquid_.assign(nb, 0.0);
  push_gauge_.resize(nb);
#pragma omp parallel if (total > 4096)
  {
#pragma omp for schedule(dynamic, 4)
    for (size_t blk = 0; blk < blocks; ++blk) {
      Real* liquid = block_liquid_.data() + blk * nb;
      for (size_t i = blk * kBlock, end = std::min(total, i + kBlock); i < end; ++i) {
        Real s = 0;
        Vec3 f = Vec3::Zero();
        const bool fluid = i < n;
        const int b = interpolate(fluid ? x[i] : inlet_x[i - n], &s, &f);
        particle_owner_[i] = b;
        if (fluid) particle_force_[i] = f;
        if (b >= 0) liquid[b] += (fluid ? m[i] / rho[i] : inlet_inside[i - n]) * s;
      }
    }
#pragma omp single
    {
      for (size_t blk = 0; blk < blocks; ++blk)
        for (size_t b = 0; b < nb; ++b) bubble_liquid_[b] += block_liquid_[blk * nb + b];
      update_bubbles();
    }
#pragma omp for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      const int b = particle_owner_[i];
      if (b < 0) continue;
      a[i] -= (2.0 * push_gauge_[size_t(b)] / rho[i]) * particle_force_[i];  // Eq. (A3)
    }
  }
}

void AirModel::update_bubbles() {
  auto& bubbles = tracker_.bubbles();
  const Real p_atm = settings_.atmospheric_pressure;
  for (size_t b = 0; b < bubbles.size(); ++b) {
    Bubble& bub = bubbles[b];
    const Real liquid = bubble_liquid_[b];
    if (bub.liquid_pending) {
      bub.detected_liquid = liquid;
      bub.liquid_pending = false;
    }
    // The floor keeps Eq. (A1) finite for a bubble that is all but gone until the next detection.
    bub.volume = std::max(bub.detected_volume - 2.0 * (liquid - bub.detected_liquid), 1e-3 * resolution_volume_);
    // Below a kernel support's volume the measure cannot resolve the bubble: its air stays at the
    // atmosphere's state, and a bubble that grows past it closes then.
    if (bub.fresh || bub.volume < resolution_volume_) {
      bub.air_mass = tracker_.atmospheric_density() * bub.volume;
      bub.fresh = false;
    }
    bub.pressure = tracker_.pressure(bub.air_mass, bub.volume);
    // Eq. (A6): the pull is bounded by the liquid's own tension floor (physics/eos_tait.hpp).
    push_gauge_[b] = resolved_fraction(bub.volume) * std::max(bub.pressure - p_atm, -tension_);
  }
}

Real orifice_flow(Real cd_area, Real p_up, Real rho_up, Real p_down) {
  constexpr Real g = 1.4;  // air's ratio of specific heats
  const Real critical = std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  const Real r = std::max(p_down / p_up, critical);
  const Real expansion = std::pow(r, 2.0 / g) - std::pow(r, (g + 1.0) / g);
  return cd_area * std::sqrt(std::max(0.0, 2.0 * g / (g - 1.0) * p_up * rho_up * expansion));
}

void AirModel::flow_through_vents(Real dt) {
  if (orifice_cells_.empty() || dt <= 0) return;
  const Real p_atm = settings_.atmospheric_pressure, rho_atm = tracker_.atmospheric_density();
  const Real cd = settings_.discharge_coefficient;
  for (Bubble& b : tracker_.bubbles()) {
    if (b.vent_area <= 0 || b.volume <= 0) continue;
    const Real out = b.pressure > p_atm ? orifice_flow(cd * b.vent_area, b.pressure, b.air_mass / b.volume, p_atm)
                                        : -orifice_flow(cd * b.vent_area, p_atm, rho_atm, b.pressure);
    orifice_mass_ += let_out(b, out * dt);
  }
}

Real AirModel::resolved_fraction(Real volume) const {
  return std::clamp((volume - 4.0 * resolution_volume_) / (12.0 * resolution_volume_), 0.0, 1.0);
}

std::optional<std::string> AirModel::limit_exceeded() const {
  const Real limit = 0.5 * stiffness_;
  for (const Bubble& b : tracker_.bubbles()) {
    const Real gauge = b.pressure - settings_.atmospheric_pressure;
    if (resolved_fraction(b.volume) * gauge <= limit) continue;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "air: bubble %d at (%.4g, %.4g, %.4g) m is compressed to %.4g kPa (gauge %.4g kPa), past half the "
                  "liquid's stiffness rho0 c0^2/7 = %.4g kPa, where the weakly compressible metal cannot hold it "
                  "back; %s",
                  b.id, b.centroid.x(), b.centroid.y(), b.centroid.z(), b.pressure / 1e3, gauge / 1e3,
                  stiffness_ / 1e3,
                  settings_.vents.empty() ? "the cavity has no [[vent]]: add one where the air gathers"
                                          : "add a [[vent]] where this air gathers, or raise [fluid] sound_speed");
    return std::string(buf);
  }
  return std::nullopt;
}

void AirModel::write_state(StateWriter& out) const {
  tracker_.write_state(out);
  out.put(last_time_);
  out.put<std::uint8_t>(detected_);
  out.put(wall_leak_mass_);
  out.put(orifice_mass_);
  // B_b's weights (from the last detection's colour), as (cell, weight) pairs.
  std::vector<Index> cells;
  std::vector<float> weights;
  for (size_t c = 0; c < source_weight_.size(); ++c)
    if (source_weight_[c] != 0.0f) cells.push_back(Index(c)), weights.push_back(source_weight_[c]);
  out.put<std::uint8_t>(!source_weight_.empty());
  out.put_vector(cells);
  out.put_vector(weights);
  out.put<std::uint64_t>(events_.size());
  for (const BubbleEvent& e : events_) {
    out.put(e.time);
    out.put(e.id);
    out.put_string(e.what);
    BubbleTracker::write_bubble(out, e.last);
  }
}

void AirModel::read_state(StateReader& in) {
  tracker_.read_state(in);
  if (!tracker_.cell_tags().empty() && Index(tracker_.cell_tags().size()) != mask_.n_cells())
    throw StateFileError("air: the bubble cells are of another cavity grid");
  last_time_ = in.get<Real>();
  detected_ = in.get<std::uint8_t>() != 0;
  wall_leak_mass_ = in.get<Real>();
  orifice_mass_ = in.get<Real>();
  const bool have_weights = in.get<std::uint8_t>() != 0;
  std::vector<Index> cells;
  std::vector<float> weights;
  in.get_vector(cells);
  in.get_vector(weights);
  source_weight_.assign(have_weights ? size_t(mask_.n_cells()) : 0, 0.0f);
  if (cells.size() != weights.size()) throw StateFileError("air: bad bubble weights");
  for (size_t k = 0; k < cells.size(); ++k) {
    if (cells[k] < 0 || size_t(cells[k]) >= source_weight_.size()) throw StateFileError("air: bad bubble weights");
    source_weight_[size_t(cells[k])] = weights[k];
  }
  events_.resize(in.get<std::uint64_t>());
  for (BubbleEvent& e : events_) {
    e.time = in.get<Real>();
    e.id = in.get<int>();
    e.what = in.get_string();
    e.last = BubbleTracker::read_bubble(in);
  }
  build_fields(nullptr);
}

size_t AirModel::memory_bytes() const {
  auto c = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return c(mask_.inside) + c(mask_.distance) + c(reference_) + c(open_cell_) + c(grid_edge_) + c(orifice_cells_) +
         c(tracker_.cell_tags()) + c(field_) +
         c(live_) + c(source_weight_) + c(stencil_) + c(wall_cells_) + c(particle_owner_) + c(bubble_liquid_) +
         c(block_liquid_) + c(particle_force_) + c(push_gauge_);
}

}  // namespace ladle
