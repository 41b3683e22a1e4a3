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
DriftStats VelocityVerlet<Dim>::kick_drift_reset(Particles<Dim>& p, double dt, int kicks,
                                                 const Vec& gravity, const std::vector<Vec>& x_ref) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  const bool have_ref = x_ref.size() == n;
  double v2_max = 0.0, v2_sum = 0.0, d2_max = 0.0;
#pragma omp parallel for num_threads(threads_for(n)) schedule(static) reduction(max : v2_max, d2_max) \
    reduction(+ : v2_sum)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) {
      p.f[i] = Vec::Zero();
      p.torque[i] = DimTraits<Dim>::zero_omega();
      if (have_ref) d2_max = std::max(d2_max, (p.x[i] - x_ref[i]).squaredNorm());
      continue;
    }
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
    if (have_ref) d2_max = std::max(d2_max, (p.x[i] - x_ref[i]).squaredNorm());
  }
  DriftStats st;
  st.v2_max = std::isfinite(v2_sum) ? v2_max : v2_sum;
  st.d2_max = have_ref ? d2_max : std::numeric_limits<double>::infinity();
  return st;
}

template struct VelocityVerlet<2>;
template struct VelocityVerlet<3>;

}  // namespace dem
