#include "core/engine/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/engine/laws/laws.hpp"
#include "core/engine/threads.hpp"

namespace dem {

namespace {

template <int Dim>
LaneVec<double, Dim> lane(const typename DimTraits<Dim>::Vec& v) {
  LaneVec<double, Dim> r;
  for (int a = 0; a < Dim; ++a) r[a] = v[a];
  return r;
}
template <int Dim>
LaneOmega<double, Dim> lane_omega(const typename DimTraits<Dim>::Omega& w) {
  if constexpr (Dim == 3) return lane<3>(w);
  else return {{w}};
}
template <int Dim>
typename DimTraits<Dim>::Vec vec(const LaneVec<double, Dim>& v) {
  typename DimTraits<Dim>::Vec r;
  for (int a = 0; a < Dim; ++a) r[a] = v[a];
  return r;
}
template <int Dim>
typename DimTraits<Dim>::Omega omega(const LaneOmega<double, Dim>& w) {
  if constexpr (Dim == 3) return vec<3>(w);
  else return w[0];
}

}  // namespace

static_assert(sizeof(LawCoefficients<double>) == LawCoefficients<double>::size * sizeof(double),
              "the law pass reads the coefficient table as an array of doubles");

template <int Dim>
ContactForces<Dim>::ContactForces(const InteractionTable& table, std::size_t prefetch_from_bytes, SimdIsa isa)
    : n_species_(table.n_species()),
      law_(table.law()),
      prefetch_from_bytes_(prefetch_from_bytes),
      isa_(isa),
      lanes_(simd_lanes(isa)),
      narrow_(isa == SimdIsa::avx512 ? narrow_phase_avx512<Dim>() : nullptr) {
  coeff_.resize(n_species_ * n_species_);
  for (int a = 0; a < n_species_; ++a)
    for (int b = 0; b < n_species_; ++b) {
      coeff_[a * n_species_ + b] = make_coefficients(law_, table.material(a), table.material(b), table.pair(a, b),
                                                     table.mass_damping_time());
      if (table.pair(a, b).rolling_friction > 0.0) features_ |= rolling_resistance;
      if (table.pair(a, b).tangential_damping > 0.0) features_ |= tangential_damping;
    }
  if (table.mass_damping_time() > 0.0) features_ |= mass_velocity_damping;
  law_pass_ = law_pass<Dim>(isa_, law_, features_);
}

template <int Dim>
void ContactForces<Dim>::Scratch::reserve(std::size_t n) {
  if (contact_e.size() >= n) return;
  contact_i.resize(n);
  contact_j.resize(n);
  contact_e.resize(n);
  stale.resize(n);
  overlap.resize(n);
  d_min.resize(n);
  for (auto& d : dx) d.resize(n);
  for (auto& d : force) d.resize(n);
  for (auto& d : lever_i) d.resize(n);
  for (auto& d : lever_j) d.resize(n);
  for (auto& d : rolling) d.resize(n);
}

template <int Dim>
template <bool Prefetch>
std::size_t ContactForces<Dim>::touching_pairs(const Particles<Dim>& p, NeighborList<Dim>& list, std::size_t c0,
                                               std::size_t c1, std::size_t i_end, Scratch& scratch) const {
  // A branch-free distance test over the list entries collects the touching
  // pairs (about half of the entries, with their separation) and the stale
  // springs of pairs that came apart. With `Prefetch`, neighbours are
  // prefetched: the next chunk's positions while this chunk is tested, the
  // touching neighbours' velocities, masses and forces during the test. In
  // a box far larger than the cache the neighbours of a particle lie in
  // several distant streams of each array, which the hardware prefetcher
  // does not follow.
  int* const ci = scratch.contact_i.data();
  int* const cj = scratch.contact_j.data();
  std::size_t* const ce = scratch.contact_e.data();
  std::size_t* const stale = scratch.stale.data();
  std::array<double*, Dim> cdx;
  for (int a = 0; a < Dim; ++a) cdx[a] = scratch.dx[a].data();
  std::size_t n_c = 0, n_s = 0;
  if constexpr (Prefetch) {  // the next chunk's neighbours: on their way while this chunk is worked on
    const std::size_t c2 = std::min(i_end, c1 + (c1 - c0));
    for (std::size_t e = list.begin(c1), e2 = list.begin(c2); e < e2; ++e) {
      const int j = list.neighbor(e);
      __builtin_prefetch(&p.x[j]);
      __builtin_prefetch(&p.radius[j]);
    }
  }
  for (std::size_t i = c0; i < c1; ++i) {
    const Vec xi = p.x[i];
    const double ri = p.radius[i];
    const std::size_t e_end = list.end(i);  // not reloaded after the stores below
    for (std::size_t e = list.begin(i); e < e_end; ++e) {
      const int j = list.neighbor(e);
      const Vec dx = xi - p.x[j] - list.shift(e);
      const double rsum = ri + p.radius[j];
      const std::size_t touch = dx.squaredNorm() < rsum * rsum ? 1 : 0;
      const std::size_t loaded = list.held(e);
      ci[n_c] = static_cast<int>(i);
      cj[n_c] = j;
      ce[n_c] = e;
      for (int a = 0; a < Dim; ++a) cdx[a][n_c] = dx[a];
      if constexpr (Prefetch) {  // what the contact law reads and writes of a touching neighbour
        const int jt = touch ? j : static_cast<int>(i);  // no branch
        __builtin_prefetch(&motion_[static_cast<std::size_t>(jt) * LawPassArgs<Dim>::motion_stride]);
        __builtin_prefetch(&p.species[jt]);
        __builtin_prefetch(&p.f[jt], 1);
        __builtin_prefetch(&p.torque[jt], 1);
      }
      n_c += touch;
      stale[n_s] = e;
      n_s += loaded & (touch ^ 1);  // no short-circuit: no branch
    }
  }
  clear_stale(list, scratch, n_s);
  return n_c;
}

template <int Dim>
void ContactForces<Dim>::clear_stale(NeighborList<Dim>& list, const Scratch& scratch, std::size_t n_stale) {
  for (std::size_t k = 0; k < n_stale; ++k) {  // apart: no history
    list.spring(scratch.stale[k]).setZero();
    list.held(scratch.stale[k]) = 0;
  }
}

template <int Dim>
std::size_t ContactForces<Dim>::touching_pairs_vector(NeighborList<Dim>& list, std::size_t c0, std::size_t c1,
                                                      Scratch& scratch) const {
  NarrowPhaseArgs<Dim> a;
  a.position = position_.data();
  a.offsets = list.offsets_data();
  a.neighbors = list.neighbors_data();
  a.owners = list.owners_data();
  a.images = list.images_data();
  a.held = list.held_data();
  a.shift_table = shift_table_.data();
  a.c0 = c0, a.c1 = c1;
  a.contact_i = scratch.contact_i.data();
  a.contact_j = scratch.contact_j.data();
  a.contact_e = scratch.contact_e.data();
  for (int d = 0; d < Dim; ++d) a.dx[d] = scratch.dx[d].data();
  a.stale = scratch.stale.data();
  const std::size_t n_c = narrow_(a);
  clear_stale(list, scratch, a.n_stale);
  return n_c;
}

template <int Dim>
void ContactForces<Dim>::scatter(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t n_c, std::size_t i_end,
                                 Scratch& scratch, ContactStats& st) const {
  // One flat loop over the contacts, in pair order: a particle has one or
  // two contacts on average, so a loop per particle (its force held in
  // registers over its run) costs a mispredicted exit per particle, more
  // than the reloads it saves (docs/engine-speed.md). The law pass gave the
  // levers r n x F, so no radius is read here. Component by component
  // through plain pointers: Eigen temporaries of the levers are spilled as
  // two 8-byte stores read back by one 16-byte load, which the store
  // buffer cannot forward (a stall per contact).
  constexpr int W = Dim == 3 ? 3 : 1;  // components of a torque
  const bool rolling = (features_ & rolling_resistance) != 0;
  double* const __restrict f = p.f.data()->data();
  double* const __restrict torque = reinterpret_cast<double*>(p.torque.data());
  const int* const __restrict ci = scratch.contact_i.data();
  const int* const __restrict cj = scratch.contact_j.data();
  const std::size_t* const __restrict ce = scratch.contact_e.data();
  std::uint8_t* const __restrict held = list.held_data();
  const double* const __restrict overlap = scratch.overlap.data();
  const double* const __restrict d_min = scratch.d_min.data();
  std::array<const double* __restrict, Dim> force;
  for (int a = 0; a < Dim; ++a) force[a] = scratch.force[a].data();
  std::array<const double* __restrict, W> lever_i, lever_j, roll;
  for (int a = 0; a < W; ++a) {
    lever_i[a] = scratch.lever_i[a].data();
    lever_j[a] = scratch.lever_j[a].data();
    roll[a] = scratch.rolling[a].data();
  }
  for (std::size_t k = 0; k < n_c; ++k) {
    const std::size_t i = static_cast<std::size_t>(ci[k]);
    const int j = cj[k];
    held[ce[k]] = 1;
    double fk[Dim], ti[W], tj[W];  // the force on i; the torques on i and j
    for (int a = 0; a < Dim; ++a) fk[a] = force[a][k];
    for (int a = 0; a < W; ++a) {
      if (rolling) {
        ti[a] = roll[a][k] - lever_i[a][k];
        tj[a] = -(roll[a][k] + lever_j[a][k]);
      } else {
        ti[a] = -lever_i[a][k];
        tj[a] = -lever_j[a][k];
      }
    }
    for (int a = 0; a < Dim; ++a) f[i * Dim + a] += fk[a];
    for (int a = 0; a < W; ++a) torque[i * W + a] += ti[a];
    if (static_cast<std::size_t>(j) < i_end) [[likely]] {  // j > i: in this range unless beyond its end
      for (int a = 0; a < Dim; ++a) f[static_cast<std::size_t>(j) * Dim + a] -= fk[a];
      for (int a = 0; a < W; ++a) torque[static_cast<std::size_t>(j) * W + a] += tj[a];
    } else {
      Remote r{j, Vec(), Omega()};
      for (int a = 0; a < Dim; ++a) r.f[a] = -fk[a];
      if constexpr (Dim == 3)
        for (int a = 0; a < 3; ++a) r.t[a] = tj[a];
      else
        r.t = tj[0];
      scratch.remote.push_back(r);
    }
    if (overlap[k] > st.max_overlap * d_min[k]) [[unlikely]] {
      st.max_overlap = overlap[k] / d_min[k];
      st.i = static_cast<int>(i);
      st.j = j;
    }
  }
}

template <int Dim>
void ContactForces<Dim>::pair_forces(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t i_begin,
                                     std::size_t i_end, double dt, bool prefetch, Scratch& scratch,
                                     ContactStats& out) const {
  ContactStats st;  // local: the threads' results share a cache line
  // Per chunk of particles: the narrow phase collects the touching pairs,
  // the law pass (vector lanes) computes their forces, the scatter adds
  // them to the particles in pair order.
  constexpr std::size_t chunk = 64;
  LawPassArgs<Dim> args;
  args.motion = motion_.data();
  args.species = p.species.data();
  args.coefficients = &coeff_.data()->k_n;
  args.n_species = n_species_;
  args.dt = dt;
  args.springs = list.n_entries() > 0 ? list.spring(0).data() : nullptr;
  for (std::size_t c0 = i_begin; c0 < i_end; c0 += chunk) {
    const std::size_t c1 = std::min(i_end, c0 + chunk);
    scratch.reserve(list.begin(c1) - list.begin(c0) + max_lanes);  // + padding lanes
    const std::size_t n_c = prefetch  ? touching_pairs<true>(p, list, c0, c1, i_end, scratch)
                            : narrow_ ? touching_pairs_vector(list, c0, c1, scratch)
                                      : touching_pairs<false>(p, list, c0, c1, i_end, scratch);
    st.n_contacts += n_c;
    if (n_c == 0) continue;
    // Padding lanes repeat the last contact; their forces are not used.
    std::size_t n_padded = n_c;
    for (; n_padded % lanes_ != 0; ++n_padded) {
      scratch.contact_i[n_padded] = scratch.contact_i[n_c - 1];
      scratch.contact_j[n_padded] = scratch.contact_j[n_c - 1];
      scratch.contact_e[n_padded] = scratch.contact_e[n_c - 1];
      for (int a = 0; a < Dim; ++a) scratch.dx[a][n_padded] = scratch.dx[a][n_c - 1];
    }
    args.n = n_c;
    args.i = scratch.contact_i.data();
    args.j = scratch.contact_j.data();
    args.entry = scratch.contact_e.data();
    for (int a = 0; a < Dim; ++a) {
      args.dx[a] = scratch.dx[a].data();
      args.force[a] = scratch.force[a].data();
    }
    for (std::size_t a = 0; a < args.lever_i.size(); ++a) {
      args.lever_i[a] = scratch.lever_i[a].data();
      args.lever_j[a] = scratch.lever_j[a].data();
      args.rolling[a] = scratch.rolling[a].data();
    }
    args.overlap = scratch.overlap.data();
    args.d_min = scratch.d_min.data();
    law_pass_(args);
    scatter(p, list, n_c, i_end, scratch, st);
  }
  out = st;
}

template <int Dim>
void ContactForces<Dim>::write_records(const Particles<Dim>& p, std::size_t i_begin, std::size_t i_end,
                                       bool positions, bool motion_written) {
  if (positions) {
    constexpr int S = NarrowPhaseArgs<Dim>::position_stride;
    for (std::size_t i = i_begin; i < i_end; ++i) {
      double* const r = &position_[i * S];
      for (int a = 0; a < Dim; ++a) r[a] = p.x[i][a];
      r[Dim] = p.radius[i];
      for (int s = Dim + 1; s < S; ++s) r[s] = 0.0;
    }
  }
  if (motion_written) return;
  for (std::size_t i = i_begin; i < i_end; ++i) {
    const double* w;
    if constexpr (Dim == 3) w = p.w[i].data();
    else w = &p.w[i];
    MotionRecord<Dim>::write(&motion_[i * MotionRecord<Dim>::stride], p.v[i].data(), w, p.radius[i],
                             p.inv_mass[i]);
  }
}

template <int Dim>
void ContactForces<Dim>::prefetch_reach(const NeighborList<Dim>& list, std::size_t i_begin, std::size_t i_end,
                                        bool positions, Scratch& scratch) const {
  // The particles reached: the neighbours past the range's end of its
  // last owners (in the spatial order only the owners of the range's last
  // layers reach past it), each once; found again for a new list or range.
  if (i_end <= i_begin) return;
  if (scratch.reach_build != list.n_builds() || scratch.reach_from != i_end) {
    constexpr std::size_t owners = 1024;
    const int* const j = list.neighbors_data();
    const std::size_t from = i_end > i_begin + owners ? i_end - owners : i_begin;
    std::size_t last = i_end;
    for (std::size_t i = from; i < i_end; ++i)
      if (list.end(i) > list.begin(i)) last = std::max(last, static_cast<std::size_t>(j[list.end(i) - 1]) + 1);
    scratch.reached.assign(last - i_end, 0);
    scratch.reach.clear();
    for (std::size_t e = list.begin(from); e < list.end(i_end - 1); ++e) {
      const std::size_t k = static_cast<std::size_t>(j[e]);
      if (k >= i_end && !scratch.reached[k - i_end]) {
        scratch.reached[k - i_end] = 1;
        scratch.reach.push_back(j[e]);
      }
    }
    scratch.reach_from = i_end;
    scratch.reach_build = list.n_builds();
  }
  for (const int k : scratch.reach) {
    __builtin_prefetch(&motion_[static_cast<std::size_t>(k) * MotionRecord<Dim>::stride], 0, 3);
    if (positions) __builtin_prefetch(&position_[static_cast<std::size_t>(k) * NarrowPhaseArgs<Dim>::position_stride], 0, 3);
  }
}

template <int Dim>
ContactStats ContactForces<Dim>::compute(Particles<Dim>& p, NeighborList<Dim>& list,
                                         const std::vector<PlaneWall>& walls, double dt, bool motion_written) {
  const std::size_t n = p.size();
  const int n_threads = threads_for(n);
  ContactStats stats;
  auto& per_thread = per_thread_;  // members: no allocation per step
  per_thread.assign(n_threads, ContactStats{});
  // Each thread takes a range of particles holding an equal share of the
  // list entries (a function of the list and the thread count only) and adds
  // straight into the forces of its own range; contributions to particles of
  // a later range are queued and added after the pass, queue by queue in
  // thread order: deterministic.
  scratch_.resize(n_threads);
  auto& split = split_;
  split.assign(n_threads + 1, n);
  split[0] = 0;
  for (int t = 1; t < n_threads; ++t) {
    const std::size_t target = list.n_entries() * t / n_threads;
    std::size_t lo = split[t - 1], hi = n;  // first i with begin(i) >= target
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (list.begin(mid) < target) lo = mid + 1;
      else hi = mid;
    }
    split[t] = lo;
  }
  const bool prefetch = p.memory_bytes() + list.memory_bytes() >= prefetch_from_bytes_;
  if (!motion_written) motion_.resize(n * MotionRecord<Dim>::stride);
  else if (motion_.size() != n * MotionRecord<Dim>::stride)
    throw std::logic_error("ContactForces::compute: motion records written for another particle count");
  if (narrow_ && !prefetch) {  // the prefetching narrow phase reads the particles
    position_.resize(n * NarrowPhaseArgs<Dim>::position_stride);
    for (int code = 0; code < 27; ++code)
      for (int a = 0; a < Dim; ++a) shift_table_[a * 32 + code] = list.image_shift(code)[a];
  }
  parallel_region(n_threads, [&] {
    const int tid = omp_get_thread_num();
    const std::size_t b = split[tid], e = split[tid + 1];
    write_records(p, b, e, narrow_ && !prefetch, motion_written);
    if (n_threads > 1) {
#pragma omp barrier
    }
    scratch_[tid].remote.clear();
    if (n_threads > 1 && tid + 1 < n_threads && !prefetch)
      prefetch_reach(list, b, e, narrow_ != nullptr, scratch_[tid]);
    pair_forces(p, list, b, e, dt, prefetch, scratch_[tid], per_thread[tid]);
    if (n_threads > 1) {
#pragma omp barrier
      for (int k = 0; k < n_threads; ++k)
        for (const Remote& r : scratch_[k].remote)
          if (static_cast<std::size_t>(r.j) >= b && static_cast<std::size_t>(r.j) < e) {
            p.f[r.j] += r.f;
            p.torque[r.j] += r.t;
          }
    }
  });
  for (int k = 0; k < n_threads; ++k) {
    stats.n_contacts += per_thread[k].n_contacts;
    if (per_thread[k].max_overlap > stats.max_overlap) {
      stats.max_overlap = per_thread[k].max_overlap;
      stats.i = per_thread[k].i;
      stats.j = per_thread[k].j;
    }
  }
  wall_forces(p, walls, dt, stats);
  return stats;
}

template <int Dim>
void ContactForces<Dim>::wall_forces(Particles<Dim>& p, const std::vector<PlaneWall>& walls, double dt,
                                     ContactStats& stats) {
  using Traits = DimTraits<Dim>;
  const std::size_t n = p.size();
  // Each particle against each plane, its spring kept per wall.
  wall_xi_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const PlaneWall& wall = walls[w];
    auto& springs = wall_xi_[w];
    springs.resize(n, Vec::Zero());
    Vec nrm = Vec::Zero();
    nrm[wall.axis] = wall.normal_sign;
    // The deepest overlap and its particle, per thread, merged in thread
    // order (the lowest index wins a tie): deterministic, no second pass.
    const int n_threads = threads_for(n);
    auto& local = per_thread_;  // the pair pass's, merged before: no allocation per step
    local.assign(n_threads, ContactStats{});
    with_law(law_, features_, [&]<class Law, int Features>() {
      parallel_region(n_threads, [&] {
        ContactStats& mine = local[omp_get_thread_num()];
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
          if (p.fixed[i]) continue;
          const double ri = p.radius[i];
          const double gap = wall.normal_sign * (p.x[i][wall.axis] - wall.position);
          if (gap >= ri) {
            springs[i].setZero();
            continue;
          }
          const double overlap = ri - gap;
          const Vec v_rel = p.v[i] - Traits::cross(Omega(ri * p.w[i]), nrm);
          LaneVec<double, Dim> xi = lane<Dim>(springs[i]);
          const ContactForce<double, Dim> cf = contact_force<Law, Features>(
              coeff_[p.species[i] * n_species_ + wall.species], overlap, lane<Dim>(nrm), lane<Dim>(v_rel),
              lane_omega<Dim>(p.w[i]), ri, 1.0 / p.inv_mass[i], dt, xi);
          springs[i] = vec<Dim>(xi);
          const Vec force = vec<Dim>(cf.force);
          p.f[i] += force;
          p.torque[i] -= ri * Traits::cross(nrm, force);
          if constexpr ((Features & rolling_resistance) != 0) p.torque[i] += omega<Dim>(cf.rolling);
          ++mine.n_contacts;
          if (overlap / (2.0 * ri) > mine.max_overlap) {
            mine.max_overlap = overlap / (2.0 * ri);
            mine.i = static_cast<int>(i);
          }
        }
      });
    });
    std::size_t contacts = 0;
    double max_overlap = 0.0;
    int worst = -1;
    for (const ContactStats& t : local) {
      contacts += t.n_contacts;
      if (t.max_overlap > max_overlap) max_overlap = t.max_overlap, worst = t.i;
    }
    stats.n_contacts += contacts;
    if (max_overlap > stats.max_overlap) {
      stats.max_overlap = max_overlap;
      stats.i = worst;
      stats.j = -1 - static_cast<int>(w);
    }
  }
}

template <int Dim>
double ContactForces<Dim>::elastic_energy(const Particles<Dim>& p, const NeighborList<Dim>& list,
                                          const std::vector<PlaneWall>& walls) const {
  return with_law(law_, 0, [&]<class Law, int>() {
    double energy = 0.0;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
        const int j = list.neighbor(e);
        const double rsum = p.radius[i] + p.radius[j];
        const double r = (p.x[i] - p.x[j] - list.shift(e)).norm();
        if (r >= rsum) continue;
        const double r_eff = p.radius[i] * p.radius[j] / rsum;
        energy += contact_energy<Law>(coeff_[p.species[i] * n_species_ + p.species[j]], rsum - r, r_eff,
                                      list.spring(e).squaredNorm());
      }
    for (std::size_t w = 0; w < walls.size() && w < wall_xi_.size(); ++w)
      for (std::size_t i = 0; i < n; ++i) {
        const double overlap =
            p.radius[i] - walls[w].normal_sign * (p.x[i][walls[w].axis] - walls[w].position);
        if (p.fixed[i] || overlap <= 0.0) continue;
        energy += contact_energy<Law>(coeff_[p.species[i] * n_species_ + walls[w].species], overlap, p.radius[i],
                                      wall_xi_[w][i].squaredNorm());
      }
    return energy;
  });
}

template <int Dim>
void ContactForces<Dim>::contacts(const Particles<Dim>& p, const NeighborList<Dim>& list,
                                  const std::vector<PlaneWall>& walls, double dt,
                                  std::vector<ContactSample<Dim>>& out) const {
  using Traits = DimTraits<Dim>;
  out.clear();
  const std::size_t n = p.size();
  // The velocities the pass saw (before the last half kick).
  auto v_half = [&](std::size_t i) { return Vec(p.v[i] - (0.5 * dt * p.inv_mass[i]) * p.f[i]); };
  auto w_half = [&](std::size_t i) { return Omega(p.w[i] - (0.5 * dt * p.inv_inertia[i]) * p.torque[i]); };
  with_law(law_, features_ & mass_velocity_damping, [&]<class Law, int Features>() {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
        const int j = list.neighbor(e);
        const double ri = p.radius[i], rj = p.radius[j];
        const Vec dx = p.x[i] - p.x[j] - list.shift(e);
        const double r = sqrt_nonneg(dx.squaredNorm());
        if (r >= ri + rj) continue;
        const Vec nrm = dx * (1.0 / r);
        const Vec v_rel = v_half(i) - v_half(j) - Traits::cross(Omega(ri * w_half(i) + rj * w_half(j)), nrm);
        const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
        const LaneVec<double, Dim> f =
            spring_force<Law, Features, Dim>(coeff_[p.species[i] * n_species_ + p.species[j]], ri + rj - r, lane<Dim>(nrm),
                                   lane<Dim>(v_rel), ri * rj / (ri + rj), m_eff, lane<Dim>(list.spring(e)));
        out.push_back({i, j, vec<Dim>(f), dx});
      }
    for (std::size_t wi = 0; wi < walls.size() && wi < wall_xi_.size(); ++wi) {
      const PlaneWall& wall = walls[wi];
      Vec nrm = Vec::Zero();
      nrm[wall.axis] = wall.normal_sign;
      for (std::size_t i = 0; i < n && i < wall_xi_[wi].size(); ++i) {
        const double ri = p.radius[i];
        const double gap = wall.normal_sign * (p.x[i][wall.axis] - wall.position);
        if (p.fixed[i] || gap >= ri) continue;
        const Vec v_rel = v_half(i) - Traits::cross(Omega(ri * w_half(i)), nrm);
        const LaneVec<double, Dim> f =
            spring_force<Law, Features, Dim>(coeff_[p.species[i] * n_species_ + wall.species], ri - gap, lane<Dim>(nrm),
                                   lane<Dim>(v_rel), ri, 1.0 / p.inv_mass[i], lane<Dim>(wall_xi_[wi][i]));
        out.push_back({i, -1 - static_cast<int>(wi), vec<Dim>(f), gap * nrm});
      }
    }
  });
}

template class ContactForces<2>;
template class ContactForces<3>;

}  // namespace dem
