#pragma once
/** @file
 * @brief The contact law: Hertz normal force with restitution damping,
 *  Mindlin tangential spring with Coulomb friction (spec section II.A).
 */
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <numbers>

#include "core/engine/material.hpp"
#include "core/geometry/dim_traits.hpp"

namespace dem {

/** @brief Square root of `x >= 0` without the errno check of std::sqrt
 *  (same value: IEEE square root). */
[[gnu::always_inline]] inline double sqrt_nonneg(double x) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x)));
#else
  return std::sqrt(x);
#endif
}

/** @brief Coefficients of one species pair, computed once.
 *
 * Normal force \f$F_n = \frac43 E^*\sqrt{R^*}\delta^{3/2} - \gamma_n v_n\f$,
 * with \f$\gamma_n = -2\sqrt{5/6}\,\beta\sqrt{S_n m^*}\f$,
 * \f$S_n = 2E^*\sqrt{R^*\delta}\f$ and
 * \f$\beta = \ln e/\sqrt{\ln^2 e + \pi^2}\f$ (Tsuji; LIGGGHTS's
 * hertz model). The damping grows as \f$\delta^{1/4}\f$, which makes the
 * restitution independent of the impact velocity.
 * Tangential: \f$F_t = -k_t\,\xi\f$ on the accumulated tangential
 * displacement \f$\xi\f$, \f$k_t = 8G^*\sqrt{R^*\delta}\f$, capped at
 * \f$\mu|F_n|\f$ with \f$\xi\f$ truncated while sliding.
 */
struct HertzMindlinPair {
  double e_star = 0.0;  ///< effective Young's modulus E*
  double g_star = 0.0;  ///< effective shear modulus G*
  double beta = 0.0;    ///< damping ratio from e (<= 0)
  double mu = 0.0;
  double tangential_damping = 0.0;
  double k_n = 0.0;      ///< 4/3 E*: elastic normal force k_n sqrt(R* d) d
  double k_t = 0.0;      ///< 8 G*: tangential stiffness k_t sqrt(R* d)
  double damping = 0.0;  ///< damping_factor(), cached

  static double beta_of(double e) {
    if (e >= 1.0) return 0.0;
    const double l = std::log(e);
    return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  }

  static HertzMindlinPair make(const Material& a, const Material& b, const PairProperties& p) {
    HertzMindlinPair c;
    c.e_star = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                      (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
    c.g_star = 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                      2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
    c.beta = beta_of(p.restitution);
    c.mu = p.friction;
    c.tangential_damping = p.tangential_damping;
    c.k_n = 4.0 / 3.0 * c.e_star;
    c.k_t = 8.0 * c.g_star;
    c.damping = c.damping_factor();
    return c;
  }

  /** @brief Contact force on particle i.
   *  @param[in] overlap \f$\delta > 0\f$
   *  @param[in] n unit normal from j to i
   *  @param[in] v_rel velocity of i's contact point relative to j's
   *  @param[in] r_eff R*, @param[in] m_eff m*, @param[in] dt time step
   *  @param[in,out] xi tangential displacement of the contact
   *  @return total force on i (on j: its opposite) */
  template <class Vec>
  [[gnu::always_inline]] inline Vec force(double overlap, const Vec& n, const Vec& v_rel, double r_eff,
                                         double m_eff, double dt, Vec& xi) const {
    const double sqrt_rd = sqrt_nonneg(r_eff * overlap);
    const double vn = v_rel.dot(n);
    // S_n = 2 E* sqrt(R* d); gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*).
    const double gamma_n = damping * sqrt_nonneg(sqrt_rd * m_eff);
    const double fn = k_n * sqrt_rd * overlap - gamma_n * vn;
    // Tangential displacement: rotate the stored spring into the current
    // tangent plane keeping its length, then add this step's slip.
    const Vec vt = v_rel - vn * n;
    const double xn = xi.dot(n);
    if (xn != 0.0) {
      const double len2 = xi.squaredNorm();
      xi -= xn * n;
      // |xi|_old / |xi|_new = 1/sqrt(1 - q), q = xn^2/len2, tiny per step:
      // its series to q^2 is exact to round-off for q < 1e-5.
      // A spring left along n (round-off of a head-on contact) is dropped.
      const double q = xn * xn / len2;
      if (q < 1e-5) xi *= 1.0 + q * (0.5 + 0.375 * q);
      else if (q < 1.0 - 1e-12) xi *= 1.0 / sqrt_nonneg(1.0 - q);
      else xi.setZero();
    }
    xi += vt * dt;
    const double kt = k_t * sqrt_rd;
    Vec ft = -kt * xi;
    if (tangential_damping > 0.0) ft -= tangential_damping * gamma_n * vt;
    const double ft_max = mu * std::abs(fn);
    const double ft2 = ft.squaredNorm();
    if (ft2 > ft_max * ft_max) {
      // Sliding: Coulomb cap, spring truncated to the force it carries.
      ft *= ft_max / sqrt_nonneg(ft2);
      xi = ft * (-1.0 / kt);
    }
    return fn * n + ft;
  }

  /** @brief The force that force() gave at the last pass, from the spring
   *  it left (changes nothing): the normal part from `overlap` and `v_rel`,
   *  the tangential \f$-k_t\sqrt{R^*\delta}\,\xi\f$ (the Coulomb cap is in
   *  \f$\xi\f$ already; tangential damping, when set, with `v_rel`). For
   *  sampling: the stress of the contacts. */
  template <class Vec>
  Vec force_of_spring(double overlap, const Vec& n, const Vec& v_rel, double r_eff, double m_eff,
                      const Vec& xi) const {
    const double sqrt_rd = sqrt_nonneg(r_eff * overlap);
    const double vn = v_rel.dot(n);
    const double gamma_n = damping * sqrt_nonneg(sqrt_rd * m_eff);
    const double fn = k_n * sqrt_rd * overlap - gamma_n * vn;
    Vec ft = -k_t * sqrt_rd * xi;
    if (tangential_damping > 0.0) ft -= tangential_damping * gamma_n * (v_rel - vn * n);
    return fn * n + ft;
  }

  /// -2 sqrt(5/6) beta sqrt(2 E*): gamma_n = this * sqrt(sqrt(R* d) m*).
  double damping_factor() const { return -2.0 * 0.9128709291752769 * beta * std::sqrt(2.0 * e_star); }

  /** @brief Elastic energy stored in the normal spring, 8/15 E* sqrt(R*) d^{5/2}. */
  double normal_energy(double overlap, double r_eff) const {
    return 8.0 / 15.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5);
  }

  /** @brief Energy in the tangential spring, k_t |xi|^2 / 2. */
  template <class Vec>
  double tangential_energy(double overlap, double r_eff, const Vec& xi) const {
    return 4.0 * g_star * std::sqrt(r_eff * overlap) * xi.squaredNorm();
  }
};

/** @brief Duration of an elastic Hertz impact at relative normal speed `v`:
 *  \f$t_c = 3.218\,(m^{\ast}/K)^{2/5} v^{-1/5}\f$, \f$K = \frac43 E^*\sqrt{R^*}\f$. */
inline double hertz_collision_time(double m_eff, double r_eff, double e_star, double v) {
  const double k = 4.0 / 3.0 * e_star * std::sqrt(r_eff);
  return 3.218 * std::pow(m_eff / k, 0.4) * std::pow(v, -0.2);
}

}  // namespace dem
