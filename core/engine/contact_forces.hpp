#pragma once
/** @file
 * @brief The contact force loop: particle pairs of the neighbour list and
 *  particle-wall contacts, Hertz-Mindlin (hertz_mindlin.hpp), in parallel.
 */
#include <array>
#include <utility>
#include <vector>

#include "core/engine/hertz_mindlin.hpp"
#include "core/engine/material.hpp"
#include "core/engine/neighbor_list.hpp"
#include "core/engine/particles.hpp"
#include "core/engine/plane_wall.hpp"

namespace dem {

/// Working set (bytes of the particle arrays and of the neighbour list, its
/// history included) from which the contact pass prefetches the neighbours'
/// data. Below, the working set stays in the last-level cache and the
/// prefetch instructions only cost; above, it runs from memory and they pay.
/// Measured on chute3d and its tilings (bench_engine --tiles, one thread,
/// medians of three alternating pairs, round 6; docs/engine-speed.md, "Box size"):
/// without it 14,060 particles (5 MB) run 12 % faster, 28,120 (10 MB) 8 %,
/// 56,240 (17 MB) 6 %; with it 84,360 (26 MB) 18 % faster, 112,480 14 %,
/// 126,540 (39 MB) 15 %, 1.1 million 23 % (round 4). Where the step lies
/// depends on the last-level cache (32 MiB here, shared with other tenants).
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
   *  neighbours' data: speed only, the forces are bitwise the same. */
  explicit ContactForces(const InteractionTable& table,
                         std::size_t prefetch_from_bytes = default_prefetch_from_bytes);

  /** @brief Computes every contact force of this step and advances the
   *  tangential springs by `dt`. */
  ContactStats compute(Particles<Dim>& p, NeighborList<Dim>& list,
                       const std::vector<PlaneWall>& walls, double dt);

  /** @brief Energy stored in the normal and tangential springs of every
   *  contact at the current positions (changes nothing). */
  double elastic_energy(const Particles<Dim>& p, const NeighborList<Dim>& list,
                        const std::vector<PlaneWall>& walls) const;

  /** @brief Every contact at the current positions, each once, with the
   *  force the last pass gave it (HertzMindlinPair::force_of_spring), after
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

  const HertzMindlinPair& coefficients(int a, int b) const { return coeff_[a * n_species_ + b]; }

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
    /// separation (one array per axis).
    std::vector<int> contact_i, contact_j;
    std::vector<std::size_t> contact_e;
    std::array<std::vector<double>, Dim> dx;
    std::vector<std::size_t> stale;  ///< entries apart with a spring left
  };
  /// Pair forces of particles [i_begin, i_end): added into p.f / p.torque
  /// for particles of that range, queued in `scratch.remote` for the others.
  /// `Prefetch`: fetch the neighbours' data ahead (large systems, see
  /// default_prefetch_from_bytes).
  template <bool Prefetch>
  void pair_forces(Particles<Dim>& p, NeighborList<Dim>& list, std::size_t i_begin,
                   std::size_t i_end, double dt, Scratch& scratch, ContactStats& st) const;

  int n_species_;
  std::vector<HertzMindlinPair> coeff_;
  std::size_t prefetch_from_bytes_;
  bool tangential_damping_ = false;  ///< some pair has it: the scalar contact law
  std::vector<Scratch> scratch_;     ///< per thread
  std::vector<ContactStats> per_thread_;
  std::vector<std::size_t> split_;  ///< particle ranges of the threads
  std::vector<std::vector<Vec>> wall_xi_;  ///< per wall, per particle
};

extern template class ContactForces<2>;
extern template class ContactForces<3>;

}  // namespace dem
