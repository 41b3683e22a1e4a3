#pragma once
/** @file
 * @brief Generic sampling helpers: random insertion of non-overlapping
 *  particles into a slab of a Simulation, and settling until at rest.
 *
 * Independent of the chute experiment: used by it to fill the box above a
 * base, and meant for poured bases as well.
 */
#include <cstddef>
#include <functional>
#include <random>

#include "core/engine/simulation.hpp"

namespace dem {

/** @brief What to insert and where: `n` particles of diameter `d` and
 *  `species`, centres uniformly at random over the periodic lateral extent
 *  of the box and `y_min <= y <= y_max`, at rest. */
struct InsertionSpec {
  std::size_t n = 0;
  double d = 0.0;
  int species = 0;
  double y_min = 0.0;  ///< lowest centre height, m
  double y_max = 0.0;  ///< highest centre height, m
  /// Random positions tried per particle before giving up on it.
  int max_attempts = 1000;
  /// Clearance required between surfaces, as a fraction of `d` (>= 0).
  double gap = 0.0;
  /** @throws InputError naming the bad value. */
  void validate() const;
};

/** @brief Inserts particles at random positions that overlap neither the
 *  particles already in `sim` (periodic images included) nor each other.
 *  Lateral (periodic) coordinates are drawn over the whole box; the open
 *  axis from `[y_min, y_max]`. The draws come from `rng` only, so a seed
 *  gives the same packing. Random sequential addition jams near a packing
 *  of 0.55 (2D) / 0.38 (3D): ask for less and let settle() compact it.
 *  @return the number inserted (less than `spec.n` when the region is full:
 *  the caller decides whether that is an error).
 *  @throws InputError for a bad spec. */
template <int Dim>
std::size_t insert_random(Simulation<Dim>& sim, const InsertionSpec& spec, std::mt19937_64& rng);

/** @brief Mean kinetic energy (translational + rotational) of the moving
 *  particles over the mean of \f$m_i g d_i\f$: dimensionless, 0 at rest.
 *  0 when no particle moves. */
template <int Dim>
double kinetic_energy_ratio(const Simulation<Dim>& sim, double g);

/** @brief When settle() stops. */
struct SettleOptions {
  double g = 9.81;  ///< gravity magnitude, for the energy scale m g d
  /// At rest when kinetic_energy_ratio() falls below this (1e-5: a mean speed
  /// of about sqrt(2e-5 g d), 1 mm/s for d = 5 mm).
  double tolerance = 1e-5;
  double min_time = 0.0;   ///< never stop before this simulated time, s
  double max_time = 10.0;  ///< give up after this simulated time, s
  long check_interval = 100;  ///< steps between two checks
  /// Called after every check with the state so far (a progress report); may be empty.
  std::function<void(double time, double energy_ratio)> on_check;
  void validate() const;
};

/** @brief Why settle() stopped. */
struct SettleResult {
  bool at_rest = false;  ///< true: below tolerance; false: max_time reached
  double time = 0.0;     ///< simulated time spent, s
  double energy_ratio = 0.0;  ///< kinetic_energy_ratio() at the end
};

/** @brief Runs `sim` (with the gravity it has) until the kinetic energy per
 *  particle is below `tolerance` (checked every `check_interval` steps, not
 *  before `min_time`) or `max_time` has passed.
 *  @throws SimulationError on a blow-up, InputError on bad options. */
template <int Dim>
SettleResult settle(Simulation<Dim>& sim, const SettleOptions& options);

extern template std::size_t insert_random<2>(Simulation<2>&, const InsertionSpec&, std::mt19937_64&);
extern template std::size_t insert_random<3>(Simulation<3>&, const InsertionSpec&, std::mt19937_64&);
extern template double kinetic_energy_ratio<2>(const Simulation<2>&, double);
extern template double kinetic_energy_ratio<3>(const Simulation<3>&, double);
extern template SettleResult settle<2>(Simulation<2>&, const SettleOptions&);
extern template SettleResult settle<3>(Simulation<3>&, const SettleOptions&);

}  // namespace dem
