#include "core/engine/threads.hpp"
#include "core/engine/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem {

template <int Dim>
ContactForces<Dim>::ContactForces(const InteractionTable& table, std::size_t prefetch_from_bytes)
    : n_species_(table.n_species()), prefetch_from_bytes_(prefetch_from_bytes) {
  coeff_.resize(n_species_ * n_species_);
  for (int a = 0; a < n_species_; ++a)
    for (int b = 0; b < n_species_; ++b)
      coeff_[a * n_species_ + b] =
          HertzMindlinPair::make(table.material(a), table.material(b), table.pair(a, b));
  for (const HertzMindlinPair& c : coeff_) tangential_damping_ = tangential_damping_ || c.tangential_damping > 0.0;
}

namespace {

#if defined(__SSE2__)
/// Two doubles, one per contact: the contact law on two contacts at once.
using D2 = __m128d;

inline D2 both(double a) { return _mm_set1_pd(a); }
inline D2 lanes(double a0, double a1) { return _mm_set_pd(a1, a0); }
inline double lane0(D2 a) { return _mm_cvtsd_f64(a); }
inline double lane1(D2 a) { return _mm_cvtsd_f64(_mm_unpackhi_pd(a, a)); }
/// a where `mask`, else b.
inline D2 select(D2 mask, D2 a, D2 b) { return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b)); }

/// N components, each a pair of lanes.
template <int N>
struct Pack {
  D2 c[N];
  D2& operator[](int k) { return c[k]; }
  const D2& operator[](int k) const { return c[k]; }
  static constexpr int size() { return N; }
};
template <int Dim>
using V2 = Pack<Dim>;
template <int Dim>
using W2 = Pack<Dim == 3 ? 3 : 1>;

template <int Dim>
inline D2 dot(const V2<Dim>& a, const V2<Dim>& b) {
  D2 s = a[0] * b[0];
  for (int k = 1; k < Dim; ++k) s = s + a[k] * b[k];
  return s;
}
/// omega x r (2D: omega along z).
template <int Dim>
inline V2<Dim> cross_wr(const W2<Dim>& w, const V2<Dim>& r) {
  if constexpr (Dim == 3)
    return {{w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]}};
  else
    return {{-(w[0] * r[1]), w[0] * r[0]}};
}
/// r x f (2D: its z component).
template <int Dim>
inline W2<Dim> cross_rf(const V2<Dim>& r, const V2<Dim>& f) {
  if constexpr (Dim == 3)
    return {{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]}};
  else
    return {{r[0] * f[1] - r[1] * f[0]}};
}
template <int Dim, class T>
inline V2<Dim> gather(const T& a0, const T& a1) {
  V2<Dim> out;
  for (int k = 0; k < Dim; ++k) out[k] = lanes(a0[k], a1[k]);
  return out;
}
template <int Dim, class T>
inline W2<Dim> gather_w(const T& a0, const T& a1) {
  if constexpr (Dim == 3) return gather<3>(a0, a1);
  else return {{lanes(a0, a1)}};
}
#endif

}  // namespace


template <int Dim>
template <bool Prefetch>
void ContactForces<Dim>::pair_forces(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t i_begin,
                                     std::size_t i_end, double dt, Scratch& scratch,
                                     ContactStats& out) const {
  using Traits = DimTraits<Dim>;
  ContactStats st;  // local: the threads' results share a cache line
  // Two stages per chunk of particles: a branch-free distance test over the
  // list entries collects the touching pairs (about half of the entries,
  // with their separation) and the stale springs of pairs that came apart;
  // then the contact law runs over the touching pairs only, two at a time
  // in SIMD lanes (the same arithmetic as HertzMindlinPair::force).
  // With `Prefetch`, neighbours are prefetched: the next chunk's positions
  // while this chunk is tested, the touching neighbours' velocities, masses
  // and forces during the test. In a box far larger than the cache the
  // neighbours of a particle lie in several distant streams of each array,
  // which the hardware prefetcher does not follow.
  constexpr std::size_t chunk = 64;
  auto add = [&](std::size_t i, int j, const Vec& force, const Omega& tn,
                 double overlap) __attribute__((always_inline)) {
    const double ri = p.radius[i], rj = p.radius[j];
    p.f[i] += force;
    p.torque[i] -= ri * tn;
    if (static_cast<std::size_t>(j) < i_end) [[likely]] {  // j > i: in this range unless beyond its end
      p.f[j] -= force;
      p.torque[j] -= rj * tn;
    } else {
      scratch.remote.push_back({j, Vec(-force), Omega(-rj * tn)});
    }
    const double d_min = 2.0 * std::min(ri, rj);
    if (overlap > st.max_overlap * d_min) [[unlikely]] {
      st.max_overlap = overlap / d_min;
      st.i = static_cast<int>(i);
      st.j = j;
    }
  };
  for (std::size_t c0 = i_begin; c0 < i_end; c0 += chunk) {
    const std::size_t c1 = std::min(i_end, c0 + chunk);
    const std::size_t n_e = list.begin(c1) - list.begin(c0) + 1;  // + a padding lane
    if (scratch.contact_e.size() < n_e) {
      scratch.contact_i.resize(n_e);
      scratch.contact_j.resize(n_e);
      scratch.contact_e.resize(n_e);
      scratch.stale.resize(n_e);
      for (auto& d : scratch.dx) d.resize(n_e);
    }
    int* const ci = scratch.contact_i.data();
    int* const cj = scratch.contact_j.data();
    std::size_t* const ce = scratch.contact_e.data();
    std::size_t* const stale = scratch.stale.data();
    std::array<double*, Dim> cdx;
    for (int a = 0; a < Dim; ++a) cdx[a] = scratch.dx[a].data();
    std::size_t n_c = 0, n_s = 0;
    if constexpr (Prefetch) {  // the next chunk's neighbours: on their way while this chunk is worked on
      const std::size_t c2 = std::min(i_end, c1 + chunk);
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
          __builtin_prefetch(&p.v[jt]);
          __builtin_prefetch(&p.w[jt]);
          __builtin_prefetch(&p.inv_mass[jt]);
          __builtin_prefetch(&p.species[jt]);
          __builtin_prefetch(&p.f[jt], 1);
          __builtin_prefetch(&p.torque[jt], 1);
        }
        n_c += touch;
        stale[n_s] = e;
        n_s += loaded & (touch ^ 1);  // no short-circuit: no branch
      }
    }
    for (std::size_t k = 0; k < n_s; ++k) {  // apart: no history
      list.spring(stale[k]).setZero();
      list.held(stale[k]) = 0;
    }
    st.n_contacts += n_c;
#if defined(__SSE2__)
    if (!tangential_damping_) {
      if (n_c % 2 == 1) {  // the padding lane repeats the last contact, its forces unused
        ci[n_c] = ci[n_c - 1], cj[n_c] = cj[n_c - 1], ce[n_c] = ce[n_c - 1];
        for (int a = 0; a < Dim; ++a) cdx[a][n_c] = cdx[a][n_c - 1];
      }
      for (std::size_t k = 0; k < n_c; k += 2) {
        const std::size_t i0 = static_cast<std::size_t>(ci[k]), i1 = static_cast<std::size_t>(ci[k + 1]);
        const int j0 = cj[k], j1 = cj[k + 1];
        const std::size_t e0 = ce[k], e1 = ce[k + 1];
        V2<Dim> dx;
        for (int a = 0; a < Dim; ++a) dx[a] = _mm_loadu_pd(cdx[a] + k);
        const D2 ri = lanes(p.radius[i0], p.radius[i1]), rj = lanes(p.radius[j0], p.radius[j1]);
        const D2 r = _mm_sqrt_pd(dot<Dim>(dx, dx));
        const D2 inv_r = both(1.0) / r;
        V2<Dim> n;
        for (int a = 0; a < Dim; ++a) n[a] = dx[a] * inv_r;
        const D2 overlap = ri + rj - r;
        const W2<Dim> wi = gather_w<Dim>(p.w[i0], p.w[i1]), wj = gather_w<Dim>(p.w[j0], p.w[j1]);
        W2<Dim> w_sum;
        for (int a = 0; a < W2<Dim>::size(); ++a) w_sum[a] = ri * wi[a] + rj * wj[a];
        const V2<Dim> vi = gather<Dim>(p.v[i0], p.v[i1]), vj = gather<Dim>(p.v[j0], p.v[j1]);
        const V2<Dim> wxn = cross_wr<Dim>(w_sum, n);
        V2<Dim> v_rel;
        for (int a = 0; a < Dim; ++a) v_rel[a] = vi[a] - vj[a] - wxn[a];
        const HertzMindlinPair& ca = coeff_[p.species[i0] * n_species_ + p.species[j0]];
        const HertzMindlinPair& cb = coeff_[p.species[i1] * n_species_ + p.species[j1]];
        // HertzMindlinPair::force, lane by lane.
        // R* and m* (a fixed particle has infinite mass: m* is the moving one's).
        const D2 r_eff = ri * rj / (ri + rj);
        const D2 m_eff = both(1.0) / (lanes(p.inv_mass[i0], p.inv_mass[i1]) +
                                      lanes(p.inv_mass[j0], p.inv_mass[j1]));
        const D2 sqrt_rd = _mm_sqrt_pd(r_eff * overlap);
        const D2 vn = dot<Dim>(v_rel, n);
        const D2 gamma_n = lanes(ca.damping, cb.damping) * _mm_sqrt_pd(sqrt_rd * m_eff);
        const D2 fn = lanes(ca.k_n, cb.k_n) * sqrt_rd * overlap - gamma_n * vn;
        V2<Dim> xi = gather<Dim>(list.spring(e0), list.spring(e1));
        const D2 xn = dot<Dim>(xi, n);
        const D2 len2 = dot<Dim>(xi, xi);
        for (int a = 0; a < Dim; ++a) xi[a] = xi[a] - xn * n[a];
        const D2 q = xn * xn / _mm_max_pd(len2, both(std::numeric_limits<double>::min()));
        const D2 series = both(1.0) + q * (both(0.5) + both(0.375) * q);
        const D2 exact = both(1.0) / _mm_sqrt_pd(_mm_max_pd(both(1.0) - q, both(1e-300)));
        const D2 keep = select(_mm_cmplt_pd(q, both(1e-5)), series,
                               select(_mm_cmplt_pd(q, both(1.0 - 1e-12)), exact, both(0.0)));
        const D2 k_t = lanes(ca.k_t, cb.k_t) * sqrt_rd;
        V2<Dim> ft;
        for (int a = 0; a < Dim; ++a) {
          xi[a] = xi[a] * keep + (v_rel[a] - vn * n[a]) * both(dt);
          ft[a] = -k_t * xi[a];
        }
        const D2 ft_max = lanes(ca.mu, cb.mu) * _mm_andnot_pd(both(-0.0), fn);
        // Coulomb cap: min returns 1 for 0/0 (mu = 0, no tangential force).
        const D2 scale = _mm_min_pd(ft_max / _mm_sqrt_pd(dot<Dim>(ft, ft)), both(1.0));
        V2<Dim> force;
        for (int a = 0; a < Dim; ++a) {
          xi[a] = xi[a] * scale;
          force[a] = fn * n[a] + ft[a] * scale;
        }
        const W2<Dim> tn = cross_rf<Dim>(n, force);
        Vec& s0 = list.spring(e0);
        Vec& s1 = list.spring(e1);
        list.held(e0) = 1, list.held(e1) = 1;
        Vec f0, f1;
        Omega t0, t1;
        for (int a = 0; a < Dim; ++a) {
          s0[a] = lane0(xi[a]), s1[a] = lane1(xi[a]);
          f0[a] = lane0(force[a]), f1[a] = lane1(force[a]);
        }
        if constexpr (Dim == 3) {
          for (int a = 0; a < 3; ++a) t0[a] = lane0(tn[a]), t1[a] = lane1(tn[a]);
        } else {
          t0 = lane0(tn[0]), t1 = lane1(tn[0]);
        }
        add(i0, j0, f0, t0, lane0(overlap));
        if (k + 1 < n_c) add(i1, j1, f1, t1, lane1(overlap));
      }
      continue;
    }
#endif
    for (std::size_t k = 0; k < n_c; ++k) {
      const std::size_t i = static_cast<std::size_t>(ci[k]);
      const std::size_t e = ce[k];
      const int j = cj[k];
      const double ri = p.radius[i], rj = p.radius[j];
      Vec dx;
      for (int a = 0; a < Dim; ++a) dx[a] = cdx[a][k];
      const double r = sqrt_nonneg(dx.squaredNorm());
      const Vec nrm = dx * (1.0 / r);
      const double overlap = ri + rj - r;
      const Vec v_rel = p.v[i] - p.v[j] - Traits::cross(Omega(ri * p.w[i] + rj * p.w[j]), nrm);
      const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + p.species[j]];
      const double r_eff = ri * rj / (ri + rj);
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      const Vec force = c.force(overlap, nrm, v_rel, r_eff, m_eff, dt, list.spring(e));
      list.held(e) = 1;
      add(i, j, force, Traits::cross(nrm, force), overlap);
    }
  }
  out = st;
}

template <int Dim>
ContactStats ContactForces<Dim>::compute(Particles<Dim>& p, NeighborList<Dim>& list,
                                         const std::vector<PlaneWall>& walls, double dt) {
  using Traits = DimTraits<Dim>;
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
#pragma omp parallel num_threads(n_threads)
  {
    const int tid = omp_get_thread_num();
    const std::size_t b = split[tid], e = split[tid + 1];
    scratch_[tid].remote.clear();
    if (prefetch) pair_forces<true>(p, list, b, e, dt, scratch_[tid], per_thread[tid]);
    else pair_forces<false>(p, list, b, e, dt, scratch_[tid], per_thread[tid]);
    if (n_threads > 1) {
#pragma omp barrier
      for (int k = 0; k < n_threads; ++k)
        for (const Remote& r : scratch_[k].remote)
          if (static_cast<std::size_t>(r.j) >= b && static_cast<std::size_t>(r.j) < e) {
            p.f[r.j] += r.f;
            p.torque[r.j] += r.t;
          }
    }
  }
  for (int k = 0; k < n_threads; ++k) {
    stats.n_contacts += per_thread[k].n_contacts;
    if (per_thread[k].max_overlap > stats.max_overlap) {
      stats.max_overlap = per_thread[k].max_overlap;
      stats.i = per_thread[k].i;
      stats.j = per_thread[k].j;
    }
  }

  // Walls: each particle against each plane, its spring kept per wall.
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
    auto& local = per_thread_;  // the pair pass's, merged above: no allocation per step
    local.assign(n_threads, ContactStats{});
#pragma omp parallel num_threads(n_threads)
    {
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
        const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + wall.species];
        const Vec force = c.force(overlap, nrm, v_rel, ri, 1.0 / p.inv_mass[i], dt, springs[i]);
        p.f[i] += force;
        p.torque[i] -= ri * Traits::cross(nrm, force);
        ++mine.n_contacts;
        if (overlap / (2.0 * ri) > mine.max_overlap) {
          mine.max_overlap = overlap / (2.0 * ri);
          mine.i = static_cast<int>(i);
        }
      }
    }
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
  return stats;
}

template <int Dim>
double ContactForces<Dim>::elastic_energy(const Particles<Dim>& p, const NeighborList<Dim>& list,
                                          const std::vector<PlaneWall>& walls) const {
  double energy = 0.0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const int j = list.neighbor(e);
      const double rsum = p.radius[i] + p.radius[j];
      const double r = (p.x[i] - p.x[j] - list.shift(e)).norm();
      if (r >= rsum) continue;
      const double r_eff = p.radius[i] * p.radius[j] / rsum;
      const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + p.species[j]];
      energy += c.normal_energy(rsum - r, r_eff) + c.tangential_energy(rsum - r, r_eff, list.spring(e));
    }
  for (std::size_t w = 0; w < walls.size() && w < wall_xi_.size(); ++w)
    for (std::size_t i = 0; i < n; ++i) {
      const double overlap =
          p.radius[i] - walls[w].normal_sign * (p.x[i][walls[w].axis] - walls[w].position);
      if (p.fixed[i] || overlap <= 0.0) continue;
      const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + walls[w].species];
      energy += c.normal_energy(overlap, p.radius[i]) +
                c.tangential_energy(overlap, p.radius[i], wall_xi_[w][i]);
    }
  return energy;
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
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const int j = list.neighbor(e);
      const double ri = p.radius[i], rj = p.radius[j];
      const Vec dx = p.x[i] - p.x[j] - list.shift(e);
      const double r = sqrt_nonneg(dx.squaredNorm());
      if (r >= ri + rj) continue;
      const Vec nrm = dx * (1.0 / r);
      const Vec v_rel = v_half(i) - v_half(j) - Traits::cross(Omega(ri * w_half(i) + rj * w_half(j)), nrm);
      const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + p.species[j]];
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      out.push_back({i, j, c.force_of_spring(ri + rj - r, nrm, v_rel, ri * rj / (ri + rj), m_eff, list.spring(e)), dx});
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
      const HertzMindlinPair& c = coeff_[p.species[i] * n_species_ + wall.species];
      out.push_back({i, -1 - static_cast<int>(wi),
                     c.force_of_spring(ri - gap, nrm, v_rel, ri, 1.0 / p.inv_mass[i], wall_xi_[wi][i]), gap * nrm});
    }
  }
}

template class ContactForces<2>;
template class ContactForces<3>;

}  // namespace dem
