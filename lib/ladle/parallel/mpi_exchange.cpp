// SPDX-License-Identifier: MIT
#include "ladle/parallel/mpi_exchange.hpp"

#include <mpi.h>
#include <zoltan.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "ladle/domain/domain.hpp"

namespace ladle {
namespace {

constexpr double kFar = 1e308;  // the outer boxes reach to infinity

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}

struct RankBox {
  Vec3 lo = Vec3::Constant(-kFar), hi = Vec3::Constant(kFar);
  bool contains(const Vec3& x, int dim) const {
    for (int a = 0; a < dim; ++a)
      if (!(x[a] >= lo[a] && x[a] < hi[a])) return false;
    return true;
  }
  double distance2(const Vec3& x, int dim) const {
    double d2 = 0;
    for (int a = 0; a < dim; ++a) {
      const double d = std::max({lo[a] - x[a], 0.0, x[a] - hi[a]});
      d2 += d * d;
    }
    return d2;
  }
};

/// One particle's full state as doubles, for the halo and for migration (the id bit-cast).
constexpr int kFields = 3 + 3 + 3 + 3 + 1 + 1 + 1 + 1 + 1 + 1;  // x v v_half a rho rho_half drho p m id

void pack(const FluidParticles& f, size_t i, std::vector<double>& out) {
  const auto put3 = [&](const Vec3& v) { out.insert(out.end(), {v[0], v[1], v[2]}); };
  put3(f.x[i]);
  put3(f.v[i]);
  put3(f.v_half[i]);
  put3(f.a[i]);
  out.insert(out.end(), {f.rho[i], f.rho_half[i], f.drho[i], f.p[i], f.m[i], std::bit_cast<double>(f.id[i])});
}

void unpack(const double* in, FluidParticles& f) {
  const size_t i = f.push(Vec3(in[0], in[1], in[2]), Vec3(in[3], in[4], in[5]), in[12], in[16],
                          std::bit_cast<std::int64_t>(in[17]));
  f.v_half[i] = Vec3(in[6], in[7], in[8]);
  f.a[i] = Vec3(in[9], in[10], in[11]);
  f.rho_half[i] = in[13];
  f.drho[i] = in[14];
  f.p[i] = in[15];
}

/// Zoltan's view of the objects to bisect: points with weights.
struct ZoltanObjects {
  int dim = 3;
  std::vector<double> x;  // 3 per object
  std::vector<float> w;
};

int zoltan_count(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return int(static_cast<ZoltanObjects*>(data)->w.size());
}
void zoltan_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int wdim, float* w, int* ierr) {
  auto* o = static_cast<ZoltanObjects*>(data);
  for (size_t k = 0; k < o->w.size(); ++k) {
    gids[k] = ZOLTAN_ID_TYPE(k);  // global ids are not used: only the cuts are kept
    lids[k] = ZOLTAN_ID_TYPE(k);
    if (wdim > 0) w[k] = o->w[k];
  }
  *ierr = ZOLTAN_OK;
}
int zoltan_dim(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<ZoltanObjects*>(data)->dim;
}
void zoltan_geometry(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dim, double* out, int* ierr) {
  auto* o = static_cast<ZoltanObjects*>(data);
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < dim; ++a) out[dim * k + a] = o->x[3 * lids[k] + a];
  *ierr = ZOLTAN_OK;
}

/// A fixed particle's fields for the exchange after a new decomposition: a tag, then a
/// ghost's x, detecting point, normal and id, or a wall's x, area (NaN where not kept) and id.
constexpr double kGhostTag = 0, kWallTag = 1;
constexpr int kGhostFields = 1 + 3 + 3 + 3 + 1, kWallFields = 1 + 3 + 1 + 1;

void pack_ghost(const GhostParticles& g, size_t a, std::vector<double>& out) {
  const Vec3 &x = g.x[a], &d = g.detecting_point[a], &n = g.normal[a];
  out.insert(out.end(), {kGhostTag, x[0], x[1], x[2], d[0], d[1], d[2], n[0], n[1], n[2], double(g.id[a])});
}
void pack_wall(const WallParticles& w, size_t k, std::vector<double>& out) {
  const Vec3& x = w.x[k];
  const double area = w.area.empty() ? std::numeric_limits<double>::quiet_NaN() : w.area[k];
  out.insert(out.end(), {kWallTag, x[0], x[1], x[2], area, double(w.id[k])});
}
/// Appends the fixed particle at `in` to `g` or `w`; returns the fields it took.
int unpack_fixed(const double* in, GhostParticles& g, WallParticles& w) {
  if (in[0] == kGhostTag) {
    g.x.emplace_back(in[1], in[2], in[3]);
    g.detecting_point.emplace_back(in[4], in[5], in[6]);
    g.normal.emplace_back(in[7], in[8], in[9]);
    g.id.push_back(std::uint32_t(in[10]));
    return kGhostFields;
  }
  w.x.emplace_back(in[1], in[2], in[3]);
  if (!std::isnan(in[4])) w.area.push_back(in[4]);
  w.id.push_back(std::uint32_t(in[5]));
  return kWallFields;
}

/// A wet ghost's Shepard sum costs about a third of a fluid particle's step (docs/performance.md:
/// the ghost phase against the rates in the 3D benchmark); a dry one, a lookup.
constexpr float kGhostWork = 0.3f;
constexpr float kDryGhostWork = 0.01f;

}  // namespace

// ---- MpiSession ----

MpiSession::MpiSession(int& argc, char**& argv) {
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  float version = 0;
  if (Zoltan_Initialize(argc, argv, &version) != ZOLTAN_OK) throw std::runtime_error("Zoltan_Initialize failed");
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int MpiSession::lowest_rank_with(bool mine) const {
  int local = mine ? rank_ : ranks_, lowest = ranks_;
  MPI_Allreduce(&local, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return lowest;
}

void MpiSession::abort(int code) const {
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // not reached
}

// ---- MpiExchange ----

struct MpiExchange::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0, size = 1, dim = 3;
  double support = 0;  // 2h
  BalanceBy balance = BalanceBy::StepTime;
  double threshold = 0.1;
  int interval = 100;
  std::vector<RankBox> boxes;
  std::uint64_t version = 0;
  int steps_since_check = 0;
  // Work since the last comparison: the wall time between migrations, and the part of it
  // spent in the exchange's communication (where a rank waits for the slowest).
  double step_clock = -1, wall_since = 0, waiting_since = 0;
  // Statistics for run_summary.json.
  double halo_s = 0, migrate_s = 0, reduce_s = 0;
  mutable double gather_s = 0;  // snapshots and leaks to rank 0
  long long halo_copies = 0, owned_steps = 0;
  int decompositions = 0;
  mutable double reduce_clock = 0;
  // The fixed particles: false while this rank still holds the whole mold's (as built from the
  // mesh, until the first step), then those within fixed_reach of its box.
  bool fixed_partitioned = false;
  double fixed_reach = 0;  // 2 supports: every neighbour of a halo copy
  size_t fixed_held = 0, fixed_in_mold = 0;  // this rank's (at the last partition); the mold's
  // Scratch.
  std::vector<std::vector<double>> send;
  std::vector<double> sendbuf, recvbuf;
  std::vector<int> scount, rcount, sdispl, rdispl;

  /// One value reduced over the ranks; the time counts as waiting (the slowest rank sets it).
  double reduce(double local, MPI_Op op) {
    const double t0 = MPI_Wtime();
    double out = local;
    check(MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, op, comm), "MPI_Allreduce");
    const double spent = MPI_Wtime() - t0;
    reduce_s += spent;
    waiting_since += spent;
    return out;
  }

  int owner(const Vec3& x) const {
    for (int q = 0; q < size; ++q)
      if (boxes[size_t(q)].contains(x, dim)) return q;
    // Only a NaN position fails every box; keep it here for the instability guard to name.
    return rank;
  }

  /// Every rank's `n` in rank order, and where each rank's items start in the gathered whole.
  void counts_of_all(int n, std::vector<int>& counts, std::vector<int>& displ) const {
    counts.assign(size_t(size), 0);
    displ.assign(size_t(size), 0);
    check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm), "MPI_Allgather");
    for (int q = 1; q < size; ++q) displ[size_t(q)] = displ[size_t(q) - 1] + counts[size_t(q) - 1];
  }

  /// Sends send[q] to rank q (doubles), and fills recvbuf with what came, in rank order.
  void all_to_all() {
    scount.assign(size_t(size), 0);
    for (int q = 0; q < size; ++q) scount[size_t(q)] = int(send[size_t(q)].size());
    rcount.assign(size_t(size), 0);
    check(MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, comm), "MPI_Alltoall");
    sdispl.assign(size_t(size), 0);
    rdispl.assign(size_t(size), 0);
    for (int q = 1; q < size; ++q) {
      sdispl[size_t(q)] = sdispl[size_t(q) - 1] + scount[size_t(q) - 1];
      rdispl[size_t(q)] = rdispl[size_t(q) - 1] + rcount[size_t(q) - 1];
    }
    sendbuf.clear();
    for (auto& s : send) sendbuf.insert(sendbuf.end(), s.begin(), s.end());
    recvbuf.resize(size_t(rdispl.back() + rcount.back()));
    check(MPI_Alltoallv(sendbuf.data(), scount.data(), sdispl.data(), MPI_DOUBLE, recvbuf.data(), rcount.data(),
                        rdispl.data(), MPI_DOUBLE, comm),
          "MPI_Alltoallv");
  }

  /// Bisects the objects (this rank's share of the fluid and ghosts, weighted) into boxes.
  void bisect(const Domain& dm, const std::vector<std::uint8_t>* mine, float fluid_weight, float wet_ghost_weight) {
    ZoltanObjects o;
    o.dim = dim;
    const FluidParticles& f = dm.fluid;
    for (size_t i = 0; i < f.size(); ++i) {
      if (mine && !(*mine)[i]) continue;
      o.x.insert(o.x.end(), {f.x[i][0], f.x[i][1], f.x[i][2]});
      o.w.push_back(fluid_weight);
    }
    // A wet ghost costs its Shepard sum: the rank that owns its detecting point adds it with
    // `wet_ghost_weight`. Every ghost, wet or dry, adds a little (the rank that owns its place,
    // or, while every rank holds them all, each rank every size-th), so that an empty mold is
    // shared by its surface.
    const GhostParticles& g = dm.ghosts;
    for (size_t a = 0; a < g.size(); ++a) {
      const bool wet = wet_ghost_weight > 0 && g.active[a] && owner(g.detecting_point[a]) == rank;
      const bool share = fixed_partitioned ? owner(g.x[a]) == rank : a % size_t(size) == size_t(rank);
      if (!wet && !share) continue;
      o.x.insert(o.x.end(), {g.x[a][0], g.x[a][1], g.x[a][2]});
      o.w.push_back((wet ? wet_ghost_weight : 0.0f) + (share ? kDryGhostWork : 0.0f));
    }
    Zoltan_Struct* zz = Zoltan_Create(comm);
    Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
    Zoltan_Set_Param(zz, "LB_METHOD", "RCB");
    Zoltan_Set_Param(zz, "KEEP_CUTS", "1");
    Zoltan_Set_Param(zz, "RETURN_LISTS", "NONE");
    Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", "1");
    Zoltan_Set_Param(zz, "NUM_GID_ENTRIES", "1");
    Zoltan_Set_Param(zz, "NUM_LID_ENTRIES", "1");
    Zoltan_Set_Param(zz, "RCB_RECTILINEAR_BLOCKS", "0");
    Zoltan_Set_Num_Obj_Fn(zz, zoltan_count, &o);
    Zoltan_Set_Obj_List_Fn(zz, zoltan_list, &o);
    Zoltan_Set_Num_Geom_Fn(zz, zoltan_dim, &o);
    Zoltan_Set_Geom_Multi_Fn(zz, zoltan_geometry, &o);
    int changes = 0, ngid = 0, nlid = 0, nimp = 0, nexp = 0;
    ZOLTAN_ID_PTR igid = nullptr, ilid = nullptr, egid = nullptr, elid = nullptr;
    int *iproc = nullptr, *ipart = nullptr, *eproc = nullptr, *epart = nullptr;
    const int rc = Zoltan_LB_Partition(zz, &changes, &ngid, &nlid, &nimp, &igid, &ilid, &iproc, &ipart, &nexp, &egid,
                                       &elid, &eproc, &epart);
    Zoltan_LB_Free_Part(&igid, &ilid, &iproc, &ipart);
    Zoltan_LB_Free_Part(&egid, &elid, &eproc, &epart);
    if (rc != ZOLTAN_OK) {
      Zoltan_Destroy(&zz);
      throw std::runtime_error("Zoltan's recursive coordinate bisection failed (code " + std::to_string(rc) + ")");
    }
    boxes.assign(size_t(size), RankBox{});
    for (int q = 0; q < size; ++q) {
      int nd = 0;
      double lo[3], hi[3];
      Zoltan_RCB_Box(zz, q, &nd, &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]);
      for (int a = 0; a < dim; ++a) {
        boxes[size_t(q)].lo[a] = std::max(lo[a], -kFar);
        boxes[size_t(q)].hi[a] = std::min(hi[a], kFar);
      }
    }
    Zoltan_Destroy(&zz);
    ++version;
    ++decompositions;
  }

  /// Whether a rank with box `b` holds a fixed particle at x (a ghost: or its detecting point).
  bool holds(const RankBox& b, const Vec3& x) const { return b.distance2(x, dim) < fixed_reach * fixed_reach; }
  bool holds(const RankBox& b, const Vec3& x, const Vec3& detecting_point) const {
    return holds(b, x) || holds(b, detecting_point);
  }

  /// Keeps the fixed particles within reach of this rank's box; after a new decomposition
  /// (`old`: the boxes before it), each rank sends those whose place it owned to the ranks
  /// that reach them now and did not before, so that each rank ends with the fixed particles
  /// within reach of its new box, in the mesh's order (Domain::hold_fixed_particles), the same
  /// set whichever decompositions came before. Collective.
  void partition_fixed(Domain& dm, const std::vector<RankBox>* old) {
    const GhostParticles& g = dm.ghosts;
    const WallParticles& w = dm.walls;
    auto ghost_held = [&](const RankBox& b, size_t a) { return holds(b, g.x[a], g.detecting_point[a]); };
    auto wall_held = [&](const RankBox& b, size_t k) { return holds(b, w.x[k]); };
    const RankBox& mine = boxes[size_t(rank)];
    std::vector<std::uint8_t> keep_ghost(g.size()), keep_wall(w.size());
    for (size_t a = 0; a < g.size(); ++a) keep_ghost[a] = ghost_held(mine, a);
    for (size_t k = 0; k < w.size(); ++k) keep_wall[k] = wall_held(mine, k);
    GhostParticles more_ghosts;
    WallParticles more_walls;
    if (old) {  // else every rank still holds the whole mold's: nothing travels
      send.assign(size_t(size), {});
      // Each fixed particle whose place this rank owned goes to every rank that reaches it now
      // and did not before.
      auto route = [&](const std::vector<Vec3>& place, auto&& reaches, auto&& pack) {
        for (size_t k = 0; k < place.size(); ++k) {
          int owner_before = -1;
          for (int q = 0; q < size && owner_before < 0; ++q)
            if ((*old)[size_t(q)].contains(place[k], dim)) owner_before = q;
          if (owner_before != rank) continue;
          for (int q = 0; q < size; ++q)
            if (q != rank && reaches(boxes[size_t(q)], k) && !reaches((*old)[size_t(q)], k))
              pack(k, send[size_t(q)]);
        }
      };
      route(g.x, ghost_held, [&](size_t a, std::vector<double>& out) { pack_ghost(g, a, out); });
      route(w.x, wall_held, [&](size_t k, std::vector<double>& out) { pack_wall(w, k, out); });
      all_to_all();
      for (size_t k = 0; k < recvbuf.size();) k += size_t(unpack_fixed(&recvbuf[k], more_ghosts, more_walls));
    }
    dm.hold_fixed_particles(keep_ghost, keep_wall, more_ghosts, more_walls);
    fixed_partitioned = true;
    fixed_held = dm.ghosts.size() + dm.walls.size();
    fixed_in_mold = dm.mold_ghosts + dm.mold_walls;
  }

  /// Moves every own particle outside this rank's box to its owner.
  void send_leavers(FluidParticles& f) {
    send.assign(size_t(size), {});
    std::vector<std::uint8_t> keep(f.size(), 1);
    size_t leaving = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      const int q = owner(f.x[i]);
      if (q == rank) continue;
      pack(f, i, send[size_t(q)]);
      keep[i] = 0;
      ++leaving;
    }
    if (leaving) f.keep(keep);
    all_to_all();
    for (size_t k = 0; k < recvbuf.size(); k += kFields) unpack(&recvbuf[k], f);
  }

  /// This rank's measured work, or its particle count, against the mean; bisects again past
  /// the threshold. Collective.
  void maybe_rebalance(Domain& dm) {
    if (++steps_since_check < interval) return;
    steps_since_check = 0;
    const double work_time = std::max(wall_since - waiting_since, 1e-12);
    double wet = 0;
    for (size_t a = 0; a < dm.ghosts.size(); ++a) wet += dm.ghosts.active[a] && owner(dm.ghosts.detecting_point[a]) == rank;
    const double count = double(dm.fluid.size()) + kGhostWork * wet + kDryGhostWork * double(dm.mold_ghosts) / size;
    const double mine = balance == BalanceBy::StepTime ? work_time : count;
    const double rate = work_time / std::max(count, 1.0);  // s per unit of counted work here
    double local[2] = {mine, rate}, largest[2], total[2];
    MPI_Allreduce(local, largest, 2, MPI_DOUBLE, MPI_MAX, comm);
    MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, comm);
    wall_since = waiting_since = 0;
    if (largest[0] <= (1.0 + threshold) * total[0] / size) return;
    // By step time, a particle weighs what a unit of work costs on its rank against the mean
    // (a slow rank's particles weigh more, so it gets fewer); by count, one.
    const double mean_rate = total[1] / size;
    const double cost = balance == BalanceBy::StepTime && mean_rate > 0 ? rate / mean_rate : 1.0;
    const std::vector<RankBox> old = boxes;
    bisect(dm, nullptr, float(cost), float(cost) * kGhostWork);
    if (fixed_partitioned) partition_fixed(dm, &old);
    send_leavers(dm.fluid);
  }
};

MpiExchange::MpiExchange(const SolverSettings& s) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  check(MPI_Comm_dup(MPI_COMM_WORLD, &m.comm), "MPI_Comm_dup");
  MPI_Comm_rank(m.comm, &m.rank);
  MPI_Comm_size(m.comm, &m.size);
  m.dim = s.dimension;
  m.support = 2.0 * s.h;
  m.fixed_reach = 2.0 * m.support;
  m.balance = s.balance;
  m.threshold = s.rebalance_threshold;
  m.interval = s.rebalance_interval;
  m.boxes.assign(size_t(m.size), RankBox{});
}

MpiExchange::~MpiExchange() {
  if (impl_ && impl_->comm != MPI_COMM_NULL) MPI_Comm_free(&impl_->comm);
}

int MpiExchange::rank() const { return impl_->rank; }
int MpiExchange::ranks() const { return impl_->size; }
std::uint64_t MpiExchange::decomposition() const { return impl_->version; }
bool MpiExchange::owns(const Vec3& x) const { return impl_->owner(x) == impl_->rank; }

bool MpiExchange::sums_are_local(const Vec3& a, const Vec3& b) const {
  const Impl& m = *impl_;
  const double s2 = m.support * m.support;
  int near = 0;
  for (const RankBox& box : m.boxes) near += box.distance2(a, m.dim) < s2 || box.distance2(b, m.dim) < s2;
  return near <= 1;
}

bool MpiExchange::within_reach(const Vec3& x) const {
  const Impl& m = *impl_;
  return m.boxes[size_t(m.rank)].distance2(x, m.dim) < m.support * m.support;
}

/// Every rank built the whole Domain from the mesh: each adds every size-th fluid particle to
/// the bisection, then keeps those inside its box (no particle travels).
void MpiExchange::start(Domain& dm) {
  Impl& m = *impl_;
  if (m.fixed_partitioned) throw std::logic_error("MpiExchange::start: the ranks hold their parts already");
  FluidParticles& f = dm.fluid;
  std::vector<std::uint8_t> share(f.size(), 0);
  for (size_t i = size_t(m.rank); i < f.size(); i += size_t(m.size)) share[i] = 1;
  m.bisect(dm, &share, 1.0f, 0.0f);  // the ghosts are not wet yet
  std::vector<std::uint8_t> keep(f.size());
  for (size_t i = 0; i < f.size(); ++i) keep[i] = m.owner(f.x[i]) == m.rank;
  f.keep(keep);
  m.step_clock = MPI_Wtime();
}

void MpiExchange::exchange_halo(Domain& dm) {
  Impl& m = *impl_;
  const double t0 = MPI_Wtime();
  if (!m.fixed_partitioned) m.partition_fixed(dm, nullptr);  // the first step, or the first after a resume
  FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  const double s2 = m.support * m.support;
  m.send.assign(size_t(m.size), {});
  for (size_t i = 0; i < n; ++i)
    for (int q = 0; q < m.size; ++q)
      if (q != m.rank && m.boxes[size_t(q)].distance2(f.x[i], m.dim) < s2) pack(f, i, m.send[size_t(q)]);
  m.all_to_all();
  for (size_t k = 0; k < m.recvbuf.size(); k += kFields) unpack(&m.recvbuf[k], f);
  f.copy.assign(f.size(), 1);
  std::fill(f.copy.begin(), f.copy.begin() + std::ptrdiff_t(n), 0);
  m.halo_copies += (long long)(f.size() - n);
  m.owned_steps += (long long)n;
  const double spent = MPI_Wtime() - t0;
  m.halo_s += spent;
  m.waiting_since += spent;
}

void MpiExchange::migrate(Domain& dm) {
  Impl& m = *impl_;
  const double t0 = MPI_Wtime();
  FluidParticles& f = dm.fluid;
  if (!f.copy.empty()) {
    std::vector<std::uint8_t> keep(f.size());
    for (size_t i = 0; i < f.size(); ++i) keep[i] = !f.copy[i];
    f.keep(keep);
  }
  m.send_leavers(f);
  const double now = MPI_Wtime();
  m.waiting_since += now - t0;
  if (m.step_clock > 0) m.wall_since += now - m.step_clock;
  m.maybe_rebalance(dm);
  m.step_clock = MPI_Wtime();
  m.migrate_s += m.step_clock - t0;
}

double MpiExchange::min(double local) const { return impl_->reduce(local, MPI_MIN); }
double MpiExchange::max(double local) const { return impl_->reduce(local, MPI_MAX); }
double MpiExchange::sum(double local) const { return impl_->reduce(local, MPI_SUM); }

void MpiExchange::sum_in_place(std::vector<double>& values) const {
  const double t0 = MPI_Wtime();
  if (!values.empty())
    check(MPI_Allreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, impl_->comm),
          "MPI_Allreduce");
  impl_->reduce_s += MPI_Wtime() - t0;
  impl_->waiting_since += MPI_Wtime() - t0;
}

void MpiExchange::union_all(std::vector<std::uint32_t>& ids) const {
  const Impl& m = *impl_;
  const double t0 = MPI_Wtime();
  const int n = int(ids.size());
  std::vector<int> counts, displ;
  m.counts_of_all(n, counts, displ);
  std::vector<std::uint32_t> all(size_t(displ.back() + counts.back()));
  check(MPI_Allgatherv(ids.data(), n, MPI_UINT32_T, all.data(), counts.data(), displ.data(), MPI_UINT32_T, m.comm),
        "MPI_Allgatherv");
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  ids.swap(all);
  impl_->reduce_s += MPI_Wtime() - t0;
  impl_->waiting_since += MPI_Wtime() - t0;
}

void MpiExchange::gather_all(std::vector<Vec3>& points, std::vector<Real>& values) const {
  const Impl& m = *impl_;
  const double t0 = MPI_Wtime();
  const int n = int(points.size());
  std::vector<int> counts, displ;
  m.counts_of_all(n, counts, displ);
  const int total = displ.back() + counts.back();
  std::vector<Real> all_values(static_cast<size_t>(total));
  MPI_Allgatherv(values.data(), n, MPI_DOUBLE, all_values.data(), counts.data(), displ.data(), MPI_DOUBLE, m.comm);
  for (auto* v : {&counts, &displ})
    for (int& c : *v) c *= 3;
  std::vector<Vec3> all_points(static_cast<size_t>(total));
  // (A rank without fluid has no first point to take data() of.)
  auto doubles = [](std::vector<Vec3>& v) { return v.empty() ? nullptr : v.front().data(); };
  MPI_Allgatherv(doubles(points), 3 * n, MPI_DOUBLE, doubles(all_points), counts.data(), displ.data(), MPI_DOUBLE,
                 m.comm);
  points.swap(all_points);
  values.swap(all_values);
  impl_->reduce_s += MPI_Wtime() - t0;
  impl_->waiting_since += MPI_Wtime() - t0;
}

PointCloud MpiExchange::gather_to_root(const PointCloud& local) const {
  const Impl& m = *impl_;
  const double t0 = MPI_Wtime();
  const int n = int(local.points.size());
  std::vector<int> counts(size_t(m.size)), displ(size_t(m.size), 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, m.comm);
  for (int q = 1; q < m.size; ++q) displ[size_t(q)] = displ[size_t(q) - 1] + counts[size_t(q) - 1];
  const int total = m.rank == 0 ? displ.back() + counts.back() : 0;
  PointCloud out;
  if (m.rank == 0) out.metadata = local.metadata;
  auto gather = [&](const double* data, int width, std::vector<double>& into) {
    std::vector<int> c(counts), d(displ);
    for (int q = 0; q < m.size; ++q) {
      c[size_t(q)] *= width;
      d[size_t(q)] *= width;
    }
    into.resize(size_t(total) * size_t(width));
    MPI_Gatherv(data, n * width, MPI_DOUBLE, into.data(), c.data(), d.data(), MPI_DOUBLE, 0, m.comm);
  };
  std::vector<double> xyz;
  gather(local.points.empty() ? nullptr : local.points.data()->data(), 3, xyz);
  out.points.resize(size_t(total));
  for (int k = 0; k < total; ++k) out.points[size_t(k)] = Vec3(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
  for (const PointField& field : local.fields) {
    std::vector<double> values;
    gather(field.values.data(), field.components, values);
    if (m.rank != 0) continue;
    PointField& into = out.add_field(field.name, field.components, field.integer);
    into.values.swap(values);
  }
  m.gather_s += MPI_Wtime() - t0;
  return out;
}

std::vector<std::pair<std::string, double>> MpiExchange::summary() const {
  const Impl& m = *impl_;
  double seconds[4] = {m.halo_s, m.migrate_s, m.reduce_s, m.gather_s}, slowest[4];
  MPI_Allreduce(seconds, slowest, 4, MPI_DOUBLE, MPI_MAX, m.comm);
  double counts[3] = {double(m.halo_copies), double(m.owned_steps), double(m.fixed_held)}, totals[3];
  MPI_Allreduce(counts, totals, 3, MPI_DOUBLE, MPI_SUM, m.comm);
  const double held = double(m.fixed_held);
  double most = held;
  MPI_Allreduce(&held, &most, 1, MPI_DOUBLE, MPI_MAX, m.comm);
  const double in_mold = std::max(double(m.fixed_in_mold), 1.0);
  return {{"ranks", double(m.size)},
          {"halo_seconds", slowest[0]},
          {"migrate_seconds", slowest[1]},
          {"reduce_seconds", slowest[2]},
          {"gather_seconds", slowest[3]},
          {"halo_copies_per_own_particle", totals[1] > 0 ? totals[0] / totals[1] : 0.0},
          {"decompositions", double(m.decompositions)},
          // Ghosts and Type I walls a rank holds, as a share of the mold's (at the last decomposition).
          {"fixed_particles_held_largest_share", most / in_mold},
          {"fixed_particles_held_mean_share", totals[2] / m.size / in_mold}};
}

std::pair<Vec3, Vec3> MpiExchange::box(int q) const {
  const RankBox& b = impl_->boxes.at(size_t(q));
  return {b.lo, b.hi};
}

// The decomposition as one block (a string), so that a reader on another number of ranks
// can step over it (Simulation::read_state).
void MpiExchange::write_state(StateWriter& out) const {
  const Impl& m = *impl_;
  StateWriter block;
  block.put<std::int32_t>(m.size);
  for (const RankBox& b : m.boxes)
    for (int a = 0; a < 3; ++a) {
      block.put(b.lo[a]);
      block.put(b.hi[a]);
    }
  block.put<std::uint64_t>(m.version);
  block.put<std::int32_t>(m.steps_since_check);
  block.put<std::int32_t>(m.decompositions);
  out.put_string(block.bytes());
}

void MpiExchange::read_state(StateReader& in) {
  Impl& m = *impl_;
  StateReader block(in.get_string());
  const int written = block.get<std::int32_t>();
  if (written != m.size)
    throw StateFileError("written by " + std::to_string(written) + " ranks, resumed on " + std::to_string(m.size));
  for (RankBox& b : m.boxes)
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = block.get<double>();
      b.hi[a] = block.get<double>();
    }
  m.version = block.get<std::uint64_t>();
  m.steps_since_check = block.get<std::int32_t>();
  m.decompositions = block.get<std::int32_t>();
  if (!block.at_end()) throw StateFileError("unexpected bytes in the decomposition");
}

}  // namespace ladle
