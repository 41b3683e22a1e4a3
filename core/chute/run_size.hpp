#pragma once
/** @file
 * @brief The size of a chute run before it is allocated: its particles,
 *  memory and time steps, the limits it is checked against, and a bound on
 *  its wall time; so that a mistyped --height, --length or --dt is refused
 *  at once instead of filling the memory or running for years.
 */
#include <string>

#include "core/geometry/base.hpp"
#include "core/chute/chute_config.hpp"

namespace dem {

/** @brief What a run will hold and do. */
struct RunSize {
  double n_flow = 0.0, n_base = 0.0;  ///< particles
  double steps = 0.0;                 ///< time steps at most (settling and the flow)
  /// Memory a particle takes with its neighbour lists and contacts, bytes (measured, docs/engine-speed.md).
  static constexpr double bytes_per_particle = 600.0;
  double particles() const { return n_flow + n_base; }
  /// "N particles (F flow, B base; about G GB) for up to S steps".
  std::string text() const;
};

/** @brief The run of `config` over `base`. */
template <int Dim>
RunSize chute_run_size(const ChuteConfig& config, const Base<Dim>& base);

/** @throws InputError saying the size, the limit passed and the options to
 *  check, when the run has more particles than `max_particles` or more
 *  steps than `max_steps` (`--max-particles`, `--max-steps`). */
void check_run_size(const RunSize& size, double max_particles, double max_steps);

/** @brief A bound on the wall time, "12 s", "3.4 min" or "2.1 h": at 10^7
 *  particle-steps per second and thread (the engine's speed on the
 *  development machine, docs/engine-speed.md). */
std::string run_time_bound(const RunSize& size, int threads);

}  // namespace dem
