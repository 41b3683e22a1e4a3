#include "core/chute/profiles.hpp"

#include "core/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem {

double Profile::at(const std::vector<double>& y, const std::vector<double>& f, double at) {
  if (y.empty()) return 0.0;
  if (at <= y.front()) return f.front();
  if (at >= y.back()) return f.back();
  const auto it = std::upper_bound(y.begin(), y.end(), at);
  const std::size_t k = static_cast<std::size_t>(it - y.begin());
  const double t = (at - y[k - 1]) / (y[k] - y[k - 1]);
  return f[k - 1] + t * (f[k] - f[k - 1]);
}

template <int Dim>
ProfileAccumulator<Dim>::ProfileAccumulator(double y_lo, double y_hi, double spacing, double width,
                                            double lateral_measure)
    : y_lo_(y_lo), spacing_(spacing), width_(width), measure_(lateral_measure) {
  if (!(std::isfinite(y_lo) && std::isfinite(y_hi) && y_hi >= y_lo && spacing > 0.0 && width > 0.0 &&
        (y_hi - y_lo) / spacing < 1e7))
    throw InputError("profile grid: impossible range or spacing (a corrupt state?)");
  n_ = static_cast<std::size_t>(std::floor((y_hi - y_lo) / spacing)) + 1;
  sums_.assign(n_ * n_fields, 0.0);
}

template <int Dim>
void ProfileAccumulator<Dim>::add(const Simulation<Dim>& sim, const std::vector<double>& order) {
  const Particles<Dim>& p = sim.particles();
  const double norm = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * width_);
  const double reach = 3.0 * width_;  // kernel cut at 3 w
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool fixed = p.fixed[i];
    const double yi = p.x[i][1];
    if (!fixed && (p.species[i] != 0 || yi <= 0.0)) continue;
    const double volume = DimTraits<Dim>::particle_volume(2.0 * p.radius[i]);
    // The grid points within reach, clamped before the conversion (a particle
    // far off the grid has none).
    const double top = static_cast<double>(n_) - 1.0;
    const long k0 = static_cast<long>(std::clamp(std::ceil((yi - reach - y_lo_) / spacing_), 0.0, top + 1.0));
    const long k1 = static_cast<long>(std::clamp(std::floor((yi + reach - y_lo_) / spacing_), -1.0, top));
    for (long k = k0; k <= k1; ++k) {
      const double dy = y_lo_ + k * spacing_ - yi;
      const double g = norm * std::exp(-0.5 * dy * dy / (width_ * width_));
      double* s = &sums_[k * n_fields];
      if (fixed) {
        s[1] += volume * g;
        continue;
      }
      const double m = 1.0 / p.inv_mass[i];
      s[0] += volume * g;
      s[2] += m * g;
      for (int a = 0; a < Dim; ++a) s[3 + a] += m * p.v[i][a] * g;
      s[3 + Dim] += m * p.v[i].squaredNorm() * g;
      s[4 + Dim] += order[i] * g;
      s[5 + Dim] += g;
    }
  }
  ++n_samples_;
}

template <int Dim>
Profile ProfileAccumulator<Dim>::profile() const {
  Profile out;
  out.n_samples = n_samples_;
  const double ns = std::max<std::size_t>(1, n_samples_);
  for (std::size_t k = 0; k < n_; ++k) {
    const double* s = &sums_[k * n_fields];
    out.y.push_back(y_lo_ + k * spacing_);
    out.phi.push_back(s[0] / (measure_ * ns));
    out.phi_base.push_back(s[1] / (measure_ * ns));
    out.number.push_back(s[5 + Dim] / ns);
    double u[3] = {0.0, 0.0, 0.0};
    double temperature = 0.0, order = 0.0;
    if (s[2] > 0.0) {
      double u2 = 0.0;
      for (int a = 0; a < Dim; ++a) {
        u[a] = s[3 + a] / s[2];
        u2 += u[a] * u[a];
      }
      temperature = std::max(0.0, (s[3 + Dim] / s[2] - u2) / Dim);
      order = s[4 + Dim] / s[5 + Dim];
    }
    out.vx.push_back(u[0]);
    out.vy.push_back(u[1]);
    out.vz.push_back(u[2]);
    out.temperature.push_back(temperature);
    out.order.push_back(order);
  }
  return out;
}

template class ProfileAccumulator<2>;
template class ProfileAccumulator<3>;

}  // namespace dem
