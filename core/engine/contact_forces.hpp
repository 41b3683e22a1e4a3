#pragma once
/** @file
 * @brief The contact force loop: particle pairs of the neighbour list and
 *  particle-wall contacts, under any contact law (laws/), in parallel.
 */
#include <array>
#include <utility>
#include <vector>

#include "core/engine/contact_law.hpp"
#include "core/engine/law_pass.hpp"
#include "core/engine/material.hpp"
#include "core/engine/narrow_phase.hpp"
#include "core/engine/neighbor_list.hpp"
#include "core/engine/particles.hpp"
#include "core/engine/plane_wall.hpp"

namespace dem {

/// Working set (bytes of the particle arrays and of the neighbour list, its
/// history included) from which the contact pass prefetches the neighbours'
/// data. Below, the working set stays in the last-level cache and the
/// prefetch instructions only cost; above, it runs from memory and they pay
/// (measured on chute3d and its tilings, bench_engine --tiles:
/// docs/engine-speed.md, "Box size"). Where the step lies depends on the
/// last-level cache.
inline constexpr std::size_t default_prefetch_from_bytes = 20u << 20;

/** @brief What a force pass saw: the deepest overlap (relative to the
 *  smaller diameter) and its pair, for blow-up detection. */
struct ContactStats {
  double max_overlap = 0.0;  ///< overlap / smaller diameter
  int i = -1, j = -1;        ///< j = -1 - wall index for a wall contact
  std::size_t n_contacts = 0;
};

/** @brief One contact as the last force pass saw it (ContactForces::contacts). */
template <int Dim>
struct ContactSample {
  std::size_t i = 0;  ///< the particle the force acts on
  int j = 0;          ///< the other particle, or -1 - wall index
  typename DimTraits<Dim>::Vec force;   ///< on i, N (2D: N of the spheres' law as well)
  typename DimTraits<Dim>::Vec branch;  ///< from j's centre (its periodic image), or the wall's contact point, to i's
};

/** @brief Adds the contact forces and torques to `p.f` and `p.torque`.
 *
 * The law is the table's (InteractionTable::law, with the rolling
 * resistance and tangential damping its pairs ask for); the pairs run
 * through the vector law pass of the machine's instruction set
 * (law_pass.hpp), the walls and the diagnostics through the same law
 * source one contact at a time.
 *
 * OpenMP over fixed particle ranges: each thread adds into the forces of
 * its own range and queues its contributions to later ranges, which are
 * added after the pass in thread order; so the same input and thread count
 * give bitwise identical forces. */
template <int Dim>
class ContactForces {
 public:
  using Vec = typename DimTraits<Dim>::Vec;
  using Omega = typename DimTraits<Dim>::Omega;

  /** @param prefetch_from_bytes working set (Particles::memory_bytes() +
   *  NeighborList::memory_bytes()) from which the pass prefetches the
   *  neighbours' data: speed only, the forces are bitwise the same.
   *  @param isa the instruction set of the law pass (simd_isa(): the best of
   *  this machine, or DEM_SIMD's) */
  explicit ContactForces(const InteractionTable& table,
                         std::size_t prefetch_from_bytes = default_prefetch_from_bytes,
                         SimdIsa isa = simd_isa());

  /** @brief Computes every contact force of this step and advances the
   *  tangential springs by `dt`.
   *  @param motion_written the motion records (motion_records()) already
   *  hold every particle's present velocities, radius and inverse mass,
   *  written since the last change of `p` by whoever changed it (the
   *  integrator's kick-drift pass): the pass does not write them again. */
  ContactStats compute(Particles<Dim>& p, NeighborList<Dim>& list,
                       const std::vector<PlaneWall>& walls, double dt, bool motion_written = false);

  /** @brief The law pass's motion records (MotionRecord, stride
   *  MotionRecord<Dim>::stride) sized for `n` particles, for a pass that
   *  changes the velocities to write as it goes (then compute() with
   *  `motion_written`). */
  double* motion_records(std::size_t n) {
    motion_.resize(n * MotionRecord<Dim>::stride);
    return motion_.data();
  }

  /** @brief Energy stored in the normal and tangential springs of every
   *  contact at the current positions (changes nothing). */
  double elastic_energy(const Particles<Dim>& p, const NeighborList<Dim>& list,
                        const std::vector<PlaneWall>& walls) const;

  /** @brief Every contact at the current positions, each once, with the
   *  force the last pass gave it (spring_force(), contact_law.hpp), after
   *  a full step of `dt`: the pass saw the half-step velocities, recovered
   *  as \f$v - \tfrac{dt}{2} f/m\f$ and \f$\omega - \tfrac{dt}{2}\tau/I\f$ from
   *  the forces and torques of that pass. So the contacts' forces add up to
   *  each particle's force less its weight, to round-off. Changes nothing
   *  but `out` (cleared, its capacity kept: no allocation once grown). */
  void contacts(const Particles<Dim>& p, const NeighborList<Dim>& list, const std::vector<PlaneWall>& walls,
                double dt, std::vector<ContactSample<Dim>>& out) const;

  /** @brief Follows a reordering of the particles (wall springs). */
  void permute(const std::vector<std::size_t>& order) {
    for (auto& springs : wall_xi_) {
      if (springs.size() != order.size()) continue;
      const auto copy = springs;
      for (std::size_t k = 0; k < order.size(); ++k) springs[k] = copy[order[k]];
    }
  }

  /** @brief Tangential springs of the wall contacts: per wall, per particle
   *  index (empty before the first pass). For checkpoints. */
  const std::vector<std::vector<Vec>>& wall_springs() const { return wall_xi_; }
  void set_wall_springs(std::vector<std::vector<Vec>> springs) { wall_xi_ = std::move(springs); }

  const LawCoefficients<double>& coefficients(int a, int b) const { return coeff_[a * n_species_ + b]; }
  ContactLaw law() const { return law_; }
  /// ContactFeature bits: rolling resistance, tangential damping.
  int features() const { return features_; }
  SimdIsa isa() const { return isa_; }

 private:
  /// A contribution to a particle beyond the range of the thread computing it.
  struct Remote {
    int j;
    Vec f;
    Omega t;
  };
  /// Per-thread buffers, kept between passes.
  struct Scratch {
    std::vector<Remote> remote;  ///< contributions beyond the thread's range
    /// Touching pairs of a chunk of particles: owner, neighbour, list entry,
    /// separation (one array per axis); then what the law gave them.
    std::vector<int> contact_i, contact_j;
    std::vector<std::size_t> contact_e;
    std::array<std::vector<double>, Dim> dx, force;
    std::array<std::vector<double>, Dim == 3 ? 3 : 1> lever_i, lever_j, rolling;
    std::vector<double> overlap, d_min;
    std::vector<std::size_t> stale;  ///< entries apart with a spring left
    /// The particles after the thread's range that its entries reach, as
    /// found for the range ending at reach_from in the list of build
    /// reach_build; `reached` marks them, from reach_from.
    std::vector<int> reach;
    std::vector<std::uint8_t> reached;
    std::size_t reach_from = 0;
    long reach_build = -1;
    void reserve(std::size_t n);
  };
  /// Pair forces of particles [i_begin, i_end): added into p.f / p.torque
  /// for particles of that range, queued in `scratch.remote` for the others.
  void pair_forces(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t i_begin, std::size_t i_end,
                   double dt, bool prefetch, Scratch& scratch, ContactStats& st) const;
  /// Narrow phase of the particles [c0, c1): the touching pairs into
  /// `scratch` (their number returned), the springs of pairs that came apart
  /// cleared. `Prefetch`: fetch the neighbours' data ahead (large systems,
  /// see default_prefetch_from_bytes).
  template <bool Prefetch>
  std::size_t touching_pairs(const Particles<Dim>& p, NeighborList<Dim>& list, std::size_t c0, std::size_t c1,
                             std::size_t i_end, Scratch& scratch) const;
  /// The same through the vector narrow phase (narrow_), without prefetch.
  std::size_t touching_pairs_vector(NeighborList<Dim>& list, std::size_t c0, std::size_t c1, Scratch& scratch) const;
  /// Clears the springs of the `n_stale` entries of `scratch.stale` (pairs apart).
  static void clear_stale(NeighborList<Dim>& list, const Scratch& scratch, std::size_t n_stale);
  /// The law's forces of the first `n_c` touching pairs added to the
  /// particles (or queued for those beyond `i_end`), in pair order.
  void scatter(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t n_c, std::size_t i_end, Scratch& scratch,
               ContactStats& st) const;
  /// With `positions` (the vector narrow phase runs), the position records
  /// (NarrowPhaseArgs::position) of particles [i_begin, i_end) from `p`;
  /// and unless `motion_written`, the law pass's motion records
  /// (LawPassArgs::motion).
  void write_records(const Particles<Dim>& p, std::size_t i_begin, std::size_t i_end, bool positions,
                     bool motion_written);
  /// Asks the cache for the records of the particles after [i_begin, i_end)
  /// that the range's entries reach (the layer where the next thread's
  /// range begins), before the pass needs them at its end: written by
  /// the other thread, they would otherwise cross between the cores one
  /// demand miss at a time. `positions`: the position records too.
  void prefetch_reach(const NeighborList<Dim>& list, std::size_t i_begin, std::size_t i_end, bool positions,
                      Scratch& scratch) const;
  /// Contacts with the walls (each particle against each plane).
  void wall_forces(Particles<Dim>& p, const std::vector<PlaneWall>& walls, double dt, ContactStats& stats);

  int n_species_;
  ContactLaw law_;
  int features_ = 0;  ///< ContactFeature bits some pair needs
  std::vector<LawCoefficients<double>> coeff_;
  std::size_t prefetch_from_bytes_;
  SimdIsa isa_;
  std::size_t lanes_;  ///< the law pass's batch: the contacts are padded to a multiple of it
  LawPass<Dim> law_pass_;
  std::vector<Scratch> scratch_;     ///< per thread
  std::vector<ContactStats> per_thread_;
  std::vector<std::size_t> split_;  ///< particle ranges of the threads
  std::vector<std::vector<Vec>> wall_xi_;  ///< per wall, per particle
  std::vector<double> motion_;  ///< LawPassArgs::motion of every particle, written at the start of each pass
  NarrowPhase<Dim> narrow_ = nullptr;  ///< the vector narrow phase, where the instruction set has one
  std::vector<double> position_;       ///< its NarrowPhaseArgs::position, written with motion_
  std::array<double, Dim * 32> shift_table_{};  ///< its NarrowPhaseArgs::shift_table
};

extern template class ContactForces<2>;
extern template class ContactForces<3>;

}  // namespace dem
