#include "core/chute/measures.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

BagnoldFit fit_bagnold(const Profile& profile, double h, double dp) {
  BagnoldFit fit;
  double s1 = 0, sf = 0, sff = 0, su = 0, sfu = 0, suu = 0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const double y = profile.y[k];
    if (y < dp || y > h - dp) continue;
    const double f = std::pow(h, 1.5) - std::pow(h - y, 1.5);
    const double u = profile.vx[k];
    s1 += 1, sf += f, sff += f * f, su += u, sfu += f * u, suu += u * u;
  }
  fit.n_points = static_cast<std::size_t>(s1);
  const double det = s1 * sff - sf * sf;
  if (fit.n_points < 3 || !(std::abs(det) > 0.0)) return fit;
  fit.a = (s1 * sfu - sf * su) / det;
  fit.u_b = (su - fit.a * sf) / s1;
  const double mean = su / s1;
  const double total = suu - s1 * mean * mean;
  double residual = 0.0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const double y = profile.y[k];
    if (y < dp || y > h - dp) continue;
    const double model = fit.u_b + fit.a * (std::pow(h, 1.5) - std::pow(h - y, 1.5));
    residual += (profile.vx[k] - model) * (profile.vx[k] - model);
  }
  fit.r2 = total > 0.0 ? 1.0 - residual / total : 0.0;
  return fit;
}

FlowMeasures measure_profile(const Profile& profile, double dp, double g_normal) {
  FlowMeasures m;
  if (profile.size() == 0) return m;
  const double phi_max = *std::max_element(profile.phi.begin(), profile.phi.end());
  std::vector<double> dense;
  for (std::size_t k = 0; k < profile.size(); ++k)
    if (profile.y[k] > 0.0 && profile.phi[k] > 0.1 * phi_max) dense.push_back(profile.phi[k]);
  if (dense.empty()) return m;
  std::nth_element(dense.begin(), dense.begin() + dense.size() / 2, dense.end());
  m.phi_bulk = dense[dense.size() / 2];
  for (std::size_t k = 0; k < profile.size(); ++k)
    if (profile.y[k] > 0.0 && profile.phi[k] >= 0.5 * m.phi_bulk) m.y_surface = profile.y[k];
  m.height = m.y_surface + 0.5 * dp;
  m.v_xb = Profile::at(profile.y, profile.vx, 0.5 * dp);
  m.v_xs = Profile::at(profile.y, profile.vx, m.y_surface);
  m.ratio = m.v_xs != 0.0 ? m.v_xb / m.v_xs : 0.0;
  {  // the phi-weighted mean of u_x over 0 < y <= d_p (trapezoids clipped to it)
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
      const double a = std::max(0.0, profile.y[k]), b = std::min(dp, profile.y[k + 1]);
      if (!(b > a)) continue;
      const double pa = Profile::at(profile.y, profile.phi, a), pb = Profile::at(profile.y, profile.phi, b);
      const double ua = Profile::at(profile.y, profile.vx, a), ub = Profile::at(profile.y, profile.vx, b);
      num += 0.5 * (pa * ua + pb * ub) * (b - a);
      den += 0.5 * (pa + pb) * (b - a);
    }
    m.v_xb_layer = den > 0.0 ? num / den : 0.0;
    m.ratio_layer = m.v_xs != 0.0 ? m.v_xb_layer / m.v_xs : 0.0;
  }
  m.bagnold = fit_bagnold(profile, m.height, dp);
  // Bulk mu and I over the middle half; the depth-averaged velocity.
  double mu = 0.0, in = 0.0, n_mu = 0.0, n_in = 0.0, integral = 0.0;
  for (std::size_t k = 0; k < profile.size(); ++k) {
    const double y = profile.y[k];
    if (y >= 0.25 * m.height && y <= 0.75 * m.height) {
      if (k < profile.mu.size() && std::isfinite(profile.mu[k])) mu += profile.mu[k], n_mu += 1.0;
      if (k < profile.inertial_number.size() && std::isfinite(profile.inertial_number[k]))
        in += profile.inertial_number[k], n_in += 1.0;
    }
    if (k + 1 < profile.size()) {  // trapezoids clipped to [0, h]
      const double a = std::max(0.0, y), b = std::min(m.height, profile.y[k + 1]);
      if (b > a)
        integral += 0.5 * (Profile::at(profile.y, profile.vx, a) + Profile::at(profile.y, profile.vx, b)) * (b - a);
    }
  }
  if (n_mu > 0.0) m.mu_bulk = mu / n_mu;
  if (n_in > 0.0) m.inertial_bulk = in / n_in;
  if (m.height > 0.0) m.u_mean = integral / m.height;
  if (g_normal > 0.0 && m.height > 0.0) m.froude = m.u_mean / std::sqrt(g_normal * m.height);
  return m;
}

template <int Dim>
double mass_flow_rate(const Simulation<Dim>& sim) {
  const Particles<Dim>& p = sim.particles();
  double momentum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && p.species[i] == 0) momentum += p.v[i][0] / p.inv_mass[i];
  double measure = 1.0;
  for (int a = 0; a < Dim; ++a)
    if (a != 1) measure *= sim.box().length[a];
  return momentum / measure;
}

template <int Dim>
void flow_counts(const Simulation<Dim>& sim, double& mean_vx, std::size_t& n_trapped) {
  const Particles<Dim>& p = sim.particles();
  double sum = 0.0;
  std::size_t n = 0;
  n_trapped = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && p.species[i] == 0) {
      sum += p.v[i][0];
      ++n;
      if (p.x[i][1] <= 0.0) ++n_trapped;
    }
  mean_vx = n > 0 ? sum / n : 0.0;
}

template double mass_flow_rate<2>(const Simulation<2>&);
template double mass_flow_rate<3>(const Simulation<3>&);
template void flow_counts<2>(const Simulation<2>&, double&, std::size_t&);
template void flow_counts<3>(const Simulation<3>&, double&, std::size_t&);

}  // namespace dem
