#pragma once
/** @file
 * @brief Hertz normal force with Tsuji's restitution damping and the
 *  Mindlin tangential stiffness (spec section II.A; LIGGGHTS's `hertz`
 *  model): the paper's law and the default (`--law hertz`).
 */
#include <cmath>
#include <ostream>
#include <utility>
#include <vector>

#include "core/engine/contact_law.hpp"
#include "core/engine/material.hpp"

namespace dem {

/** @brief Normal force \f$F_n = \frac43 E^*\sqrt{R^*}\delta^{3/2} - \gamma_n v_n\f$,
 * \f$\gamma_n = -2\sqrt{5/6}\,\beta\sqrt{S_n m^*}\f$, \f$S_n = 2E^*\sqrt{R^*\delta}\f$,
 * \f$\beta\f$ of the restitution (damping_ratio_of). The damping grows as
 * \f$\delta^{1/4}\f$, which makes the restitution independent of the impact
 * velocity. Tangential stiffness \f$k_t = 8G^*\sqrt{R^*\delta}\f$.
 *
 * Coefficients: `k_n` = 4/3 E*, `k_t` = 8 G*, `damping` =
 * \f$-2\sqrt{5/6}\beta\sqrt{2E^*}\f$ (so \f$\gamma_n\f$ = damping
 * \f$\sqrt{\sqrt{R^*\delta}\,m^*}\f$). */
struct HertzMindlin {
  static constexpr const char* name = "hertz";
  static constexpr ContactLaw id = ContactLaw::hertz_mindlin;
  /// Its stiffness is the materials' (E, nu), not the pair's.
  static constexpr bool takes_stiffness = false;

  /// Nothing of a pair beyond what every law checks.
  template <class Fail>
  static void check(const PairProperties&, Fail&&) {}

  /// LAMMPS's `pair_style granular` model of the pair: its normal part up
  /// to the damping (which follows), and its tangential part.
  static void lammps_normal(std::ostream& s, const Material& m, const PairProperties&) {
    s << "hertz/material " << m.youngs_modulus << ' ';
  }
  static void lammps_tangential(std::ostream& s, const Material& m, const PairProperties& p) {
    s << ' ' << m.poisson_ratio << " tangential mindlin NULL 0.0 " << p.friction;
  }
  /// LAMMPS's `damping tsuji` reaches this law's damping at alpha(e) =
  /// -sqrt(5) beta(e) (lammps_tsuji_restitution).
  static constexpr double lammps_tsuji_factor = 2.23606797749979;

  /// What the summary's `inputs` add for this law: nothing.
  static std::vector<std::pair<const char*, double>> summary_inputs(const LawCoefficients<double>&, double) {
    return {};
  }

  /// E* of two materials.
  static double effective_youngs(const Material& a, const Material& b) {
    return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                  (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  }
  /// G* of two materials.
  static double effective_shear(const Material& a, const Material& b) {
    return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                  2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
  }

  static LawCoefficients<double> make(const Material& a, const Material& b, const PairProperties& p) {
    const double e_star = effective_youngs(a, b);
    LawCoefficients<double> c{};
    c.k_n = 4.0 / 3.0 * e_star;
    c.k_t = 8.0 * effective_shear(a, b);
    c.damping = -2.0 * 0.9128709291752769 * damping_ratio_of(p.restitution) * std::sqrt(2.0 * e_star);
    return with_shared_coefficients(c, p);
  }

  template <class T>
  [[gnu::always_inline]] static NormalForce<T> normal(const LawCoefficients<T>& c, const T& overlap, const T& vn,
                                                      const T& r_eff, const T& m_eff) {
    const T sqrt_rd = lane_sqrt(r_eff * overlap);
    const T gamma_n = c.damping * lane_sqrt(sqrt_rd * m_eff);
    return {c.k_n * sqrt_rd * overlap - gamma_n * vn, gamma_n, c.k_t * sqrt_rd};
  }

  /// 8/15 E* sqrt(R*) d^{5/2} = 2/5 k_n sqrt(R*) d^{5/2}.
  static double normal_energy(const LawCoefficients<double>& c, double overlap, double r_eff) {
    return 0.4 * c.k_n * std::sqrt(r_eff) * std::pow(overlap, 2.5);
  }

  /** @brief Duration of an elastic impact at relative normal speed `v`:
   *  \f$t_c = 3.218\,(m^{\ast}/K)^{2/5} v^{-1/5}\f$, \f$K = \frac43 E^*\sqrt{R^*}\f$. */
  static double collision_time(const LawCoefficients<double>& c, double m_eff, double r_eff, double v) {
    return 3.218 * std::pow(m_eff / (c.k_n * std::sqrt(r_eff)), 0.4) * std::pow(v, -0.2);
  }
  /// A tenth of the collision time at 1 m/s (shorter at faster impacts).
  static double stable_step(const LawCoefficients<double>& c, double m_eff, double r_eff) {
    return 0.1 * collision_time(c, m_eff, r_eff, 1.0);
  }
};

/** @brief Duration of an elastic Hertz impact (HertzMindlin::collision_time)
 *  from E* directly. */
inline double hertz_collision_time(double m_eff, double r_eff, double e_star, double v) {
  LawCoefficients<double> c{};
  c.k_n = 4.0 / 3.0 * e_star;
  return HertzMindlin::collision_time(c, m_eff, r_eff, v);
}

}  // namespace dem
