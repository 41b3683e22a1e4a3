#pragma once
/** @file
 * @brief ParaView time series of a simulation: one `.vtp` (VTK XML PolyData,
 *  VTK's writer) per snapshot and the `.pvd` collection that lists them.
 */
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/engine/simulation.hpp"

namespace dem {

/** @brief What a snapshot says of itself beyond its particles (field data). */
struct SnapshotInfo {
  /// Simulated time since the tilt, s; NaN before it (the settling).
  double time_after_tilt = std::numeric_limits<double>::quiet_NaN();
};

/** @brief Writes every particle as a point with point data `velocity`
 *  (m/s), `angular_velocity` (rad/s, 3 components; in 2D (0, 0, w)),
 *  `diameter` (m), `species` (0 flow, 1 base), `fixed` (0 free, 1 held, 2
 *  held but turning) and `id`, and field data `TimeValue` (the simulated
 *  time, s, which ParaView reads as the file's time), `time_after_tilt`
 *  (s, NaN before the tilt), `box_length` (m, x y z: the periodic lengths,
 *  0 along the open vertical axis), `periodic` (1 along a periodic axis)
 *  and `wall_y` (m, the height of each flat wall), atomically. Positions
 *  3D (z = 0 in 2D). @throws IoError */
template <int Dim>
void write_particles_vtp(const Simulation<Dim>& sim, const std::string& path, const SnapshotInfo& info = {});

/** @brief Writes the ParaView collection of `(time, file)` snapshots (file
 *  names relative to the .pvd; times the simulated time, from the
 *  insertion), atomically; `tilt_time` (s; NaN: not tilted yet) is said in
 *  a comment of the file. @throws IoError */
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& snapshots,
               double tilt_time = std::numeric_limits<double>::quiet_NaN());

extern template void write_particles_vtp<2>(const Simulation<2>&, const std::string&, const SnapshotInfo&);
extern template void write_particles_vtp<3>(const Simulation<3>&, const std::string&, const SnapshotInfo&);

}  // namespace dem
