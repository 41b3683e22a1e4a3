#include "core/engine/threads.hpp"
#include "core/engine/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace dem {

template <int Dim>
ContactForces<Dim>::ContactForces(const InteractionTable& table) : n_species_(table.n_species()) {
  coeff_.resize(n_species_ * n_species_);
  for (int a = 0; a < n_species_; ++a)
    for (int b = 0; b < n_species_; ++b)
      coeff_[a * n_species_ + b] =
          HertzMindlinPair::make(table.material(a), table.material(b), table.pair(a, b));
}

template <int Dim>
void ContactForces<Dim>::pair_forces(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t i_begin,
                                     std::size_t i_end, double dt, std::vector<Remote>& remote,
                                     ContactStats& out) const {
  using Traits = DimTraits<Dim>;
  ContactStats st;  // local: the threads' results share a cache line
  for (std::size_t i = i_begin; i < i_end; ++i) {
    const Vec xi = p.x[i];
    const Vec vi = p.v[i];
    const Omega wi = p.w[i];
    const double ri = p.radius[i];
    const int si = p.species[i] * n_species_;
    Vec fi = Vec::Zero();
    Omega ti = Traits::zero_omega();
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const int j = list.neighbor(e);
      const Vec dx = xi - p.x[j] - list.shift(e);
      const double rj = p.radius[j];
      const double rsum = ri + rj;
      const double r2 = dx.squaredNorm();
      Vec& spring = list.spring(e);
      if (r2 >= rsum * rsum) {
        if (spring.squaredNorm() != 0.0) spring.setZero();  // not in contact: no history
        continue;
      }
      const double r = sqrt_nonneg(r2);
      const Vec nrm = dx * (1.0 / r);
      const double overlap = rsum - r;
      const Vec v_rel = vi - p.v[j] - Traits::cross(Omega(ri * wi + rj * p.w[j]), nrm);
      const HertzMindlinPair& c = coeff_[si + p.species[j]];
      const Vec force = c.force(overlap, nrm, v_rel, list.r_eff(e), list.m_eff(e), dt, spring);
      fi += force;
      const Omega tn = Traits::cross(nrm, force);
      ti -= ri * tn;
      if (static_cast<std::size_t>(j) < i_end) {  // j > i: in this range unless beyond its end
        p.f[j] -= force;
        p.torque[j] -= rj * tn;
      } else {
        remote.push_back({j, Vec(-force), Omega(-rj * tn)});
      }
      ++st.n_contacts;
      const double d_min = 2.0 * std::min(ri, rj);
      if (overlap > st.max_overlap * d_min) {
        st.max_overlap = overlap / d_min;
        st.i = static_cast<int>(i);
        st.j = j;
      }
    }
    p.f[i] += fi;
    p.torque[i] += ti;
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
  remote_.resize(n_threads);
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
#pragma omp parallel num_threads(n_threads)
  {
    const int tid = omp_get_thread_num();
    const std::size_t b = split[tid], e = split[tid + 1];
    remote_[tid].clear();
    pair_forces(p, list, b, e, dt, remote_[tid], per_thread[tid]);
    if (n_threads > 1) {
#pragma omp barrier
      for (int k = 0; k < n_threads; ++k)
        for (const Remote& r : remote_[k])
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
    double max_overlap = 0.0;
    std::size_t contacts = 0;
#pragma omp parallel for num_threads(threads_for(n)) schedule(static) reduction(+ : contacts) reduction(max : max_overlap)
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
      ++contacts;
      max_overlap = std::max(max_overlap, overlap / (2.0 * ri));
    }
    int worst = -1;
    if (max_overlap > stats.max_overlap)  // find who, only when it matters
      for (std::size_t i = 0; i < n && worst < 0; ++i)
        if (!p.fixed[i] &&
            (p.radius[i] - wall.normal_sign * (p.x[i][wall.axis] - wall.position)) /
                    (2.0 * p.radius[i]) == max_overlap)
          worst = static_cast<int>(i);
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

template class ContactForces<2>;
template class ContactForces<3>;

}  // namespace dem
