#include "core/chute/chute_config.hpp"

#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/engine/laws/linear_spring_dashpot.hpp"
#include "core/engine/particles.hpp"

namespace dem {

namespace {

void require(bool ok, const char* option, double value, const char* what) {
  if (ok && std::isfinite(value)) return;
  std::ostringstream msg;
  msg << "--" << option << " " << what << ", got " << value;
  throw InputError(msg.str());
}

}  // namespace

double ChuteConfig::time_unit() const { return std::sqrt(dp / g); }

double ChuteConfig::linear_stiffness() const {
  const double m = particle_mass(dp, Material{}.density);
  if (stiffness > 0.0) return stiffness;
  if (collision_time > 0.0) return LinearSpringDashpot::stiffness_for(collision_time, e_flow, m / 2.0);
  return 2e5 * m * g / dp;
}

void ChuteConfig::validate() const {
  require(dp > 0.0, "dp", dp, "must be positive");
  require(length_dp > 0.0, "length", length_dp, "(in d_p) must be positive");
  require(width_dp > 0.0, "width", width_dp, "(in d_p) must be positive");
  require(height_dp > 0.0, "height", height_dp, "(flow height in d_p) must be positive");
  require(packing > 0.0 && packing < 0.9, "packing", packing, "must lie in (0, 0.9)");
  require(theta_deg == 0.0 || (theta_deg > 0.0 && theta_deg < 90.0), "theta", theta_deg,
          "(degrees) must lie in (0, 90)");
  require(g > 0.0, "g", g, "must be positive");
  require(dt > 0.0, "dt", dt, "must be positive");
  require(dt_retries >= 0 && dt_retries <= 10, "retry-dt", dt_retries, "must lie in 0..10");
  require(mu_flow >= 0.0, "mu-flow", mu_flow, "must not be negative");
  require(mu_base >= 0.0, "mu-base", mu_base, "must not be negative");
  require(e_flow > 0.0 && e_flow <= 1.0, "e-flow", e_flow, "must lie in (0, 1]");
  require(e_base > 0.0 && e_base <= 1.0, "e-base", e_base, "must lie in (0, 1]");
  require(stiffness >= 0.0, "stiffness", stiffness, "(N/m) must not be negative");
  require(collision_time >= 0.0, "collision-time", collision_time, "(s) must not be negative");
  if (stiffness > 0.0 && collision_time > 0.0)
    throw InputError("--stiffness and --collision-time both set the linear law's stiffness: give one");
  if (law != ContactLaw::linear && (stiffness > 0.0 || collision_time > 0.0))
    throw InputError("--stiffness and --collision-time are the linear law's: add --law linear");
  require(tangential_stiffness_ratio > 0.0 && tangential_stiffness_ratio <= 10.0, "tangential-stiffness-ratio",
          tangential_stiffness_ratio, "must lie in (0, 10]");
  require(rolling_flow >= 0.0, "rolling-friction", rolling_flow, "must not be negative");
  require(rolling_base >= 0.0, "rolling-friction-base", rolling_base, "must not be negative");
  require(settle_tolerance > 0.0, "settle-tolerance", settle_tolerance, "must be positive");
  require(settle_max_time > 0.0, "settle-time", settle_max_time, "must be positive");
  require(max_time > 0.0, "time", max_time, "must be positive");
  require(steady_window > 0.0, "steady-window", steady_window, "must be positive");
  require(steady_tolerance > 0.0, "steady-tolerance", steady_tolerance, "must be positive");
  require(measure_window > 0.0, "measure-window", measure_window, "must be positive");
  require(stress_interval >= 1 && stress_interval <= 1000000, "stress-interval", stress_interval,
          "must be a number of time steps from 1 to 10^6");
  require(sample_interval > 0.0 && sample_interval <= steady_window / 4.0, "sample-interval",
          sample_interval, "must be positive and at most a quarter of --steady-window");
  require(snapshot_interval >= 0.0, "snapshot-interval", snapshot_interval, "must not be negative");
  require(checkpoint_interval >= 0.0, "checkpoint-interval", checkpoint_interval,
          "must not be negative");
  require(profile_spacing > 0.0 && profile_spacing <= 1.0, "profile-spacing", profile_spacing,
          "must lie in (0, 1]");
  require(kernel_width > 0.0 && kernel_width <= 5.0, "kernel-width", kernel_width,
          "must lie in (0, 5]");
  if (dt * 10.0 > sample_interval * time_unit())
    throw InputError("--dt must be at most a tenth of the sample interval");
}

}  // namespace dem
