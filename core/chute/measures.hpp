#pragma once
/** @file
 * @brief What is measured on a chute flow: the free surface, the base and
 *  surface velocities v_xb and v_xs (defined here, once), the mass flow
 *  rate, and the fit of Bagnold's profile.
 */
#include <limits>

#include "core/chute/profiles.hpp"
#include "core/engine/simulation.hpp"

namespace dem {

/** @brief Fit of Bagnold's profile \f$u(y) = u_b + A\,(h^{3/2} - (h-y)^{3/2})\f$
 *  to the velocity profile over \f$d_p \le y \le h - d_p\f$ (linear least
 *  squares in \f$u_b\f$ and \f$A\f$). */
struct BagnoldFit {
  double a = 0.0;    ///< A, m^-1/2 s^-1
  double u_b = 0.0;  ///< slip velocity of the fit, m/s
  double r2 = 0.0;   ///< coefficient of determination
  std::size_t n_points = 0;
};

/** @brief Measures of a profile. Heights from the base top (y = 0). */
struct FlowMeasures {
  double phi_bulk = 0.0;  ///< median packing fraction of the grid points above 10 % of the largest
  double y_surface = 0.0; ///< highest y where phi >= phi_bulk / 2: the centres of the top layer
  double height = 0.0;    ///< flow height h = y_surface + d_p/2 (the free surface)
  double v_xb = 0.0;      ///< u_x at y = d_p/2
  double v_xs = 0.0;      ///< u_x at y = y_surface
  double ratio = 0.0;     ///< v_xb / v_xs (0 when v_xs = 0)
  /// Second definition of the base velocity: the mean u_x of the flow
  /// material within d_p of the base top, phi-weighted (see measure_profile).
  double v_xb_layer = 0.0;
  double ratio_layer = 0.0;  ///< v_xb_layer / v_xs (0 when v_xs = 0)
  BagnoldFit bagnold;
  /// Bulk rheology: means of mu and I over the middle half of the flow
  /// (h/4 <= y <= 3h/4; NaN without stress there).
  double mu_bulk = std::numeric_limits<double>::quiet_NaN();
  double inertial_bulk = std::numeric_limits<double>::quiet_NaN();
  double u_mean = 0.0;    ///< depth-averaged u_x over 0 <= y <= h
  /// u_mean / sqrt(g cos(theta) h) (NaN when g cos(theta) is not given)
  double froude = std::numeric_limits<double>::quiet_NaN();
};

/** @brief The one definition of v_xb and v_xs, and the flow height.
 *
 *  Both come from the coarse-grained profile of the flow particles whose
 *  centre lies above the base top (particles trapped below it are left
 *  out, see Profile): \f$v_{xb} = u_x(d_p/2)\f$, the velocity of a flow
 *  particle resting on the base top; \f$v_{xs} = u_x(y_s)\f$, where \f$y_s\f$
 *  is the highest height at which the packing fraction is still half its
 *  bulk value (the centres of the surface layer). The flow height is
 *  \f$h = y_s + d_p/2\f$. `g_normal` (g cos theta) gives the Froude number. */
/** A second base velocity, because the paper says only "the velocity at
 *  the bottom of the sample": \f$v_{xb,\rm layer} = \int_0^{d_p} \phi\,u_x\,dy
 *  \,/ \int_0^{d_p} \phi\,dy\f$, the mean velocity of the flow material whose
 *  centres lie within d_p of the base top (the coarse-grained form of the
 *  particles' mean there); lower than \f$u_x(d_p/2)\f$ where the density
 *  rises from the base top. */
FlowMeasures measure_profile(const Profile& profile, double dp, double g_normal = 0.0);

/** @brief Bagnold fit of `profile.vx` for a flow of height `h`. */
BagnoldFit fit_bagnold(const Profile& profile, double h, double dp);

/** @brief Mass flow rate per unit width (3D, kg/(m s)) or the 2D
 *  equivalent (kg/s): \f$Q = \sum_i m_i v_{x,i} / L\f$ [\f$/W\f$] over the
 *  moving particles of species 0 (trapped ones included: they carry mass
 *  downstream too, slowly). Masses are spheres' in 2D as well. */
template <int Dim>
double mass_flow_rate(const Simulation<Dim>& sim);

/** @brief Mean x velocity of the moving species-0 particles and how many
 *  are trapped (centre below the base top, y <= 0). */
template <int Dim>
void flow_counts(const Simulation<Dim>& sim, double& mean_vx, std::size_t& n_trapped);

extern template double mass_flow_rate<2>(const Simulation<2>&);
extern template double mass_flow_rate<3>(const Simulation<3>&);
extern template void flow_counts<2>(const Simulation<2>&, double&, std::size_t&);
extern template void flow_counts<3>(const Simulation<3>&, double&, std::size_t&);

}  // namespace dem
