// SPDX-License-Identifier: MIT
#include "ladle/analysis/fill_time.hpp"

#include <algorithm>
#include <cmath>

namespace ladle::analysis {

FillTimeField::FillTimeField(const CavityMask& mask)
    : time_(size_t(mask.n_cells()), std::numeric_limits<double>::quiet_NaN()) {}

void FillTimeField::add(double time, const std::vector<std::uint8_t>& wet) {
  for (size_t c = 0; c < time_.size() && c < wet.size(); ++c)
    if (wet[c] && std::isnan(time_[c])) time_[c] = time;
}

std::vector<LateRegion> last_to_fill(const CavityMask& mask, const std::vector<double>& fill_time,
                                     double fraction, std::vector<int>* labels) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> key;
  for (Index c = 0; c < mask.n_cells(); ++c)
    if (mask.inside[size_t(c)]) key.push_back(std::isnan(fill_time[size_t(c)]) ? inf : fill_time[size_t(c)]);
  std::vector<LateRegion> out;
  if (key.empty()) return out;
  const size_t take = std::max<size_t>(1, size_t(std::ceil(fraction * double(key.size()))));
  std::nth_element(key.begin(), key.begin() + long(key.size() - take), key.end());
  const double threshold = key[key.size() - take];
  std::vector<std::uint8_t> late(size_t(mask.n_cells()), 0);
  for (Index c = 0; c < mask.n_cells(); ++c) {
    if (!mask.inside[size_t(c)]) continue;
    const double t = std::isnan(fill_time[size_t(c)]) ? inf : fill_time[size_t(c)];
    late[size_t(c)] = t >= threshold ? 1 : 0;
  }
  int count = 0;
  std::vector<int> label = label_components(mask, late, &count);
  auto regions = measure_regions(mask, label, count);
  out.resize(size_t(count));
  for (int l = 0; l < count; ++l) {
    static_cast<Region&>(out[size_t(l)]) = regions[size_t(l)];
    out[size_t(l)].earliest_time = inf;
  }
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const int l = label[size_t(c)];
    if (l < 0) continue;
    const double t = fill_time[size_t(c)];
    if (std::isnan(t)) ++out[size_t(l)].never_filled_cells;
    else out[size_t(l)].earliest_time = std::min(out[size_t(l)].earliest_time, t);
  }
  for (auto& r : out)
    if (std::isinf(r.earliest_time)) r.earliest_time = std::numeric_limits<double>::quiet_NaN();
  // Largest first; relabel to match.
  std::vector<int> order(static_cast<size_t>(count));
  for (int l = 0; l < count; ++l) order[size_t(l)] = l;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return out[size_t(a)].cells > out[size_t(b)].cells; });
  std::vector<int> rank(static_cast<size_t>(count));
  std::vector<LateRegion> sorted;
  for (size_t q = 0; q < order.size(); ++q) {
    rank[size_t(order[q])] = int(q);
    sorted.push_back(out[size_t(order[q])]);
  }
  if (labels) {
    labels->assign(label.size(), -1);
    for (size_t c = 0; c < label.size(); ++c)
      if (label[c] >= 0) (*labels)[c] = rank[size_t(label[c])];
  }
  return sorted;
}

}  // namespace ladle::analysis
