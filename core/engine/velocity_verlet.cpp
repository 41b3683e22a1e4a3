#include "core/engine/velocity_verlet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/engine/kick_drift.hpp"
#include "core/engine/motion_record.hpp"
#include "core/engine/threads.hpp"

namespace dem {

template <int Dim>
void VelocityVerlet<Dim>::kick(Particles<Dim>& p, double dt) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (p.fixed[i] == Particles<Dim>::held) continue;
      p.v[i] += (h * p.inv_mass[i]) * p.f[i];  // a turning particle's inverse mass is 0
      p.w[i] += (h * p.inv_inertia[i]) * p.torque[i];
    }
  });
}

template <int Dim>
DriftStats<Dim> VelocityVerlet<Dim>::kick_drift_reset(Particles<Dim>& p, double dt, int kicks, const Vec& gravity,
                                                      const std::vector<Vec>& x_ref, const Vec& centre,
                                                      double* motion, SimdIsa isa) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  const bool have_ref = x_ref.size() == n;
  double v2_max = 0.0, v2_sum = 0.0, d2_max = 0.0, d2c_max = 0.0;
  // The box of the displacements, axis by axis (scalars, kept in registers;
  // lo2, hi2 unused in 2D).
  const double inf = std::numeric_limits<double>::infinity();
  double lo0 = inf, lo1 = inf, lo2 = inf, hi0 = -inf, hi1 = -inf, hi2 = -inf;
  // The sum of the moved positions' coordinates: not finite when a position
  // is (v2_sum catches the velocities, and an overflowing speed).
  double x_sum = 0.0;
  // Blocks of particles, in order over the threads (as a static schedule
  // of the particles would give them, to a block): each through the vector
  // pass where there is one, its last few (and every particle where there
  // is none) one at a time below, the same arithmetic.
  constexpr std::size_t block = 64;
  const std::size_t n_blocks = (n + block - 1) / block;
  const KickDriftKernel<Dim> kernel = isa == SimdIsa::avx512 ? kick_drift_avx512<Dim>() : nullptr;
  KickDriftArgs<Dim> common;
  if (kernel) {
    common.x = p.x.data()->data();
    common.v = p.v.data()->data();
    common.f = p.f.data()->data();
    common.w = reinterpret_cast<double*>(p.w.data());
    common.torque = reinterpret_cast<double*>(p.torque.data());
    common.inv_mass = p.inv_mass.data();
    common.inv_inertia = p.inv_inertia.data();
    common.radius = p.radius.data();
    common.fixed = p.fixed.data();
    common.x_ref = have_ref ? x_ref.data()->data() : nullptr;
    common.motion = motion;
    common.h = h, common.dt = dt, common.kicks = kicks;
    for (int a = 0; a < Dim; ++a) common.gravity[a] = gravity[a], common.centre[a] = centre[a];
  }
  parallel_region(threads_for(n), [&] {
    // The arrays' addresses held in registers (the stores through them
    // cannot move them).
    using Omega = typename DimTraits<Dim>::Omega;
    Vec* const __restrict px = p.x.data();
    Vec* const __restrict pv = p.v.data();
    Vec* const __restrict pf = p.f.data();
    Omega* const __restrict pw = p.w.data();
    Omega* const __restrict pt = p.torque.data();
    const double* const __restrict inv_m = p.inv_mass.data();
    const double* const __restrict inv_i = p.inv_inertia.data();
    const std::uint8_t* const __restrict fixed = p.fixed.data();
    const Vec* const __restrict ref = x_ref.data();
    const double* const __restrict radius = p.radius.data();
    double* const __restrict record = motion;
    constexpr int S = MotionRecord<Dim>::stride;
    // The record of particle i from its velocities held in registers.
    auto write_record = [&](std::size_t i, const Vec& v, const Omega& w) {
      if (record == nullptr) return;
      const double* wp;
      if constexpr (Dim == 3) wp = w.data();
      else wp = &w;
      MotionRecord<Dim>::write(record + i * S, v.data(), wp, radius[i], inv_m[i]);
    };
#pragma omp for schedule(static) reduction(max : v2_max, d2_max, d2c_max, hi0, hi1, hi2) \
    reduction(min : lo0, lo1, lo2) reduction(+ : v2_sum, x_sum)
    for (std::size_t blk = 0; blk < n_blocks; ++blk) {
      const std::size_t i1 = std::min(n, (blk + 1) * block);
      std::size_t i = blk * block;
      if (kernel) {
        KickDriftArgs<Dim> args = common;
        args.i0 = i, args.i1 = i1;
        i += kernel(args);
        v2_max = std::max(v2_max, args.v2_max);
        v2_sum += args.v2_sum;
        x_sum += args.x_sum;
        if (have_ref) {
          d2_max = std::max(d2_max, args.d2_max);
          d2c_max = std::max(d2c_max, args.d2c_max);
          lo0 = std::min(lo0, args.lo[0]), hi0 = std::max(hi0, args.hi[0]);
          lo1 = std::min(lo1, args.lo[1]), hi1 = std::max(hi1, args.hi[1]);
          if constexpr (Dim == 3) lo2 = std::min(lo2, args.lo[2]), hi2 = std::max(hi2, args.hi[2]);
        }
      }
      for (; i < i1; ++i) {
        Vec x = px[i];
        if (fixed[i]) {
          if (fixed[i] == Particles<Dim>::turning) {  // held in place, turned by its torque
            const double b = h * inv_i[i];
            Omega w = pw[i];
            if (kicks == 2) w += b * pt[i];
            w += b * pt[i];
            pw[i] = w;
          }
          write_record(i, pv[i], pw[i]);
          pf[i] = Vec::Zero();
          pt[i] = DimTraits<Dim>::zero_omega();
        } else {
          const double a = h * inv_m[i], b = h * inv_i[i];
          Vec v = pv[i];
          const Vec f = pf[i];
          Omega w = pw[i];
          const Omega t = pt[i];
          if (kicks == 2) {
            v += a * f;
            w += b * t;
          }
          v += a * f;
          w += b * t;
          x += dt * v;
          pv[i] = v;
          pw[i] = w;
          px[i] = x;
          write_record(i, v, w);
          pf[i] = gravity / inv_m[i];
          pt[i] = DimTraits<Dim>::zero_omega();
          const double v2 = v.squaredNorm();
          v2_max = std::max(v2_max, v2);
          v2_sum += v2;
          x_sum += x.sum();
        }
        if (have_ref) {  // the displacement from the reference position
          const Vec d = x - ref[i];
          d2_max = std::max(d2_max, d.squaredNorm());
          d2c_max = std::max(d2c_max, (d - centre).squaredNorm());
          lo0 = std::min(lo0, d[0]), hi0 = std::max(hi0, d[0]);
          lo1 = std::min(lo1, d[1]), hi1 = std::max(hi1, d[1]);
          if constexpr (Dim == 3) lo2 = std::min(lo2, d[2]), hi2 = std::max(hi2, d[2]);
        }
      }
    }
  });
  DriftStats<Dim> st;
  st.v2_max = std::isfinite(v2_sum) && std::isfinite(x_sum) ? v2_max : std::numeric_limits<double>::quiet_NaN();
  st.d2_max = have_ref ? d2_max : inf;
  st.d2_centred_max = have_ref ? d2c_max : inf;
  st.d_lo[0] = lo0, st.d_lo[1] = lo1, st.d_hi[0] = hi0, st.d_hi[1] = hi1;
  if constexpr (Dim == 3) st.d_lo[2] = lo2, st.d_hi[2] = hi2;
  return st;
}

template struct VelocityVerlet<2>;
template struct VelocityVerlet<3>;

}  // namespace dem
