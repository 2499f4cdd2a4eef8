// SPDX-License-Identifier: MIT
#include "ladle/air/bubbles.hpp"

#include <cmath>
#include <map>

namespace ladle {

Real BubbleTracker::pressure(Real air_mass, Real volume) const {
  if (!(volume > 0)) return p_atm_;
  return p_atm_ * std::pow(air_mass / (rho_atm_ * volume), kappa_);
}

namespace {

/// Cells of each old bubble that are dry now, by the region they lie in.
struct Overlaps {
  std::map<std::pair<int, int>, Index> cells;  ///< (old bubble, region) -> cells; ordered: deterministic
  std::vector<Index> old_dry;                  ///< per old bubble: its cells that are dry now
  std::vector<Index> from_vented;              ///< per region: cells that were vented air
};

Overlaps overlaps(const std::vector<int>& tags, const DryRegions& regions, size_t old_bubbles) {
  Overlaps o;
  o.old_dry.assign(old_bubbles, 0);
  o.from_vented.assign(regions.kind.size(), 0);
  if (tags.size() != regions.label.size()) return o;  // the first detection
  for (size_t c = 0; c < tags.size(); ++c) {
    const int r = regions.label[c], t = tags[c];
    if (r < 0) continue;
    if (t >= 0) {
      ++o.cells[{t, r}];
      ++o.old_dry[size_t(t)];
    } else if (t == BubbleTracker::kVentedAir) {
      ++o.from_vented[size_t(r)];
    }
  }
  return o;
}

std::string id_list(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : "+") + std::to_string(id);
  return s;
}

}  // namespace

void BubbleTracker::update(const DryRegions& regions, Real time, std::vector<BubbleEvent>& events) {
  const size_t nr = regions.kind.size(), nb = bubbles_.size();
  const Overlaps ov = overlaps(tags_, regions, nb);
  // Each old bubble's air goes to the regions its cells lie in now, by the cells each takes.
  std::vector<Real> inherited(nr, 0), to_vents(nb, 0), to_small(nb, 0);
  std::vector<std::vector<std::pair<int, Real>>> parents(nr);  // (old bubble, air it gives)
  std::vector<int> heir(nb, -1);  // the region that carries the old bubble's id: its largest bubble part
  std::vector<Index> heir_cells(nb, 0);
  // Cells of an old bubble that are now vented or below resolution are its surface moving, unless
  // they are a real part of it (a tenth or more of its dry cells): then that part's air is gone.
  std::vector<Index> to_bubbles(nb, 0), elsewhere(nb, 0);
  for (const auto& [key, n] : ov.cells)
    (regions.kind[size_t(key.second)] == DryKind::Bubble ? to_bubbles : elsewhere)[size_t(key.first)] += n;
  for (const auto& [key, n] : ov.cells) {
    const auto [b, r] = key;
    const bool kept = to_bubbles[size_t(b)] > 0 && 10 * elsewhere[size_t(b)] < ov.old_dry[size_t(b)];
    const Index base = kept ? to_bubbles[size_t(b)] : ov.old_dry[size_t(b)];
    const bool to_bubble = regions.kind[size_t(r)] == DryKind::Bubble;
    if (kept && !to_bubble) continue;
    const Real share = bubbles_[size_t(b)].air_mass * Real(n) / Real(base);
    switch (regions.kind[size_t(r)]) {
      case DryKind::Bubble:
        inherited[size_t(r)] += share;
        parents[size_t(r)].emplace_back(b, share);
        if (n > heir_cells[size_t(b)]) heir[size_t(b)] = r, heir_cells[size_t(b)] = n;
        break;
      case DryKind::Vented: to_vents[size_t(b)] += share; break;
      case DryKind::BelowResolution: to_small[size_t(b)] += share; break;
    }
  }
  std::vector<Bubble> next;
  std::vector<int> slot(nr, -1);
  const bool first = tags_.size() != regions.label.size();  // the run's first detection: all air
  for (size_t r = 0; r < nr; ++r) {
    if (regions.kind[r] != DryKind::Bubble) continue;
    // A region that opened inside the metal, from no air at all (the liquid's tension floor
    // lets a void open for a moment), holds vapour, not air: it is no bubble.
    if (parents[r].empty() && !first && ov.from_vented[r] == 0) continue;
    Bubble nu;
    nu.cells = regions.cells[r];
    nu.volume = Real(nu.cells) * cell_volume_;
    nu.centroid = regions.centroid[r];
    nu.wall_faces = regions.wall_faces[r];
    nu.vent_area = regions.vent_area.empty() ? 0.0 : regions.vent_area[r];
    std::string what;
    if (parents[r].empty()) {
      // Closed now: its air is at the atmosphere's state.
      nu.air_mass = rho_atm_ * nu.volume;
      nu.id = next_id_++;
      nu.closed_at = time;
      nu.fresh = true;
      what = "closed";
    } else {
      // Air of the old bubbles, plus vented air this region took in as it closed.
      nu.air_mass = inherited[r] + rho_atm_ * Real(ov.from_vented[r]) * cell_volume_;
      // The id goes on with the largest giver among the old bubbles whose largest part this is.
      int keeper = -1, largest = -1;
      Real keeper_share = -1, largest_share = -1;
      for (const auto& [b, share] : parents[r]) {
        if (heir[size_t(b)] == int(r) && share > keeper_share) keeper = b, keeper_share = share;
        if (share > largest_share) largest = b, largest_share = share;
      }
      if (keeper >= 0) {
        nu.id = bubbles_[size_t(keeper)].id;
        nu.closed_at = bubbles_[size_t(keeper)].closed_at;
        std::vector<int> others;
        for (const auto& [b, share] : parents[r])
          if (b != keeper) others.push_back(bubbles_[size_t(b)].id);
        if (!others.empty()) what = "merged " + id_list(others);
      } else {
        nu.id = next_id_++;
        nu.closed_at = time;
        what = "split from " + std::to_string(bubbles_[size_t(largest)].id);
      }
    }
    nu.pressure = pressure(nu.air_mass, nu.volume);
    if (!what.empty()) events.push_back({time, nu.id, what, nu});
    slot[r] = int(next.size());
    next.push_back(nu);
  }
  for (size_t b = 0; b < nb; ++b) {
    vented_mass_ += to_vents[b];
    lost_mass_ += to_small[b];
    if (heir[b] >= 0) continue;  // it goes on, under its id or merged into another (that one's event names it)
    const Bubble& old = bubbles_[b];
    std::string what = "collapsed";  // no cell of it is dry any more
    if (to_vents[b] > 0) what = "vented";
    else if (to_small[b] > 0) what = "below_resolution";
    if (ov.old_dry[b] == 0) lost_mass_ += old.air_mass;
    events.push_back({time, old.id, what, old});
  }
  tags_.assign(regions.label.size(), kNoAir);
  for (size_t c = 0; c < tags_.size(); ++c) {
    const int r = regions.label[c];
    if (r < 0) continue;
    if (regions.kind[size_t(r)] == DryKind::Vented) tags_[c] = kVentedAir;
    else if (regions.kind[size_t(r)] == DryKind::Bubble) tags_[c] = slot[size_t(r)];
  }
  bubbles_ = std::move(next);
}

void BubbleTracker::write_bubble(StateWriter& out, const Bubble& b) {
  out.put(b.id);
  out.put(b.cells);
  out.put(b.volume);
  out.put(b.air_mass);
  out.put(b.pressure);
  out.put(b.centroid);
  out.put(b.closed_at);
  out.put(b.wall_faces);
  out.put(b.vent_area);
  out.put(b.detected_volume);
  out.put(b.detected_liquid);
}

Bubble BubbleTracker::read_bubble(StateReader& in) {
  Bubble b;
  b.id = in.get<int>();
  b.cells = in.get<Index>();
  b.volume = in.get<Real>();
  b.air_mass = in.get<Real>();
  b.pressure = in.get<Real>();
  b.centroid = in.get<Vec3>();
  b.closed_at = in.get<Real>();
  b.wall_faces = in.get<Index>();
  b.vent_area = in.get<Real>();
  b.detected_volume = in.get<Real>();
  b.detected_liquid = in.get<Real>();
  return b;
}

void BubbleTracker::write_state(StateWriter& out) const {
  out.put<std::uint64_t>(bubbles_.size());
  for (const Bubble& b : bubbles_) write_bubble(out, b);
  // Run-length encoded tags: long runs of wet, bubble and vented cells.
  std::vector<std::int32_t> runs;
  for (size_t c = 0; c < tags_.size();) {
    size_t e = c;
    while (e < tags_.size() && tags_[e] == tags_[c]) ++e;
    runs.push_back(tags_[c]);
    runs.push_back(std::int32_t(e - c));
    c = e;
  }
  out.put<std::uint64_t>(tags_.size());
  out.put_vector(runs);
  out.put(next_id_);
  out.put(vented_mass_);
  out.put(lost_mass_);
}

void BubbleTracker::read_state(StateReader& in) {
  bubbles_.resize(in.get<std::uint64_t>());
  for (Bubble& b : bubbles_) b = read_bubble(in);
  const auto n = in.get<std::uint64_t>();
  std::vector<std::int32_t> runs;
  in.get_vector(runs);
  tags_.clear();
  for (size_t r = 0; r + 1 < runs.size(); r += 2) {
    if (runs[r + 1] < 0 || tags_.size() + size_t(runs[r + 1]) > n) throw StateFileError("air: bad bubble cell tags");
    tags_.insert(tags_.end(), size_t(runs[r + 1]), runs[r]);
  }
  if (tags_.size() != n) throw StateFileError("air: bad bubble cell tags");
  for (int t : tags_)
    if (t < kVentedAir || t >= int(bubbles_.size())) throw StateFileError("air: bad bubble cell tags");
  next_id_ = in.get<int>();
  vented_mass_ = in.get<Real>();
  lost_mass_ = in.get<Real>();
}

}  // namespace ladle
