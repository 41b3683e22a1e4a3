#pragma once
/** @file
 * @brief 2D closed forms of the paper's section IV.D: critical void length
 *  of arcs (Eq. 14) and of a staggered lattice (Eq. 15), and the spacing of
 *  a regular staggered lattice (Eq. 16).
 *
 * The formulas are returned as printed; `critical_void<2>` applies them only
 * within their range of validity (roughness notes §3).
 */

namespace dem::dim2 {

/** @brief Eq. (6): \f$L_{cr} = 2\sqrt{\Phi}\,d\f$ (valid for Phi >= 1). */
double standard_critical_length(double phi, double d);

/** @brief Eq. (14): arcs of height \f$\delta d\f$,
 *  \f$L_{cr} = 2d\sqrt{\delta[(1+\Phi)-\delta]}\f$ (valid for
 *  \f$0<\delta\le1\f$, \f$\Phi \ge 2\delta-1\f$). */
double arcs_critical_length(double phi, double delta, double d);

/** @brief Eq. (15): staggered lattice of thickness \f$\delta d\f$,
 *  \f$L_{cr} = 2d\sqrt{(\delta-1)[(\Phi+1)-(\delta-1)]}\f$ (valid for
 *  \f$1\le\delta\le2\f$, \f$\Phi \ge 2\delta-3\f$). */
double staggered_critical_length(double phi, double delta, double d);

/** @brief Eq. (16): spacing of a regular staggered lattice of thickness
 *  \f$\delta d\f$ whose upper row rests on the lower one,
 *  \f$L_{ij} = 2d\sqrt{\delta(2-\delta)}\f$.
 *  @throws InputError unless \f$1 \le \delta \le 1+\sqrt3/2\f$ (close packing). */
double staggered_spacing(double delta, double d);

/** Largest delta of Eq. (16): the rows are close packed, L_ij = d. */
inline constexpr double staggered_delta_max = 1.8660254037844386;  // 1 + sqrt(3)/2

}  // namespace dem::dim2
