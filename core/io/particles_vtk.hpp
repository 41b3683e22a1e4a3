#pragma once
/** @file
 * @brief ParaView time series of a simulation: one `.vtp` (VTK XML PolyData,
 *  VTK's writer) per snapshot and the `.pvd` collection that lists them.
 */
#include <string>
#include <utility>
#include <vector>

#include "core/engine/simulation.hpp"

namespace dem {

/** @brief Writes every particle as a point with point data `velocity`,
 *  `angular_velocity` (3 components; in 2D (0, 0, w)), `diameter`,
 *  `species`, `fixed` and `id`, atomically. Positions 3D (z = 0 in 2D).
 *  @throws IoError */
template <int Dim>
void write_particles_vtp(const Simulation<Dim>& sim, const std::string& path);

/** @brief Writes the ParaView collection of `(time, file)` snapshots (file
 *  names relative to the .pvd), atomically. @throws IoError */
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& snapshots);

extern template void write_particles_vtp<2>(const Simulation<2>&, const std::string&);
extern template void write_particles_vtp<3>(const Simulation<3>&, const std::string&);

}  // namespace dem
