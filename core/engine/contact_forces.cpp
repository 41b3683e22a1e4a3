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
ContactStats ContactForces<Dim>::compute(Particles<Dim>& p, NeighborList<Dim>& list,
                                         const std::vector<PlaneWall>& walls, double dt) {
  using Traits = DimTraits<Dim>;
  using Omega = typename Traits::Omega;
  const std::size_t n = p.size();
  const int n_threads = threads_for(n);
  if (static_cast<int>(f_buf_.size()) != n_threads) {
    f_buf_.assign(n_threads, {});
    t_buf_.assign(n_threads, {});
  }
  ContactStats stats;
  std::vector<ContactStats> per_thread(n_threads);

#pragma omp parallel num_threads(n_threads)
  {
    const int tid = omp_get_thread_num();
    auto& fb = f_buf_[tid];
    auto& tb = t_buf_[tid];
    fb.assign(n, Vec::Zero());
    tb.assign(n, Traits::zero_omega());
    ContactStats& st = per_thread[tid];
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec xi = p.x[i];
      const Vec vi = p.v[i];
      const Omega wi = p.w[i];
      const double ri = p.radius[i];
      const double inv_mi = p.inv_mass[i];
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
          spring.setZero();  // not in contact: no history
          continue;
        }
        const double r = std::sqrt(r2);
        const Vec nrm = dx / r;
        const double overlap = rsum - r;
        const Vec v_rel = vi - p.v[j] - Traits::cross(Omega(ri * wi + rj * p.w[j]), nrm);
        const double r_eff = ri * rj / rsum;
        const double m_eff = 1.0 / (inv_mi + p.inv_mass[j]);
        const HertzMindlinPair& c = coeff_[si + p.species[j]];
        const Vec force = c.force(overlap, nrm, v_rel, r_eff, m_eff, dt, spring);
        fi += force;
        fb[j] -= force;
        const Omega tn = Traits::cross(nrm, force);
        ti -= ri * tn;
        tb[j] -= rj * tn;
        ++st.n_contacts;
        const double rel = overlap / (2.0 * std::min(ri, rj));
        if (rel > st.max_overlap) {
          st.max_overlap = rel;
          st.i = static_cast<int>(i);
          st.j = j;
        }
      }
      fb[i] += fi;
      tb[i] += ti;
    }
  }
  // Sum the buffers in thread order: deterministic for a given thread count.
#pragma omp parallel for num_threads(threads_for(n)) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec f = Vec::Zero();
    Omega t = Traits::zero_omega();
    for (int k = 0; k < n_threads; ++k) {
      f += f_buf_[k][i];
      t += t_buf_[k][i];
    }
    p.f[i] += f;
    p.torque[i] += t;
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
