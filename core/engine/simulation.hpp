#pragma once
/** @file
 * @brief Simulation<Dim>: particles, neighbour list, contact forces, walls,
 *  gravity and the integrator composed into a time step.
 */
#include <string>
#include <vector>

#include "core/engine/box.hpp"
#include "core/engine/contact_forces.hpp"
#include "core/engine/material.hpp"
#include "core/engine/neighbor_list.hpp"
#include "core/engine/particles.hpp"
#include "core/engine/plane_wall.hpp"
#include "core/engine/velocity_verlet.hpp"

namespace dem {

/// Steps between spatial sorts in flows (SimulationConfig::reorder_interval
/// of chute runs and of the engine benchmark): a particle moving at 1 m/s
/// travels 2 d between sorts at the paper's dt.
inline constexpr int flow_reorder_interval = 1000;

/** @brief Run parameters (SI units; defaults of the paper, section II.A). */
struct SimulationConfig {
  double dt = 1e-5;             ///< time step, s
  double skin = 0.0;            ///< neighbour skin, m; 0: a tenth of the largest diameter
  double overlap_limit = 0.2;   ///< blow-up: overlap above this fraction of d (see blow_up_step)
  Inertia inertia = Inertia::sphere;
  /// Sort the particles spatially at every step that is a multiple of this
  /// (0: never). Keeps memory access local, and the threads' particle
  /// ranges compact; particle indices then change, `Particles::id` does
  /// not. A function of the step count, so a restart sorts at the same
  /// steps as the unbroken run.
  int reorder_interval = 0;
  /// Working set from which the contact pass prefetches the neighbours'
  /// data (ContactForces): speed only, the trajectory is bitwise the same.
  std::size_t prefetch_from_bytes = default_prefetch_from_bytes;
  /// Instruction set of the contact law's vector pass (law_pass.hpp): the
  /// trajectory is bitwise reproducible for one, differs by round-off
  /// between them.
  SimdIsa isa = simd_isa();
  /** @throws InputError naming the bad value. */
  void validate() const;
};

/** @brief The blow-up test on speed: the largest distance, m, a particle may
 *  move in one step, half the overlap limit (a fraction of d) of the
 *  smallest diameter `d_min`. Two particles approaching each other head-on
 *  faster would close more than the overlap limit within one step, so the
 *  overlap test could no longer see a collision go wrong. The speed itself
 *  is no test: a plug sliding fast and uniformly (50 m/s on a flat plane)
 *  is not blowing up; the neighbour list follows it by rebuilding as often
 *  as its rule asks (NeighborList), at every step if need be. */
inline double blow_up_step(double overlap_limit, double d_min) { return 0.5 * overlap_limit * d_min; }

/** @brief Energies of the system, J. */
struct Energy {
  double translational = 0.0, rotational = 0.0, potential = 0.0, elastic = 0.0;
  double total() const { return translational + rotational + potential + elastic; }
  double kinetic() const { return translational + rotational; }
};

/** @brief The contact history of a simulation, keyed by particle ids:
 *  pair springs and, per wall, the spring of each particle (index = id). */
template <int Dim>
struct ContactHistory {
  std::vector<PairSpring<Dim>> pairs;
  std::vector<std::vector<typename DimTraits<Dim>::Vec>> walls;
  /// The neighbour list's state (its positions empty: the list is built
  /// afresh at the next step, as after a checkpoint of format 6 or older).
  typename NeighborList<Dim>::BuildState list;
};

/** @brief A DEM simulation of spheres (3D) or discs (2D). */
template <int Dim>
class Simulation {
 public:
  using Vec = typename DimTraits<Dim>::Vec;

  Simulation(const SimulationBox<Dim>& box, const InteractionTable& table,
             const SimulationConfig& config);

  /** @brief Adds a particle of diameter `d` and the given species;
   *  `fixed` particles never translate, and never turn unless `turns`
   *  (held in place, turned by the contact torques with their own moment
   *  of inertia). @return its index. */
  std::size_t add_particle(const Vec& x, const Vec& v, double d, int species, bool fixed = false,
                           bool turns = false);
  void add_wall(const PlaneWall& wall);
  /** @brief Gravity of magnitude g tilted by theta in the x-y plane:
   *  \f$g(\sin\theta, -\cos\theta[, 0])\f$. Can change during a run. */
  void set_gravity(double g, double theta_rad);
  void set_gravity(const Vec& g) { gravity_ = g; }

  /** @brief One velocity-Verlet step. @throws SimulationError on a blow-up. */
  void step();
  /** @brief `n_steps` steps, bitwise as many calls of step(); the second
   *  half kick of a step and the first of the next share a pass. */
  void run(long n_steps);

  /** @brief Sorts the particles spatially now (as reorder_interval does at
   *  its steps: the open axes slowest, in cells of two diameters); the
   *  list, its history and the wall springs follow. Changes the order of
   *  the force sums, hence the round-off: a run that does it is not bitwise
   *  one that does not. */
  void sort_particles();
  /** @brief The springs of every contact now, keyed by particle ids, and
   *  the neighbour list's state. */
  ContactHistory<Dim> contact_history() const;
  /** @brief Restart: sets the clock and the contact history. With the
   *  list's state (`history.list`, of these particles in this order), the
   *  list is the saved run's again (NeighborList::resume) and the run
   *  continues bitwise as the saved one did, from whatever step it was
   *  saved at; without it, the list is built at the next force computation
   *  (the positions wrapped), a valid continuation but not the saved run's.
   *  The caller has restored every array of particles() (same particles,
   *  forces and torques of the last step included): they are taken as the
   *  current forces, as after an uninterrupted step. */
  void restore(double time, long n_steps, const ContactHistory<Dim>& history);
  const Vec& gravity() const { return gravity_; }

  double time() const { return time_; }
  long n_steps() const { return steps_; }
  double dt() const { return config_.dt; }
  /** @brief The species, their materials and pair properties. */
  const InteractionTable& interactions() const { return table_; }
  /** @brief Energies now (computes the forces first if they are stale). */
  Energy energy();
  Particles<Dim>& particles() { return p_; }
  const Particles<Dim>& particles() const { return p_; }
  const SimulationBox<Dim>& box() const { return box_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const ContactStats& contact_stats() const { return stats_; }
  const NeighborList<Dim>& neighbor_list() const { return list_; }
  /** @brief The smallest diameter of the particles added so far, m (0: none). */
  double d_min() const { return d_min_; }
  const ContactForces<Dim>& contact_forces() const { return forces_; }
  /** @brief Every contact with the force of the last step, into `out`
   *  (ContactForces::contacts). */
  void contacts(std::vector<ContactSample<Dim>>& out) const { forces_.contacts(p_, list_, walls_, config_.dt, out); }
  std::vector<ContactSample<Dim>> contacts() const {
    std::vector<ContactSample<Dim>> out;
    contacts(out);
    return out;
  }

  /** @brief A warning (at most one) when dt exceeds the law's stable step
   *  (a tenth of its collision time; Hertz's at 1 m/s) of the smallest
   *  moving particle's shortest contact (with its like, the largest fixed
   *  particle, each wall) or, for Hertz, a fifth of that particle's
   *  Rayleigh time: both measures, and the largest step that satisfies
   *  them. None while nothing moves. */
  std::vector<std::string> time_step_warnings() const;

 private:
  /// Forces of the current positions; `drift` given: the drift pass has
  /// already reset the forces, measured the displacements and written the
  /// contact pass's motion records.
  void compute_forces(const DriftStats<Dim>* drift = nullptr);
  /// Kicks (1 or 2, see VelocityVerlet::kick_drift_reset), drift, clock,
  /// blow-up checks and the new forces: all of a step but its last kick.
  void advance(int kicks);
  [[noreturn]] void blow_up(const std::string& what, int i) const;

  SimulationBox<Dim> box_;
  InteractionTable table_;
  SimulationConfig config_;
  Particles<Dim> p_;
  NeighborList<Dim> list_;
  ContactForces<Dim> forces_;
  std::vector<PlaneWall> walls_;
  Vec gravity_ = Vec::Zero();
  ContactStats stats_;
  bool forces_valid_ = false;
  bool rebuild_requested_ = false;
  double d_max_ = 0.0;  ///< largest diameter so far
  double d_min_ = 0.0;  ///< smallest diameter so far (0: none yet)
  long last_reorder_step_ = -1;
  double time_ = 0.0;
  long steps_ = 0;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace dem
