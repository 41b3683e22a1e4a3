#pragma once
/** @file
 * @brief Particles<Dim>: the state of every particle, as arrays.
 */
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/geometry/dim_traits.hpp"

namespace dem {

/** @brief Moment of inertia of a particle: a sphere's, 2/5 m r^2 (default,
 *  also LAMMPS's in 2D), or, in 2D, a disc's, 1/2 m r^2. The mass is always
 *  that of a sphere of the same diameter. */
enum class Inertia { sphere, disc };

/** @brief Mass of a particle of diameter `d` and density `rho`: a sphere's, in
 *  both dimensions. */
inline double particle_mass(double d, double rho) { return rho * DimTraits<3>::particle_volume(d); }

/** @brief Structure of arrays of positions, velocities, angular velocities,
 *  forces, torques and per-particle constants. Fixed particles (the base)
 *  have zero inverse mass: they never move but take part in contacts, where
 *  the effective mass is the moving particle's. A fixed particle is held
 *  whole (`fixed` = held: zero inverse inertia, it never turns) or held in
 *  place but free to turn (`fixed` = turning: its own moment of inertia,
 *  turned by the contact torques; LAMMPS's `setforce 0 0 0` under
 *  `nve/sphere`). */
template <int Dim>
struct Particles {
  using Vec = typename DimTraits<Dim>::Vec;
  using Omega = typename DimTraits<Dim>::Omega;

  std::vector<Vec> x, v, f;
  std::vector<Omega> w, torque;
  std::vector<double> radius, inv_mass, inv_inertia;
  std::vector<int> species;
  /// 0 free; held or turning (both do not translate: test it as a bool).
  std::vector<std::uint8_t> fixed;
  static constexpr std::uint8_t held = 1, turning = 2;
  /// Insertion index of each particle: stable across spatial reordering.
  std::vector<std::size_t> id;

  std::size_t size() const { return x.size(); }

  /// Bytes held by the arrays.
  std::size_t memory_bytes() const {
    return (x.capacity() + v.capacity() + f.capacity()) * sizeof(Vec) +
           (w.capacity() + torque.capacity()) * sizeof(Omega) +
           (radius.capacity() + inv_mass.capacity() + inv_inertia.capacity()) * sizeof(double) +
           species.capacity() * sizeof(int) + fixed.capacity() + id.capacity() * sizeof(std::size_t);
  }

  /** @brief Reorders every array: particle `order[k]` becomes particle `k`. */
  void permute(const std::vector<std::size_t>& order) {
    auto apply = [&](auto& a) {
      auto copy = a;
      for (std::size_t k = 0; k < order.size(); ++k) a[k] = copy[order[k]];
    };
    apply(x), apply(v), apply(f), apply(w), apply(torque), apply(radius), apply(inv_mass);
    apply(inv_inertia), apply(species), apply(fixed), apply(id);
  }

  /** @brief Appends a particle of diameter `d` and density `rho`; returns its index. */
  std::size_t add(const Vec& position, const Vec& velocity, double d, double rho, int s,
                  bool is_fixed, Inertia inertia, bool turns = false) {
    const double r = d / 2.0;
    const double m = particle_mass(d, rho);
    const double kappa = inertia == Inertia::disc ? 0.5 : 0.4;
    x.push_back(position);
    v.push_back(is_fixed ? Vec::Zero() : velocity);
    f.push_back(Vec::Zero());
    w.push_back(DimTraits<Dim>::zero_omega());
    torque.push_back(DimTraits<Dim>::zero_omega());
    radius.push_back(r);
    inv_mass.push_back(is_fixed ? 0.0 : 1.0 / m);
    inv_inertia.push_back(is_fixed && !turns ? 0.0 : 1.0 / (kappa * m * r * r));
    species.push_back(s);
    fixed.push_back(is_fixed ? (turns ? turning : held) : 0);
    id.push_back(id.size());
    return x.size() - 1;
  }

  double mass(std::size_t i, double rho) const {
    return fixed[i] ? particle_mass(2.0 * radius[i], rho) : 1.0 / inv_mass[i];
  }
};

}  // namespace dem
