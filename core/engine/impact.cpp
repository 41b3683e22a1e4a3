#include "core/engine/impact.hpp"

#include <cmath>

#include "core/common/errors.hpp"

namespace dem {

template <int Dim>
ImpactResult head_on_impact(const InteractionTable& table, int a, double d_a, int b, double d_b, bool fixed_b,
                            double v, double dt) {
  using Vec = typename DimTraits<Dim>::Vec;
  SimulationConfig config;
  config.dt = dt;
  Simulation<Dim> sim(SimulationBox<Dim>{}, table, config);
  Vec va = Vec::Zero(), vb = Vec::Zero(), xb = Vec::Zero();
  const double reach = 0.5 * (d_a + d_b);
  xb[0] = reach + 0.02 * d_a;
  va[0] = fixed_b ? v : (v / 2.0);
  vb[0] = fixed_b ? 0.0 : -(v / 2.0);
  sim.add_particle(Vec::Zero(), va, d_a, a);
  sim.add_particle(xb, vb, d_b, b, fixed_b);
  long in_contact = 0;
  bool touched = false;
  for (long s = 0; s < 1000000; ++s) {
    sim.step();
    const auto& p = sim.particles();
    const bool contact = (p.x[1] - p.x[0]).norm() < reach;
    in_contact += contact ? 1 : 0;
    touched = touched || contact;
    const double separating = p.v[1][0] - p.v[0][0];
    if (touched && (!contact || std::abs(separating) < 1e-6 * v)) {
      ImpactResult r;
      r.parted = !contact;
      r.restitution = r.parted ? separating / v : 0.0;
      r.duration = in_contact * dt;
      return r;
    }
  }
  throw SimulationError("head_on_impact: the particles did not part within a million steps");
}

template ImpactResult head_on_impact<2>(const InteractionTable&, int, double, int, double, bool, double, double);
template ImpactResult head_on_impact<3>(const InteractionTable&, int, double, int, double, bool, double, double);

}  // namespace dem
