// SPDX-License-Identifier: MIT
#include "ladle/particles/particle_store.hpp"

#include <omp.h>

#include <algorithm>

namespace ladle {
namespace {
template <class T, class S>
void apply(std::vector<T>& field, const std::vector<std::uint32_t>& order, S& scratch,
           const ThreadPartition& partition) {
  // Called by every thread of the enclosing parallel region (or by one, outside one): one
  // resizes, all gather their share, one swaps; the barriers keep them in step.
#pragma omp single
  scratch.resize(field.size());
  const auto share = partition.range(order.size(), omp_get_thread_num(), omp_get_num_threads());
  for (size_t k = share.first; k < share.second; ++k) scratch[k] = field[order[k]];
#pragma omp barrier
#pragma omp single
  field.swap(scratch);
}
template <class T>
void remove_at(std::vector<T>& f, size_t i) {
  f[i] = f.back();
  f.pop_back();
}

/// The kept entries of `field` (keep[k] != 0), then `more`'s, in the order `by_id` gives.
template <class T>
void hold_field(std::vector<T>& field, const std::vector<std::uint8_t>& keep, const std::vector<T>& more,
                const std::vector<std::uint32_t>& by_id) {
  if (field.empty() && more.empty()) return;  // a field this run does not keep
  std::vector<T> joined;
  joined.reserve(by_id.size());
  for (size_t k = 0; k < field.size(); ++k)
    if (keep[k]) joined.push_back(field[k]);
  joined.insert(joined.end(), more.begin(), more.end());
  field.clear();
  for (std::uint32_t k : by_id) field.push_back(joined[k]);
  field.shrink_to_fit();
}

/// The order by id of the kept ids followed by `more`'s.
std::vector<std::uint32_t> order_by_id(const std::vector<std::uint32_t>& id, const std::vector<std::uint8_t>& keep,
                                       const std::vector<std::uint32_t>& more) {
  std::vector<std::uint32_t> joined;
  for (size_t k = 0; k < id.size(); ++k)
    if (keep[k]) joined.push_back(id[k]);
  joined.insert(joined.end(), more.begin(), more.end());
  std::vector<std::uint32_t> order(joined.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return joined[a] < joined[b]; });
  return order;
}
}  // namespace

void GhostParticles::hold(const std::vector<std::uint8_t>& keep, const GhostParticles& more) {
  const std::vector<std::uint32_t> by_id = order_by_id(id, keep, more.id);
  hold_field(x, keep, more.x, by_id);
  hold_field(detecting_point, keep, more.detecting_point, by_id);
  hold_field(normal, keep, more.normal, by_id);
  hold_field(id, keep, more.id, by_id);
}

void WallParticles::hold(const std::vector<std::uint8_t>& keep, const WallParticles& more) {
  const std::vector<std::uint32_t> by_id = order_by_id(id, keep, more.id);
  hold_field(x, keep, more.x, by_id);
  hold_field(area, keep, more.area, by_id);
  hold_field(id, keep, more.id, by_id);
}

void FluidParticles::resize(size_t n) {
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  v_half.resize(n, Vec3::Zero());
  a.resize(n, Vec3::Zero());
  rho.resize(n, 0.0);
  rho_half.resize(n, 0.0);
  drho.resize(n, 0.0);
  p.resize(n, 0.0);
  m.resize(n, 0.0);
  if (with_strain) strain.resize(n, {0, 0, 0, 0, 0, 0});
  id.resize(n, -1);
  if (with_enthalpy) {
    enthalpy.resize(n, 0.0);
    enthalpy_rate.resize(n, 0.0);
  }
  if (!copy.empty()) copy.resize(n, 0);
}

size_t FluidParticles::push(const Vec3& pos, const Vec3& vel, Real density, Real mass, std::int64_t pid) {
  size_t i = size();
  resize(i + 1);
  x[i] = pos;
  v[i] = vel;
  v_half[i] = vel;
  rho[i] = density;
  rho_half[i] = density;
  m[i] = mass;
  id[i] = pid;
  return i;
}

size_t FluidParticles::memory_bytes() const {
  size_t b = 0;
  for (auto* f : {&x, &v, &v_half, &a, &scratch_vec_}) b += f->capacity() * sizeof(Vec3);
  for (auto* f : {&rho, &rho_half, &drho, &p, &m, &enthalpy, &enthalpy_rate, &scratch_real_}) b += f->capacity() * sizeof(Real);
  b += strain.capacity() * sizeof(strain[0]);
  b += (id.capacity() + scratch_id_.capacity()) * sizeof(std::int64_t);
  b += copy.capacity() + scratch_copy_.capacity();
  return b;
}

void FluidParticles::shrink_to_fit() {
  for (auto* f : {&x, &v, &v_half, &a}) f->shrink_to_fit();
  for (auto* f : {&rho, &rho_half, &drho, &p, &m, &enthalpy, &enthalpy_rate}) f->shrink_to_fit();
  strain.shrink_to_fit();
  id.shrink_to_fit();
}

void FluidParticles::swap_remove(size_t i) {
  remove_at(x, i);
  remove_at(v, i);
  remove_at(v_half, i);
  remove_at(a, i);
  remove_at(rho, i);
  remove_at(rho_half, i);
  remove_at(drho, i);
  remove_at(p, i);
  remove_at(m, i);
  if (with_strain) remove_at(strain, i);
  remove_at(id, i);
  if (with_enthalpy) {
    remove_at(enthalpy, i);
    remove_at(enthalpy_rate, i);
  }
  if (!copy.empty()) remove_at(copy, i);
}

void FluidParticles::keep(const std::vector<std::uint8_t>& keep) {
  const size_t n = size();
  auto move = [&](auto& field, size_t to, size_t from) {
    if (field.size() == n) field[to] = field[from];
  };
  size_t out = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    if (out != i) std::apply([&](auto... field) { (move(this->*field, out, i), ...); }, fields());
    ++out;
  }
  copy.clear();
  resize(out);
}

size_t FluidParticles::append_from(const FluidParticles& from, size_t i) {
  const size_t k = size();
  resize(k + 1);
  auto take = [&](auto& to, const auto& source) {
    if (to.size() == k + 1 && i < source.size()) to[k] = source[i];
  };
  std::apply([&](auto... field) { (take(this->*field, from.*field), ...); }, fields());
  return k;
}

void FluidParticles::permute(const std::vector<std::uint32_t>& order, const ThreadPartition* partition) {
  const ThreadPartition equal_shares;
  const ThreadPartition& split = partition ? *partition : equal_shares;
  // The sort runs between the kick-drift and the predictor: the predictor reads x, v_half,
  // rho_half and the last step's a and drho, and recomputes v, rho and p, so those three (and
  // the strain, a rate) are not carried through the reorder.
  // One parallel region for all fields, and only for large sets: a gather is memory-bound
  // and a region costs a synchronisation (tens of microseconds with passive waits), which is
  // more than a few thousand particles' copy. At 67 500 particles (the 2D benchmark) the
  // serial permute was 3 % of one thread's step and the largest part that did not scale.
#pragma omp parallel if (order.size() > kParallelStream)
  {
    apply(x, order, scratch_vec_, split);
    apply(v_half, order, scratch_vec_, split);
    apply(a, order, scratch_vec_, split);
    apply(rho_half, order, scratch_real_, split);
    apply(drho, order, scratch_real_, split);
    apply(m, order, scratch_real_, split);
    apply(id, order, scratch_id_, split);
    if (with_enthalpy) {
      apply(enthalpy, order, scratch_real_, split);
      apply(enthalpy_rate, order, scratch_real_, split);
    }
    if (!copy.empty()) apply(copy, order, scratch_copy_, split);
  }
}

}  // namespace ladle
