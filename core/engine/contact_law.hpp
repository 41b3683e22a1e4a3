#pragma once
/** @file
 * @brief The contact-law concept and what every law shares: the tangential
 *  history spring with Coulomb friction, the rolling resistance, the
 *  energies. Written once as templates on the number type `T` (`double`
 *  for one contact, an `xsimd::batch` for a batch of contacts, see
 *  lanes.hpp), so the scalar and the vector contact passes run the same
 *  source.
 *
 * A law (laws/hertz_mindlin.hpp, laws/linear_spring_dashpot.hpp) is a small
 * type, in the manner of LAMMPS's granular sub-models:
 *
 *  - `static constexpr const char* name`: its `--law` name, and
 *    `static constexpr ContactLaw id`: its place in the registry `Laws`
 *    (laws/laws.hpp), from which every choice of a law is generated;
 *  - `static constexpr bool takes_stiffness`: its stiffness is the pair's
 *    (PairProperties::stiffness) rather than the materials' E and nu, and
 *    `static void check(pair, fail)`: what it needs of a pair;
 *  - `static LawCoefficients<double> make(a, b, pair)`: the coefficients of
 *    a species pair from the two materials and the pair's properties;
 *  - `template <class T> static NormalForce<T> normal(c, overlap, vn,
 *    r_eff, m_eff)`: the normal force, its damping coefficient and the
 *    tangential stiffness at this overlap;
 *  - `static double normal_energy(c, overlap, r_eff)`: the energy stored in
 *    the normal spring;
 *  - `static double collision_time(c, m_eff, r_eff, v)`: the duration of an
 *    impact at normal speed `v`, and `static double stable_step(c, m_eff,
 *    r_eff)`, the largest time step it is integrated safely with;
 *  - `lammps_normal(out, material, pair)`, `lammps_tangential(...)` and
 *    `lammps_tsuji_factor`: its model in LAMMPS's `pair_style granular`;
 *  - `summary_inputs(coefficients, m)`: what the run's summary records of it.
 *
 * The tangential part (contact_force()) is the history spring of
 * Cundall–Strack / Mindlin: the displacement `xi` accumulated while in
 * contact, rotated into the tangent plane, force \f$-k_t\xi\f$ (minus an
 * optional viscous part) capped at \f$\mu|F_n|\f$, the spring truncated while
 * sliding. Rolling resistance is the constant directional torque model
 * (Zhou et al. 1999; model A of Ai et al. 2011; LIGGGHTS's `cdt`): a torque
 * \f$-\mu_r R^*|F_n|\,\hat\omega_r\f$ against the relative rolling velocity
 * \f$\omega_r = \omega_i - \omega_j\f$ less its twist about the normal,
 * on both laws.
 */
#include <algorithm>
#include <istream>
#include <ostream>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/engine/lanes.hpp"
#include "core/engine/material.hpp"

namespace dem {

/** @brief What the contact pass adds to Hertz–Mindlin or linear: bits of
 *  the kernels' `Features` parameter, so that a run without them pays
 *  nothing for them. */
enum ContactFeature : int { rolling_resistance = 1, tangential_damping = 2, mass_velocity_damping = 4 };
/// Every combination of the ContactFeature bits (the kernels' tables have one entry each).
inline constexpr int n_feature_sets = 8;

/** @brief The coefficients of a species pair, for every law: six numbers
 *  whose meaning the law gives (`k_n`, `k_t`, `damping`), then the three
 *  that the shared parts read. `T`: `double` in the table, a batch of lanes
 *  in the vector pass. */
template <class T>
struct LawCoefficients {
  T k_n;                  ///< normal stiffness (law's units)
  T k_t;                  ///< tangential stiffness (law's units)
  T damping;              ///< normal damping factor (law's units)
  T mu;                   ///< Coulomb friction coefficient
  T tangential_damping;   ///< viscous tangential damping, a fraction of the normal one
  T rolling_friction;     ///< mu_r, rolling resistance coefficient (dimensionless)
  static constexpr int size = 6;
};

/** @brief `c` with the coefficients every law shares, from the pair's
 *  properties (for the laws' make()). */
inline LawCoefficients<double> with_shared_coefficients(LawCoefficients<double> c, const PairProperties& p) {
  c.mu = p.friction;
  c.tangential_damping = p.tangential_damping;
  c.rolling_friction = p.rolling_friction;
  return c;
}

/** @brief The normal part of a law at one overlap. */
template <class T>
struct NormalForce {
  T force;    ///< F_n along n (positive: repulsive), N
  T damping;  ///< gamma_n, N s/m: F_n holds -gamma_n v_n
  T k_t;      ///< tangential stiffness now, N/m
};

/** @brief The force and the rolling torque of one contact (or a batch). */
template <class T, int Dim>
struct ContactForce {
  LaneVec<T, Dim> force;          ///< on i (on j: its opposite), N
  LaneOmega<T, Dim> rolling;      ///< rolling-resistance torque on i (on j: its opposite), N m
};

/** @brief Contact force on particle i, and the spring `xi` advanced by `dt`.
 *  @param c the pair's coefficients
 *  @param overlap \f$\delta > 0\f$, @param n unit normal from j to i
 *  @param v_rel velocity of i's contact point relative to j's
 *  @param w_rel \f$\omega_i - \omega_j\f$ (read when `Features` has rolling_resistance)
 *  @param r_eff R*, @param m_eff m* (a fixed particle's mass infinite)
 *  @param[in,out] xi tangential displacement of the contact
 *
 * The arithmetic, in this order, is that of the SSE2 pass this replaced:
 * the trajectories of Hertz–Mindlin are bitwise those of before on SSE2. */
/** @brief The normal part of `Law` at one overlap, with the law's own
 *  restitution damping or, under the feature mass_velocity_damping, the
 *  damping the paper prints (section II.A, \f$\gamma_n = \ln e/\Delta t\f$
 *  read as a rate per unit effective mass): \f$\gamma_n = \eta\,m^*\f$, with
 *  \f$\eta\f$ = `c.damping` in 1/s (LAMMPS's `damping mass_velocity`). Its
 *  restitution then depends on the impact speed under Hertz (docs/engine.md). */
template <class Law, int Features, class T>
[[gnu::always_inline]] inline NormalForce<T> normal_force(const LawCoefficients<T>& c, const T& overlap, const T& vn,
                                                         const T& r_eff, const T& m_eff) {
  if constexpr ((Features & mass_velocity_damping) != 0) {
    NormalForce<T> f = Law::normal(c, overlap, T(0.0), r_eff, m_eff);  // the elastic part
    f.damping = c.damping * m_eff;
    f.force = f.force - f.damping * vn;
    return f;
  } else {
    return Law::normal(c, overlap, vn, r_eff, m_eff);
  }
}

template <class Law, int Features, class T, int Dim>
[[gnu::always_inline]] inline ContactForce<T, Dim> contact_force(const LawCoefficients<T>& c, const T& overlap,
                                                                 const LaneVec<T, Dim>& n, const LaneVec<T, Dim>& v_rel,
                                                                 const LaneOmega<T, Dim>& w_rel, const T& r_eff,
                                                                 const T& m_eff, const T& dt, LaneVec<T, Dim>& xi) {
  const T vn = dot(v_rel, n);
  const NormalForce<T> normal = normal_force<Law, Features>(c, overlap, vn, r_eff, m_eff);
  const T fn = normal.force;
  // Tangential displacement: rotate the stored spring into the current
  // tangent plane keeping its length, then add this step's slip.
  // |xi|_old / |xi|_new = 1/sqrt(1 - q), q = xn^2/len2, tiny per step: its
  // series to q^2 is exact to round-off for q < 1e-5. A spring left along n
  // (round-off of a head-on contact) is dropped.
  const T xn = dot(xi, n);
  const T len2 = dot(xi, xi);
  for (int a = 0; a < Dim; ++a) xi[a] = xi[a] - xn * n[a];
  const T q = xn * xn / lane_max(len2, T(std::numeric_limits<double>::min()));
  const auto small = q < T(1e-5);
  T keep = T(1.0) + q * (T(0.5) + T(0.375) * q);
  if (lane_any(!small)) [[unlikely]] {  // a spring turned by more than 0.2 deg in one step: rare
    const T exact = T(1.0) / lane_sqrt(lane_max(T(1.0) - q, T(1e-300)));
    keep = lane_select(small, keep, lane_select(q < T(1.0 - 1e-12), exact, T(0.0)));
  }
  const T neg_kt = -normal.k_t;
  LaneVec<T, Dim> vt, ft;
  for (int a = 0; a < Dim; ++a) {
    vt[a] = v_rel[a] - vn * n[a];
    xi[a] = xi[a] * keep + vt[a] * dt;
    ft[a] = neg_kt * xi[a];
  }
  LaneVec<T, Dim> f_damp;
  if constexpr ((Features & tangential_damping) != 0) {
    const T gamma_t = c.tangential_damping * normal.damping;
    for (int a = 0; a < Dim; ++a) {
      f_damp[a] = -(gamma_t * vt[a]);
      ft[a] = ft[a] + f_damp[a];
    }
  }
  // Coulomb cap: min returns 1 for 0/0 (mu = 0, no tangential force).
  const T ft_max = c.mu * lane_abs(fn);
  const T scale = lane_min(ft_max / lane_sqrt(dot(ft, ft)), T(1.0));
  ContactForce<T, Dim> out;
  for (int a = 0; a < Dim; ++a) {
    if constexpr ((Features & tangential_damping) != 0) {
      // Sliding: the spring carries the capped force less the viscous part.
      const T capped = ft[a] * scale;
      xi[a] = lane_select(scale < T(1.0), (capped - f_damp[a]) / neg_kt, xi[a]);
      out.force[a] = fn * n[a] + capped;
    } else {
      xi[a] = xi[a] * scale;
      out.force[a] = fn * n[a] + ft[a] * scale;
    }
  }
  if constexpr ((Features & rolling_resistance) != 0) {
    LaneOmega<T, Dim> wr = w_rel;
    if constexpr (Dim == 3) {  // the twist about n is not rolling
      const T wn = dot(wr, n);
      for (int a = 0; a < 3; ++a) wr[a] = wr[a] - wn * n[a];
    }
    const T w2 = dot(wr, wr);
    const T m = c.rolling_friction * r_eff * lane_abs(fn);
    const T per_w = lane_select(w2 > T(0.0), m / lane_sqrt(lane_select(w2 > T(0.0), w2, T(1.0))), T(0.0));
    for (int a = 0; a < LaneOmega<T, Dim>::size(); ++a) out.rolling[a] = -(per_w * wr[a]);
  } else {
    for (int a = 0; a < LaneOmega<T, Dim>::size(); ++a) out.rolling[a] = T(0.0);
  }
  return out;
}

/** @brief The force that contact_force() gave at the last pass, from the
 *  spring it left (changes nothing): the normal part from `overlap` and
 *  `v_rel`, the tangential \f$-k_t\xi\f$ (the Coulomb cap is in \f$\xi\f$
 *  already) and, when the pair has it, the viscous part. For sampling: the
 *  stress of the contacts. */
template <class Law, int Features, int Dim>
LaneVec<double, Dim> spring_force(const LawCoefficients<double>& c, double overlap, const LaneVec<double, Dim>& n,
                                  const LaneVec<double, Dim>& v_rel, double r_eff, double m_eff,
                                  const LaneVec<double, Dim>& xi) {
  const double vn = dot(v_rel, n);
  const NormalForce<double> normal = normal_force<Law, Features>(c, overlap, vn, r_eff, m_eff);
  LaneVec<double, Dim> f;
  for (int a = 0; a < Dim; ++a) {
    const double vt = v_rel[a] - vn * n[a];
    f[a] = normal.force * n[a] - normal.k_t * xi[a] - c.tangential_damping * normal.damping * vt;
  }
  return f;
}

/** @brief Energy stored in a contact's springs: the law's normal energy and
 *  \f$k_t|\xi|^2/2\f$. */
template <class Law>
double contact_energy(const LawCoefficients<double>& c, double overlap, double r_eff, double xi2) {
  return Law::normal_energy(c, overlap, r_eff) + 0.5 * Law::normal(c, overlap, 0.0, r_eff, 1.0).k_t * xi2;
}

/** @brief \f$\beta = \ln e/\sqrt{\ln^2 e + \pi^2}\f$ (<= 0; 0 for e = 1): the
 *  damping ratio of a restitution coefficient, for both laws. */
inline double damping_ratio_of(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

}  // namespace dem
