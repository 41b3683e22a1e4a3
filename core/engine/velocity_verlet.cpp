#include "core/engine/threads.hpp"
#include "core/engine/velocity_verlet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

template <int Dim>
void VelocityVerlet<Dim>::kick(Particles<Dim>& p, double dt) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
#pragma omp parallel for num_threads(threads_for(n)) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) continue;
    p.v[i] += (h * p.inv_mass[i]) * p.f[i];
    p.w[i] += (h * p.inv_inertia[i]) * p.torque[i];
  }
}

template <int Dim>
DriftStats<Dim> VelocityVerlet<Dim>::kick_drift_reset(Particles<Dim>& p, double dt, int kicks, const Vec& gravity,
                                                      const std::vector<Vec>& x_ref, const Vec& centre) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  const bool have_ref = x_ref.size() == n;
  double v2_max = 0.0, v2_sum = 0.0, d2_max = 0.0, d2c_max = 0.0;
  // The box of the displacements, axis by axis (scalars, kept in registers;
  // lo2, hi2 unused in 2D).
  const double inf = std::numeric_limits<double>::infinity();
  double lo0 = inf, lo1 = inf, lo2 = inf, hi0 = -inf, hi1 = -inf, hi2 = -inf;
#pragma omp parallel for num_threads(threads_for(n)) schedule(static) \
    reduction(max : v2_max, d2_max, d2c_max, hi0, hi1, hi2) reduction(min : lo0, lo1, lo2) reduction(+ : v2_sum)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) {
      p.f[i] = Vec::Zero();
      p.torque[i] = DimTraits<Dim>::zero_omega();
    } else {
      const double a = h * p.inv_mass[i], b = h * p.inv_inertia[i];
      if (kicks == 2) {
        p.v[i] += a * p.f[i];
        p.w[i] += b * p.torque[i];
      }
      p.v[i] += a * p.f[i];
      p.w[i] += b * p.torque[i];
      p.x[i] += dt * p.v[i];
      p.f[i] = gravity / p.inv_mass[i];
      p.torque[i] = DimTraits<Dim>::zero_omega();
      const double v2 = p.v[i].squaredNorm() + p.x[i].squaredNorm() * 0.0;  // NaN in x too
      v2_max = std::max(v2_max, v2);
      v2_sum += v2;
    }
    if (have_ref) {  // the displacement from the reference position
      const Vec d = p.x[i] - x_ref[i];
      d2_max = std::max(d2_max, d.squaredNorm());
      d2c_max = std::max(d2c_max, (d - centre).squaredNorm());
      lo0 = std::min(lo0, d[0]), hi0 = std::max(hi0, d[0]);
      lo1 = std::min(lo1, d[1]), hi1 = std::max(hi1, d[1]);
      if constexpr (Dim == 3) lo2 = std::min(lo2, d[2]), hi2 = std::max(hi2, d[2]);
    }
  }
  DriftStats<Dim> st;
  st.v2_max = std::isfinite(v2_sum) ? v2_max : v2_sum;
  st.d2_max = have_ref ? d2_max : inf;
  st.d2_centred_max = have_ref ? d2c_max : inf;
  st.d_lo[0] = lo0, st.d_lo[1] = lo1, st.d_hi[0] = hi0, st.d_hi[1] = hi1;
  if constexpr (Dim == 3) st.d_lo[2] = lo2, st.d_hi[2] = hi2;
  return st;
}

template struct VelocityVerlet<2>;
template struct VelocityVerlet<3>;

}  // namespace dem
