// SPDX-License-Identifier: MIT
#include "ladle/analysis/pore_tracker.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace ladle::analysis {

const char* pore_event_name(PoreEventKind k) {
  switch (k) {
    case PoreEventKind::Birth: return "birth";
    case PoreEventKind::Merge: return "merge";
    case PoreEventKind::Split: return "split";
    case PoreEventKind::Closure: return "closure";
  }
  return "?";
}

const TrackedPore* PoreTracker::find(int id) const {
  if (id < 1 || id > int(pores_.size())) return nullptr;
  return &pores_[size_t(id - 1)];
}

std::vector<int> PoreTracker::open_ids() const {
  std::vector<int> ids;
  for (const auto& p : pores_)
    if (p.open) ids.push_back(p.id);
  return ids;
}

std::vector<int> PoreTracker::update(double time, const AirRegions& air) {
  const size_t nreg = air.regions.size();
  const size_t ncell = air.label.size();
  if (prev_cell_id_.size() != ncell) prev_cell_id_.assign(ncell, -1);

  // Overlap counts (old id, new region) and, for closures, what old cells became.
  std::map<std::pair<int, int>, Index> overlap;
  std::map<int, std::map<AirKind, Index>> old_into_air;
  for (size_t c = 0; c < ncell; ++c) {
    const int o = prev_cell_id_[c];
    if (o < 0) continue;
    const int l = air.label[c];
    if (l < 0) continue;
    const AirKind k = air.regions[size_t(l)].kind;
    if (k == AirKind::Pore) ++overlap[{o, l}];
    else ++old_into_air[o][k];
  }
  std::map<int, std::vector<int>> succ;  // old id -> new regions
  std::map<int, std::vector<int>> pred;  // new region -> old ids
  for (const auto& [key, n] : overlap) {
    succ[key.first].push_back(key.second);
    pred[key.second].push_back(key.first);
  }
  auto old_volume = [&](int id) { return pores_[size_t(id - 1)].last().region.volume; };
  // Each old pore continues into its largest successor.
  std::map<int, int> primary;
  for (auto& [o, news] : succ) {
    int best = news[0];
    for (int n : news)
      if (air.regions[size_t(n)].cells > air.regions[size_t(best)].cells) best = n;
    primary[o] = best;
  }

  std::vector<int> ids(nreg, -1);
  std::set<int> continued;
  for (size_t n = 0; n < nreg; ++n) {
    const AirRegion& r = air.regions[n];
    if (r.kind != AirKind::Pore) continue;
    std::vector<int> cands;
    for (int o : pred[int(n)])
      if (primary[o] == int(n)) cands.push_back(o);
    if (!cands.empty()) {
      std::sort(cands.begin(), cands.end(), [&](int a, int b) {
        return old_volume(a) != old_volume(b) ? old_volume(a) > old_volume(b) : a < b;
      });
      const int keep = cands[0];
      ids[n] = keep;
      continued.insert(keep);
      if (cands.size() > 1) {
        PoreEvent e{time, PoreEventKind::Merge, keep, {}, ""};
        for (size_t q = 1; q < cands.size(); ++q) {
          TrackedPore& m = pores_[size_t(cands[q] - 1)];
          m.open = false;
          m.end_time = time;
          m.merged_into = keep;
          m.closure = "merged";
          pores_[size_t(keep - 1)].merged_from.push_back(m.id);
          e.others.push_back(m.id);
          continued.insert(m.id);
        }
        events_.push_back(e);
      }
    } else {
      TrackedPore p;
      p.id = next_id_++;
      p.birth_time = time;
      if (!pred[int(n)].empty()) {
        std::vector<int> from = pred[int(n)];
        std::sort(from.begin(), from.end(), [&](int a, int b) { return old_volume(a) > old_volume(b); });
        p.split_from = from[0];
        events_.push_back({time, PoreEventKind::Split, p.id, {from[0]}, ""});
      } else {
        events_.push_back({time, PoreEventKind::Birth, p.id, {}, ""});
      }
      pores_.push_back(p);
      ids[n] = p.id;
    }
  }
  // Closures: open pores of the previous snapshot that continue into nothing.
  for (int o : prev_open_) {
    if (continued.count(o)) continue;
    TrackedPore& p = pores_[size_t(o - 1)];
    p.open = false;
    p.end_time = time;
    const auto& into = old_into_air[o];
    auto cells_of = [&](AirKind k) { auto it = into.find(k); return it == into.end() ? Index(0) : it->second; };
    p.closure = cells_of(AirKind::Vented) > 0 ? "vented"
                : cells_of(AirKind::BelowResolution) > 0 ? "below_resolution"
                                                         : "filled";
    events_.push_back({time, PoreEventKind::Closure, o, {}, p.closure});
  }
  // Record samples and the new cell map.
  prev_open_.clear();
  for (size_t n = 0; n < nreg; ++n) {
    if (ids[n] < 0) continue;
    TrackedPore& p = pores_[size_t(ids[n] - 1)];
    p.open = true;
    PoreSample s{time, air.regions[n], equivalent_diameter(air.regions[n].volume, dimension_)};
    p.history.push_back(s);
    p.max_volume = std::max(p.max_volume, s.region.volume);
    prev_open_.push_back(p.id);
  }
  for (size_t c = 0; c < ncell; ++c) {
    const int l = air.label[c];
    prev_cell_id_[c] = l >= 0 ? ids[size_t(l)] : -1;
  }
  return ids;
}

}  // namespace ladle::analysis
