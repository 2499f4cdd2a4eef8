// SPDX-License-Identifier: MIT
#include "ladle/particles/particle_store.hpp"

namespace ladle {
namespace {
template <class T, class S>
void apply(std::vector<T>& field, const std::vector<std::uint32_t>& order, S& scratch) {
  scratch.resize(field.size());
  for (size_t k = 0; k < order.size(); ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}
template <class T>
void remove_at(std::vector<T>& f, size_t i) {
  f[i] = f.back();
  f.pop_back();
}
}  // namespace

void FluidParticles::resize(size_t n) {
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  v_half.resize(n, Vec3::Zero());
  a.resize(n, Vec3::Zero());
  a_prev.resize(n, Vec3::Zero());
  rho.resize(n, 0.0);
  rho_half.resize(n, 0.0);
  drho.resize(n, 0.0);
  drho_prev.resize(n, 0.0);
  p.resize(n, 0.0);
  m.resize(n, 0.0);
  strain.resize(n, {0, 0, 0, 0, 0, 0});
  id.resize(n, -1);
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

void FluidParticles::swap_remove(size_t i) {
  remove_at(x, i);
  remove_at(v, i);
  remove_at(v_half, i);
  remove_at(a, i);
  remove_at(a_prev, i);
  remove_at(rho, i);
  remove_at(rho_half, i);
  remove_at(drho, i);
  remove_at(drho_prev, i);
  remove_at(p, i);
  remove_at(m, i);
  remove_at(strain, i);
  remove_at(id, i);
}

void FluidParticles::permute(const std::vector<std::uint32_t>& order) {
  apply(x, order, scratch_vec_);
  apply(v, order, scratch_vec_);
  apply(v_half, order, scratch_vec_);
  apply(a, order, scratch_vec_);
  apply(a_prev, order, scratch_vec_);
  apply(rho, order, scratch_real_);
  apply(rho_half, order, scratch_real_);
  apply(drho, order, scratch_real_);
  apply(drho_prev, order, scratch_real_);
  apply(p, order, scratch_real_);
  apply(m, order, scratch_real_);
  std::vector<std::array<Real, 6>> s(strain.size());
  for (size_t k = 0; k < order.size(); ++k) s[k] = strain[order[k]];
  strain.swap(s);
  std::vector<std::int64_t> ids(id.size());
  for (size_t k = 0; k < order.size(); ++k) ids[k] = id[order[k]];
  id.swap(ids);
}

}  // namespace ladle
