#pragma once
/** @file
 * @brief Profiles against height: Gaussian coarse-graining of the flow
 *  particles, accumulated over the samples of a measurement window.
 */
#include <vector>

#include "core/engine/simulation.hpp"

namespace dem {

/** @brief The time-averaged profile on a grid of heights `y` (m, measured
 *  from the base top). Each quantity is a field of the Gaussian kernel
 *  \f$G(y) = e^{-y^2/2w^2}/(\sqrt{2\pi}w)\f$ of the particle centres:
 *  packing fraction \f$\phi(y) = \langle\sum_i V_i G(y-y_i)\rangle / A\f$
 *  (A: area (3D) or length (2D) of the base plane, V_i the particle's volume
 *  or area), velocity \f$u(y) = \langle\sum_i m_i v_i G\rangle / \langle\sum_i m_i G\rangle\f$,
 *  granular temperature \f$T(y) = (\langle\sum m_i|v_i|^2G\rangle/\langle\sum m_iG\rangle
 *  - |u|^2)/D\f$ (per degree of freedom, m^2/s^2: fluctuations about the
 *  mean velocity at the grid point, so it includes the mean shear across
 *  the kernel, about (du/dy)^2 w^2/D; README, "Chute flows"), order \f$\langle\sum_i o_i G\rangle / \langle\sum_i G\rangle\f$.
 *  Flow particles are those of species 0 that are not fixed and whose centre
 *  lies above the base top (y > 0); those below are trapped in the base and
 *  counted apart. `phi_base` is the packing fraction of the fixed particles. */
struct Profile {
  std::vector<double> y, phi, phi_base, vx, vy, vz, temperature, order, number;
  std::size_t n_samples = 0;
  std::size_t size() const { return y.size(); }
  /** @brief Linear interpolation of a column at height `at` (clamped). */
  static double at(const std::vector<double>& y, const std::vector<double>& f, double at);
};

/** @brief Accumulates the sums of Profile over samples. Plain data: a
 *  checkpoint saves and restores it (sums are kept, not means). */
template <int Dim>
class ProfileAccumulator {
 public:
  ProfileAccumulator() = default;
  /** @param[in] y_lo, y_hi grid range, m @param[in] spacing grid step, m
   *  @param[in] width kernel width w, m @param[in] lateral_measure A */
  ProfileAccumulator(double y_lo, double y_hi, double spacing, double width, double lateral_measure);

  /** @brief Adds the current state; `order` holds each particle's order
   *  parameter (local_order()). */
  void add(const Simulation<Dim>& sim, const std::vector<double>& order);
  Profile profile() const;
  bool empty() const { return n_samples_ == 0; }

  // State, for checkpoints.
  double y_lo_ = 0.0, spacing_ = 1.0, width_ = 1.0, measure_ = 1.0;
  std::size_t n_ = 0, n_samples_ = 0;
  /// Per grid point: sum V G, sum V G (fixed), sum m G, sum m v G (Dim),
  /// sum m |v|^2 G, sum o G, sum G.
  std::vector<double> sums_;
  static constexpr int n_fields = 6 + Dim;
};

extern template class ProfileAccumulator<2>;
extern template class ProfileAccumulator<3>;

}  // namespace dem
