#include "core/chute/run_size.hpp"

#include <iomanip>
#include <sstream>

#include "core/chute/chute_experiment.hpp"
#include "core/common/errors.hpp"

namespace dem {

std::string RunSize::text() const {
  std::ostringstream s;
  s << std::setprecision(3) << particles() << " particles (" << n_flow << " flow, " << n_base << " base; about "
    << particles() * bytes_per_particle / 1e9 << " GB) for up to " << steps << " steps";
  return s.str();
}

template <int Dim>
RunSize chute_run_size(const ChuteConfig& config, const Base<Dim>& base) {
  return {ChuteExperiment<Dim>::flow_particle_count(config, base), static_cast<double>(base.n_particles()),
          (config.settle_max_time + config.max_time) / config.dt};
}

void check_run_size(const RunSize& size, double max_particles, double max_steps) {
  std::ostringstream limit;
  limit << std::setprecision(3) << "the run: " << size.text() << ": ";
  if (!(size.particles() <= max_particles)) {
    limit << "more particles than --max-particles " << max_particles
          << " (check --height, --length, --width, --phi; raise --max-particles to run it)";
    throw InputError(limit.str());
  }
  if (!(size.steps <= max_steps)) {
    limit << "more steps than --max-steps " << max_steps
          << " (check --time, --settle-time, --dt; raise --max-steps to run it)";
    throw InputError(limit.str());
  }
}

std::string run_time_bound(const RunSize& size, int threads) {
  const double seconds = size.particles() * size.steps / (1e7 * threads);
  std::ostringstream bound;
  bound << std::setprecision(2);
  if (seconds < 120.0) bound << seconds << " s";
  else if (seconds < 7200.0) bound << seconds / 60.0 << " min";
  else bound << seconds / 3600.0 << " h";
  return bound.str();
}

template RunSize chute_run_size<2>(const ChuteConfig&, const Base<2>&);
template RunSize chute_run_size<3>(const ChuteConfig&, const Base<3>&);

}  // namespace dem
