#include "core/chute/profiles.hpp"

#include "core/common/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dem {

std::string stress_component_name(int c) {
  static const char* names[n_stress_components] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  return names[c];
}

double Profile::at(const std::vector<double>& y, const std::vector<double>& f, double at) {
  if (y.empty()) return 0.0;
  if (at <= y.front()) return f.front();
  if (at >= y.back()) return f.back();
  const auto it = std::upper_bound(y.begin(), y.end(), at);
  const std::size_t k = static_cast<std::size_t>(it - y.begin());
  const double t = (at - y[k - 1]) / (y[k] - y[k - 1]);
  return f[k - 1] + t * (f[k] - f[k - 1]);
}

namespace {

/// Index of the symmetric pair (a, b), a <= b, among (0,0), (0,1), ... of Dim.
template <int Dim>
constexpr int sym(int a, int b) {
  if (a > b) std::swap(a, b);
  return a * Dim - a * (a - 1) / 2 + (b - a);
}

}  // namespace

template <int Dim>
ProfileAccumulator<Dim>::ProfileAccumulator(double y_lo, double y_hi, double spacing, double width,
                                            double lateral_measure)
    : y_lo_(y_lo), spacing_(spacing), width_(width), measure_(lateral_measure) {
  if (!(std::isfinite(y_lo) && std::isfinite(y_hi) && y_hi >= y_lo && spacing > 0.0 && width > 0.0 &&
        (y_hi - y_lo) / spacing < 1e7))
    throw InputError("profile grid: impossible range or spacing (a corrupt state?)");
  n_ = static_cast<std::size_t>(std::floor((y_hi - y_lo) / spacing)) + 1;
  sums_.assign(n_ * n_fields, 0.0);
  base_force_.assign(Dim, 0.0);
}

template <int Dim>
void ProfileAccumulator<Dim>::add(const Simulation<Dim>& sim, const std::vector<double>& order) {
  const Particles<Dim>& p = sim.particles();
  // The kernel cut at 3 w, normalised to 1 (erf(3/sqrt 2) = 0.9973): the
  // fields keep every particle's whole mass.
  const double norm = 1.0 / (std::sqrt(2.0 * std::numbers::pi) * width_ * std::erf(3.0 / std::sqrt(2.0)));
  const double top = static_cast<double>(n_) - 1.0;
  // The grid points within [lo, hi], clamped before the conversion (a
  // particle far off the grid has none).
  auto grid_range = [&](double lo, double hi, long& k0, long& k1) {
    k0 = static_cast<long>(std::clamp(std::ceil((lo - y_lo_) / spacing_), 0.0, top + 1.0));
    k1 = static_cast<long>(std::clamp(std::floor((hi - y_lo_) / spacing_), -1.0, top));
  };
  const double reach = 3.0 * width_;  // particle kernel cut at 3 w
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool fixed = p.fixed[i];
    const double yi = p.x[i][1];
    if (!fixed && (p.species[i] != 0 || yi <= 0.0)) continue;
    const double volume = DimTraits<Dim>::particle_volume(2.0 * p.radius[i]);
    long k0, k1;
    grid_range(yi - reach, yi + reach, k0, k1);
    for (long k = k0; k <= k1; ++k) {
      const double dy = yi - (y_lo_ + k * spacing_);
      const double g = norm * std::exp(-0.5 * dy * dy / (width_ * width_));
      double* s = &sums_[k * n_fields];
      if (fixed) {
        s[f_volume_fixed] += volume * g;
        continue;
      }
      const double m = 1.0 / p.inv_mass[i];
      const double mg = m * g;
      s[f_volume] += volume * g;
      s[f_mass] += mg;
      s[f_mass_d] += mg * dy;
      s[f_mass_d2] += mg * dy * dy;
      for (int a = 0; a < Dim; ++a) {
        s[f_momentum + a] += mg * p.v[i][a];
        s[f_momentum_d + a] += mg * p.v[i][a] * dy;
        for (int b = a; b < Dim; ++b) s[f_vv + sym<Dim>(a, b)] += mg * p.v[i][a] * p.v[i][b];
      }
      s[f_order] += order[i] * g;
      s[f_count] += g;
    }
  }
  ++n_samples_;
}

template <int Dim>
void ProfileAccumulator<Dim>::add_contacts(const Simulation<Dim>& sim, const std::vector<ContactSample<Dim>>& contacts) {
  const Particles<Dim>& p = sim.particles();
  // Each contact's f_a r_b spread uniformly along the y-extent of its branch
  // into the bins of the grid (bin k: y_k -+ spacing/2); profile() convolves
  // the bins with the kernel: the line integral of the kernel along the
  // branch, to within the bin width.
  const double half = 0.5 * spacing_, top = static_cast<double>(n_) - 1.0;
  auto bin_of = [&](double y) {
    return static_cast<long>(std::clamp(std::floor((y - y_lo_ + half) / spacing_), -1.0, top + 1.0));
  };
  for (const ContactSample<Dim>& c : contacts) {
    const double yi = p.x[c.i][1], yj = yi - c.branch[1];
    const double lo = std::min(yi, yj), hi = std::max(yi, yj), length = hi - lo;
    double fr[Dim * Dim];
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b) fr[a * Dim + b] = c.force[a] * c.branch[b];
    const long k0 = bin_of(lo), k1 = bin_of(hi);
    for (long k = std::max(0L, k0); k <= std::min(k1, static_cast<long>(n_) - 1); ++k) {
      double share = 1.0;  // a level branch: all of it in its bin
      if (k0 != k1) {
        const double b_lo = y_lo_ + k * spacing_ - half, b_hi = b_lo + spacing_;
        share = (std::min(hi, b_hi) - std::max(lo, b_lo)) / length;
      }
      double* s = &sums_[k * n_fields + f_contact];
      for (int q = 0; q < Dim * Dim; ++q) s[q] += fr[q] * share;
    }
    // The flow's force on the base: fixed particles and walls.
    const bool i_base = p.fixed[c.i];
    const bool j_base = c.j < 0 || p.fixed[static_cast<std::size_t>(c.j)];
    if (i_base != j_base)
      for (int a = 0; a < Dim; ++a) base_force_[a] += i_base ? c.force[a] : -c.force[a];
  }
  ++n_contact_samples_;
}

template <int Dim>
Profile ProfileAccumulator<Dim>::profile(double dp) const {
  Profile out;
  out.n_samples = n_samples_;
  out.dp = dp;
  out.has_contact_stress = n_contact_samples_ > 0;
  const double ns = static_cast<double>(std::max<std::size_t>(1, n_samples_));
  const double nc = static_cast<double>(std::max<std::size_t>(1, n_contact_samples_));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inv_sqrt2w = 1.0 / (std::sqrt(2.0) * width_);
  auto cdf = [&](double x) { return 0.5 * std::erfc(-x * inv_sqrt2w); };
  for (auto& c : out.stress_kinetic) c.assign(n_, 0.0);
  for (auto& c : out.stress_contact) c.assign(n_, 0.0);
  for (std::size_t k = 0; k < n_; ++k) {
    const double* s = &sums_[k * n_fields];
    out.y.push_back(y_lo_ + k * spacing_);
    out.phi.push_back(s[f_volume] / (measure_ * ns));
    out.phi_base.push_back(s[f_volume_fixed] / (measure_ * ns));
    out.number.push_back(s[f_count] / ns);
    out.density.push_back(s[f_volume] > 0.0 ? s[f_mass] / s[f_volume] : 0.0);
    double u[3] = {0.0, 0.0, 0.0};
    double temperature = 0.0, order = 0.0, local_slope = nan;
    const double s0 = s[f_mass], s1 = s[f_mass_d], s2 = s[f_mass_d2];
    if (s0 > 0.0) {
      // The local linear fit v = a + b d weighted by m G; b = 0 where the
      // heights do not resolve a slope.
      const double det = s0 * s2 - s1 * s1;
      const bool slope = det > 1e-9 * s0 * s2 && s2 > 0.0;
      double fa[3] = {0.0, 0.0, 0.0}, fb[3] = {0.0, 0.0, 0.0};
      for (int a = 0; a < Dim; ++a) {
        u[a] = s[f_momentum + a] / s0;
        fb[a] = slope ? (s0 * s[f_momentum_d + a] - s1 * s[f_momentum + a]) / det : 0.0;
        fa[a] = (s[f_momentum + a] - fb[a] * s1) / s0;
      }
      // sum m G (v_a - fa_a - fb_a d)(v_b - fa_b - fb_b d)
      auto residual = [&](int a, int b) {
        return s[f_vv + sym<Dim>(a, b)] - fa[b] * s[f_momentum + a] - fb[b] * s[f_momentum_d + a] -
               fa[a] * s[f_momentum + b] - fb[a] * s[f_momentum_d + b] + fa[a] * fa[b] * s0 +
               (fa[a] * fb[b] + fb[a] * fa[b]) * s1 + fb[a] * fb[b] * s2;
      };
      double trace = 0.0;
      for (int c = 0; c < n_stress_components; ++c) {
        if (!stress_component_in(c, Dim)) continue;
        const int a = stress_axes[c][0], b = stress_axes[c][1];
        double r = residual(a, b);
        if (a == b) {
          r = std::max(0.0, r);
          trace += r;
        }
        out.stress_kinetic[c][k] = r / (measure_ * ns);
      }
      temperature = trace / (Dim * s0);
      if (slope) local_slope = fb[0];
      order = s[f_order] / s[f_count];
    }
    // The contact bins convolved with the kernel (cut at 4 w): a bin's
    // content, uniform over the bin, weighs (C(y - y_m + s/2) - C(y - y_m - s/2)) / s.
    if (n_contact_samples_ > 0) {
      const double y = y_lo_ + k * spacing_, reach = 4.0 * width_ + spacing_;
      const long m0 = std::max(0L, static_cast<long>(std::ceil((y - reach - y_lo_) / spacing_)));
      const long m1 = std::min(static_cast<long>(n_) - 1, static_cast<long>(std::floor((y + reach - y_lo_) / spacing_)));
      for (long m = m0; m <= m1; ++m) {
        const double d = y - (y_lo_ + m * spacing_);
        const double weight = (cdf(d + 0.5 * spacing_) - cdf(d - 0.5 * spacing_)) / spacing_;
        const double* b = &sums_[m * n_fields + f_contact];
        for (int c = 0; c < n_stress_components; ++c)
          if (stress_component_in(c, Dim))
            out.stress_contact[c][k] += weight * b[stress_axes[c][0] * Dim + stress_axes[c][1]] / (measure_ * nc);
      }
    }
    out.vx.push_back(u[0]);
    out.vy.push_back(u[1]);
    out.vz.push_back(u[2]);
    out.temperature.push_back(temperature);
    out.shear_rate.push_back(local_slope);
    out.order.push_back(order);
    double pk = 0.0, pc = 0.0;
    for (int a = 0; a < Dim; ++a) pk += out.stress_kinetic[a][k], pc += out.stress_contact[a][k];
    out.pressure_kinetic.push_back(pk / Dim);
    out.pressure_contact.push_back(pc / Dim);
    out.pressure.push_back((pk + pc) / Dim);
    const double syy = out.stress(1, k);
    out.mu.push_back(syy > 0.0 ? -out.stress(3, k) / syy : nan);
  }
  // Shear rate du_x/dy: the slope of the local fit, else (too few
  // particles to resolve it) central differences of u_x; inertial number.
  for (std::size_t k = 0; k < n_; ++k) {
    double& rate = out.shear_rate[k];
    if (!std::isfinite(rate)) {
      rate = 0.0;
      if (n_ >= 2) {
        const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < n_ ? k + 1 : k;
        rate = (out.vx[b] - out.vx[a]) / (out.y[b] - out.y[a]);
      }
    }
    const double pr = out.pressure[k], rho = out.density[k];
    out.inertial_number.push_back(pr > 0.0 && rho > 0.0 ? std::abs(rate) * dp / std::sqrt(pr / rho) : nan);
  }
  return out;
}

template <int Dim>
BasalTraction ProfileAccumulator<Dim>::basal_traction() const {
  BasalTraction t;
  if (n_contact_samples_ == 0 || base_force_.size() != Dim) return t;
  const double scale = 1.0 / (measure_ * static_cast<double>(n_contact_samples_));
  t.normal = -base_force_[1] * scale;
  t.tangential = base_force_[0] * scale;
  t.ratio = t.normal > 0.0 ? t.tangential / t.normal : 0.0;
  t.measured = true;
  t.samples = n_contact_samples_;
  return t;
}

template class ProfileAccumulator<2>;
template class ProfileAccumulator<3>;

}  // namespace dem
