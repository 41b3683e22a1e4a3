#pragma once
/** @file
 * @brief 3D closed forms of the paper's section IV.D (which derives them in
 *  2D only, Eq. 14-16): the critical void area of a layer of spherical caps
 *  of height `delta*d` on a plane (hemispheres at `delta = 1/2`) and of the
 *  upper plane of a staggered double layer of thickness `delta*d` (the
 *  "duplicated bulk layer" base of chute-flow studies), and the spacing of
 *  a regular staggered double layer. Derivations in docs/definitions.md.
 *
 * The formulas are returned as derived; `critical_void<3>` applies them only
 * within their range of validity (as the 2D ones, roughness notes §3).
 */

namespace dem::dim3 {

/** @brief Eq. (5): \f$A_{cr} = \frac{3\sqrt3}{4}\Phi d^2\f$ (valid for Phi >= 1). */
double standard_critical_area(double phi, double d);

/** @brief Caps of height \f$\delta d\f$ (spheres of diameter d cut by the
 *  plane): the flow sphere touching three caps and the plane,
 *  \f$A_{cr} = \frac{3\sqrt3}{4}\,\delta[(1+\Phi)-\delta]\,d^2\f$ (valid for
 *  \f$0<\delta\le1\f$, \f$\Phi\ge2\delta-1\f$; Eq. 5 at \f$\delta = 1\f$). */
double arcs_critical_area(double phi, double delta, double d);

/** @brief Upper plane of a staggered double layer of thickness
 *  \f$\delta d\f$, the reference plane at the top of the lower plane:
 *  \f$A_{cr} = \frac{3\sqrt3}{4}(\delta-1)[(1+\Phi)-(\delta-1)]\,d^2\f$
 *  (valid for \f$1\le\delta\le2\f$, \f$\Phi\ge2\delta-3\f$; Eq. 5 at
 *  \f$\delta = 2\f$). */
double staggered_critical_area(double phi, double delta, double d);

/** @brief Spacing of a regular staggered double layer of thickness
 *  \f$\delta d\f$: two hexagonal planes of spacing L, the upper one's
 *  spheres in the lower one's holes and touching three of them,
 *  \f$L = \sqrt3\,d\sqrt{\delta(2-\delta)}\f$ (the 3D form of Eq. 16).
 *  @throws InputError unless \f$1 \le \delta \le 1+\sqrt{2/3}\f$ (close packing, L = d). */
double staggered_spacing(double delta, double d);

/** Largest delta of the staggered double layer: close packed (L = d), the
 *  thickness of two close-packed planes, 1 + sqrt(2/3). */
inline constexpr double staggered_delta_max = 1.8164965809277260;

}  // namespace dem::dim3
