#pragma once
/** @file
 * @brief The linear spring–dashpot with a linear tangential spring and
 *  Coulomb friction (Cundall & Strack 1979; the model of Silbert et al.
 *  2001; MercuryDPM's `LinearViscoelasticFrictionSpecies`): `--law linear`.
 */
#include <cmath>
#include <numbers>
#include <ostream>
#include <utility>
#include <vector>

#include "core/engine/contact_law.hpp"
#include "core/engine/material.hpp"

namespace dem {

/** @brief Normal force \f$F_n = k_n\delta - \gamma_n v_n\f$ with
 *  \f$\gamma_n = -2\beta\sqrt{k_n m^*}\f$ (\f$\beta\f$ of the restitution,
 *  damping_ratio_of): a damped linear oscillator, whose restitution is `e`
 *  at every impact speed and whose collision time is
 *  \f$t_c = \pi/\sqrt{k_n/m^* - (\gamma_n/2m^*)^2}\f$. Tangential stiffness
 *  \f$k_t\f$ constant (Silbert et al.: \f$k_t = \frac27 k_n\f$).
 *
 * Coefficients: `k_n` and `k_t` in N/m, `damping` = \f$-2\beta\sqrt{k_n}\f$
 * (so \f$\gamma_n\f$ = damping \f$\sqrt{m^*}\f$). The materials' elastic
 * constants are not used. */
struct LinearSpringDashpot {
  static constexpr const char* name = "linear";
  static constexpr ContactLaw id = ContactLaw::linear;
  /// Its stiffness is the pair's (`--stiffness`, `--collision-time`).
  static constexpr bool takes_stiffness = true;

  /// `fail(what, value)` for a stiffness or stiffness ratio it cannot run with.
  template <class Fail>
  static void check(const PairProperties& p, Fail&& fail) {
    if (!(p.stiffness > 0.0 && std::isfinite(p.stiffness)))
      fail("the linear law's stiffness k_n must be positive", p.stiffness);
    if (!(p.tangential_stiffness_ratio > 0.0 && p.tangential_stiffness_ratio <= 10.0))
      fail("the linear law's tangential stiffness ratio k_t/k_n must lie in (0, 10]", p.tangential_stiffness_ratio);
  }

  /// LAMMPS's `pair_style granular` model of the pair: `hooke` with k_n,
  /// `linear_history` with k_t.
  static void lammps_normal(std::ostream& s, const Material&, const PairProperties& p) {
    s << "hooke " << p.stiffness << ' ';
  }
  static void lammps_tangential(std::ostream& s, const Material&, const PairProperties& p) {
    s << " tangential linear_history " << p.tangential_stiffness_ratio * p.stiffness << " 0.0 " << p.friction;
  }
  /// LAMMPS's `damping tsuji` reaches this law's damping at alpha(e) =
  /// -2 beta(e) (lammps_tsuji_restitution).
  static constexpr double lammps_tsuji_factor = 2.0;

  /// What the summary's `inputs` add for this law: the stiffness the run
  /// used, N/m, and its collision time for two particles of mass `m`.
  static std::vector<std::pair<const char*, double>> summary_inputs(const LawCoefficients<double>& c, double m) {
    return {{"stiffness_N_m", c.k_n}, {"collision_time_s", collision_time(c, m / 2.0, 0.0, 1.0)}};
  }

  static LawCoefficients<double> make(const Material&, const Material&, const PairProperties& p) {
    LawCoefficients<double> c{};
    c.k_n = p.stiffness;
    c.k_t = p.tangential_stiffness_ratio * p.stiffness;
    c.damping = -2.0 * damping_ratio_of(p.restitution) * std::sqrt(p.stiffness);
    return with_shared_coefficients(c, p);
  }

  template <class T>
  [[gnu::always_inline]] static NormalForce<T> normal(const LawCoefficients<T>& c, const T& overlap, const T& vn,
                                                      const T&, const T& m_eff) {
    const T gamma_n = c.damping * lane_sqrt(m_eff);
    return {c.k_n * overlap - gamma_n * vn, gamma_n, c.k_t};
  }

  static double normal_energy(const LawCoefficients<double>& c, double overlap, double) {
    return 0.5 * c.k_n * overlap * overlap;
  }

  /// \f$\pi/\sqrt{k_n/m^* - (\gamma_n/2m^*)^2}\f$, whatever the speed.
  static double collision_time(const LawCoefficients<double>& c, double m_eff, double, double) {
    const double gamma = c.damping * std::sqrt(m_eff) / m_eff;
    return std::numbers::pi / std::sqrt(c.k_n / m_eff - 0.25 * gamma * gamma);
  }
  /// A tenth of the collision time.
  static double stable_step(const LawCoefficients<double>& c, double m_eff, double r_eff) {
    return 0.1 * collision_time(c, m_eff, r_eff, 1.0);
  }

  /** @brief The stiffness giving collision time `t_c` at restitution `e`
   *  for the effective mass `m_eff`: \f$k_n = m^*(\pi^2 + \ln^2 e)/t_c^2\f$. */
  static double stiffness_for(double t_c, double e, double m_eff) {
    const double l = e < 1.0 ? std::log(e) : 0.0;
    return m_eff * (std::numbers::pi * std::numbers::pi + l * l) / (t_c * t_c);
  }
};

}  // namespace dem
