#include "core/engine/threads.hpp"
#include "core/engine/velocity_verlet.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

template <int Dim>
double VelocityVerlet<Dim>::kick_drift(Particles<Dim>& p, double dt) {
  const std::size_t n = p.size();
  const double h = 0.5 * dt;
  double v2_max = 0.0, v2_sum = 0.0;  // the sum carries a NaN, max would drop it
#pragma omp parallel for num_threads(threads_for(n)) schedule(static) reduction(max : v2_max) \
    reduction(+ : v2_sum)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.fixed[i]) continue;
    p.v[i] += (h * p.inv_mass[i]) * p.f[i];
    p.w[i] += (h * p.inv_inertia[i]) * p.torque[i];
    p.x[i] += dt * p.v[i];
    const double v2 = p.v[i].squaredNorm() + p.x[i].squaredNorm() * 0.0;  // NaN in x too
    v2_max = std::max(v2_max, v2);
    v2_sum += v2;
  }
  return std::isfinite(v2_sum) ? v2_max : v2_sum;
}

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

template struct VelocityVerlet<2>;
template struct VelocityVerlet<3>;

}  // namespace dem
