#pragma once
/** @file
 * @brief Profiles against height: Gaussian coarse-graining of the flow
 *  particles and of the contacts, accumulated over the samples of a
 *  measurement window: packing, velocity, granular temperature, order, and
 *  the stress with its kinetic and contact parts.
 */
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/engine/simulation.hpp"

namespace dem {

/// Stress components of a Profile: xx, yy, zz, xy, xz, yz (2D: xx, yy, xy).
inline constexpr int n_stress_components = 6;
/** @brief The name of component `c` ("xx", ... "yz") and its two axes. */
std::string stress_component_name(int c);
inline constexpr std::array<std::array<int, 2>, n_stress_components> stress_axes{
    {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
/** @brief Whether component `c` exists in `dim` dimensions. */
inline bool stress_component_in(int c, int dim) {
  return stress_axes[c][0] < dim && stress_axes[c][1] < dim;
}

/** @brief The time-averaged profile on a grid of heights `y` (m, measured
 *  from the base top). Each field is a coarse-graining with the Gaussian
 *  \f$G(y) = e^{-y^2/2w^2}/(\sqrt{2\pi}w)\f$ (cut at 3 w and renormalised for particles):
 *  - packing fraction \f$\phi(y) = \langle\sum_i V_i G(y-y_i)\rangle / A\f$ (A:
 *    area (3D) or length (2D) of the base plane, V_i the particle's volume or
 *    area); `density` the particles' own density \f$\sum m_i G/\sum V_i G\f$
 *    (2D: mass per disc area);
 *  - velocity \f$u(y) = \langle\sum_i m_i v_i G\rangle / \langle\sum_i m_i G\rangle\f$;
 *  - fluctuations about the mean velocity at each particle's own height:
 *    \f$v_i' = v_i - a(y) - b(y)(y_i - y)\f$, a and b the local linear fit of
 *    the velocities weighted by \f$m_iG\f$ (so a mean shear adds nothing; a
 *    grid point whose particles do not resolve a slope takes b = 0);
 *    granular temperature \f$T = \sum m_i|v_i'|^2G/(D\sum m_iG)\f$ (per
 *    degree of freedom, m^2/s^2); kinetic stress
 *    \f$\sigma^k_{ab} = \langle\sum_i m_i v'_{ia} v'_{ib} G\rangle/A\f$;
 *  - contact stress \f$\sigma^c_{ab} = \langle\sum_c f_a r_b \int_0^1
 *    G(y - y_j - s\,r_y)\,ds\rangle/A\f$ over every contact c (each once: f the
 *    force on i, r the branch from j's centre, or from the wall's contact
 *    point, to i's), the kernel spread along the branch (Goldhirsch 2010,
 *    Weinhart et al. 2012; cut at 4 w; spread over bins of the grid
 *    spacing, then convolved): contacts with the fixed base and
 *    the flat wall included, so the stress runs down into the base;
 *    component ab: the force along a, the branch along b (sxy: the stream-wise
 *    force per area across a horizontal plane);
 *  - stresses compressive positive, Pa (2D: N/m); pressure the mean normal
 *    stress (trace / D); \f$\mu = -\sigma_{xy}/\sigma_{yy}\f$; shear rate
 *    \f$du_x/dy\f$, the slope b_x of the local fit (central differences of
 *    u_x where the fit has none); inertial number
 *    \f$I = \dot\gamma d_p/\sqrt{p/\rho_p}\f$;
 *  - order \f$\langle\sum_i o_i G\rangle / \langle\sum_i G\rangle\f$.
 *  Flow particles are those of species 0 that are not fixed and whose centre
 *  lies above the base top (y > 0); those below are trapped in the base and
 *  counted apart. `phi_base` is the packing fraction of the fixed particles.
 *  The contact part needs the contacts (ProfileAccumulator::add); without
 *  them (snapshots of positions) `has_contact_stress` is false and the
 *  stress is the kinetic part alone. */
struct Profile {
  std::vector<double> y, phi, phi_base, vx, vy, vz, temperature, order, number, density;
  std::array<std::vector<double>, n_stress_components> stress_kinetic, stress_contact;
  std::vector<double> pressure, pressure_kinetic, pressure_contact, mu, shear_rate, inertial_number;
  bool has_contact_stress = false;
  std::size_t n_samples = 0;
  double dp = 0.0;  ///< for the inertial number
  std::size_t size() const { return y.size(); }
  double stress(int c, std::size_t k) const { return stress_kinetic[c][k] + stress_contact[c][k]; }
  /** @brief Linear interpolation of a column at height `at` (clamped). */
  static double at(const std::vector<double>& y, const std::vector<double>& f, double at);
};

/** @brief The force per base area that the flow exerts on the base (its
 *  fixed particles and the flat wall), averaged over the samples: normal
 *  (pushing down, positive), tangential (stream-wise), their ratio. */
struct BasalTraction {
  double normal = 0.0, tangential = 0.0, ratio = 0.0;  ///< Pa (2D: N/m)
  bool measured = false;
  /// How often it was sampled: "contact samples" (this engine's every
  /// stress_interval steps, or a replay's snapshots), "every step" (a
  /// LAMMPS run's own average, `fix ave/time`).
  const char* sampled = "contact samples";
  std::size_t samples = 0;  ///< the samples (steps, for "every step") averaged
};

/** @brief Accumulates the sums of Profile over samples; a checkpoint saves
 *  and restores it through serialize() (sums are kept, not means). */
template <int Dim>
class ProfileAccumulator {
 public:
  ProfileAccumulator() = default;
  /** @param[in] y_lo, y_hi grid range, m @param[in] spacing grid step, m
   *  @param[in] width kernel width w, m @param[in] lateral_measure A */
  ProfileAccumulator(double y_lo, double y_hi, double spacing, double width, double lateral_measure);

  /** @brief Adds the particles of the current state (a profile sample);
   *  `order` holds each particle's order parameter (local_order()). */
  void add(const Simulation<Dim>& sim, const std::vector<double>& order);
  /** @brief Adds the contacts of the current state (Simulation::contacts()):
   *  the contact stress and the basal traction, averaged over the contact
   *  samples, which may be more frequent than the particle samples (a
   *  collisional flow's stress lives in brief impacts). */
  void add_contacts(const Simulation<Dim>& sim, const std::vector<ContactSample<Dim>>& contacts);
  /** @param[in] dp the flow particles' diameter, for the inertial number */
  Profile profile(double dp) const;
  BasalTraction basal_traction() const;
  bool empty() const { return n_samples_ == 0; }
  /// Grid points (0 for a default-constructed accumulator).
  std::size_t grid_points() const { return n_; }
  /// A new accumulator on the same grid and kernel, with no sample.
  ProfileAccumulator same_grid() const {
    return ProfileAccumulator(y_lo_, y_lo_ + static_cast<double>(n_ - 1) * spacing_, spacing_, width_, measure_);
  }

  /** @brief The state, written or read by `ar` (ByteWriter or ByteReader;
   *  `Self` const or not): one list for save and load.
   *  @throws InputError on reading sums that do not fit their grid. */
  template <class Self, class Archive>
  static void serialize(Self& a, Archive& ar) {
    ar.value(a.y_lo_), ar.value(a.spacing_), ar.value(a.width_), ar.value(a.measure_);
    ar.template as<std::uint64_t>(a.n_), ar.template as<std::uint64_t>(a.n_samples_);
    ar.template as<std::uint64_t>(a.n_contact_samples_);
    ar.vector(a.sums_);
    ar.vector(a.base_force_);
    if constexpr (Archive::reading) {
      if (a.base_force_.size() != static_cast<std::size_t>(Dim) && !(a.base_force_.empty() && a.n_ == 0))
        throw InputError("checkpoint: the basal force sums have the wrong size (corrupt)");
      if (a.base_force_.empty()) a.base_force_.assign(Dim, 0.0);
      if (a.sums_.size() != a.n_ * n_fields)
        throw InputError("checkpoint: the profile sums do not match their grid (corrupt)");
    }
  }

 private:
  double y_lo_ = 0.0, spacing_ = 1.0, width_ = 1.0, measure_ = 1.0;
  std::size_t n_ = 0, n_samples_ = 0, n_contact_samples_ = 0;
  /// Per grid point, n_fields sums: see the offsets below. The contact sums
  /// are bins centred on the grid points.
  std::vector<double> sums_;
  /// Sum over samples of the force of the flow on the base (Dim).
  std::vector<double> base_force_;

 public:
  static constexpr int n_sym = Dim * (Dim + 1) / 2;
  // Offsets of the sums of a grid point (m: mass, G: kernel, d = y_i - y):
  static constexpr int f_volume = 0;            ///< sum V G
  static constexpr int f_volume_fixed = 1;      ///< sum V G of fixed particles
  static constexpr int f_mass = 2;              ///< sum m G
  static constexpr int f_mass_d = 3;            ///< sum m G d
  static constexpr int f_mass_d2 = 4;           ///< sum m G d^2
  static constexpr int f_momentum = 5;          ///< sum m v_a G (Dim)
  static constexpr int f_momentum_d = 5 + Dim;  ///< sum m v_a G d (Dim)
  static constexpr int f_vv = 5 + 2 * Dim;      ///< sum m v_a v_b G, a <= b (n_sym)
  static constexpr int f_order = f_vv + n_sym;  ///< sum o G
  static constexpr int f_count = f_order + 1;   ///< sum G
  static constexpr int f_contact = f_count + 1; ///< bin: sum f_a r_b x share of the branch (Dim x Dim, a major)
  static constexpr int n_fields = f_contact + Dim * Dim;
};

extern template class ProfileAccumulator<2>;
extern template class ProfileAccumulator<3>;

}  // namespace dem
