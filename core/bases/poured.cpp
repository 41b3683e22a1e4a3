#include "core/bases/poured.hpp"

#include <iomanip>
#include <cmath>
#include <random>
#include <sstream>

#include "core/engine/sampling.hpp"
#include "core/common/errors.hpp"
#include "core/engine/simulation.hpp"
#include "core/engine/threads.hpp"

namespace dem {

const char* trim_name(Trim t) { return t == Trim::centre ? "centre" : "top"; }

template <int Dim>
PouredBase<Dim> poured_base(double d, double hb, typename DimTraits<Dim>::Lateral box,
                            unsigned seed, const PourOptions& pour, const BaseProgress& progress) {
  constexpr int y = DimTraits<Dim>::vertical_axis;
  if (!(d > 0.0)) throw InputError("poured base: the diameter d must be positive");
  if (!(hb >= d * (1.0 - 1e-12)))
    throw InputError("poured base: H_b must be at least d (one layer)");
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (!(box[k] >= d)) throw InputError("poured base: the box is smaller than a particle");
  if (!(pour.mu >= 0.0 && std::isfinite(pour.mu)))
    throw InputError("--pour-mu must not be negative, got " + std::to_string(pour.mu));
  if (!(pour.e > 0.0 && pour.e <= 1.0)) throw InputError("--pour-e must lie in (0, 1], got " + std::to_string(pour.e));
  // The pour runs on one thread whatever the caller's setting: a DEM pouring
  // is chaotic, so the round-off of another force summation order (another
  // thread count) gives another realisation (docs/commands.md, `base`). On one thread a base is a function of its recipe, its seed
  // and the program, and `base` gives the base the chute pours. Its loops
  // are short: two threads gain little and lose much on a busy core.
  const ThreadCountScope one_thread(1);
  SimulationConfig config;
  config.dt = 1e-5 * d / 0.005;
  PairProperties contact;
  contact.friction = pour.mu;
  contact.restitution = pour.e;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(PeriodicBox<Dim>{box}), InteractionTable(1, Material{}, contact),
                      config);
  sim.add_wall(PlaneWall{y, -hb, 1, 0});
  sim.set_gravity(9.81, 0.0);

  // Enough for a packing of 0.6 up to hb + 1.5 d, inserted loosely above the wall.
  const double measure = box.prod() * (Dim == 3 ? 1.0 : d);  // a 2D slab one disc thick
  const double volume = DimTraits<3>::particle_volume(d);
  const auto n = static_cast<std::size_t>(std::ceil(0.6 * measure * (hb + 1.5 * d) / volume));
  std::mt19937_64 rng(seed);
  InsertionSpec spec;
  spec.d = d;
  spec.y_min = -hb + 0.5 * d;
  double height = 2.5 * (hb + 1.5 * d);
  std::size_t placed = 0;
  for (int round = 0; placed < n && round < 20; ++round) {
    spec.n = n - placed;
    spec.y_max = spec.y_min + height;
    placed += insert_random(sim, spec, rng);
    spec.y_min = spec.y_max;  // the next round above the previous one
    height = std::max(height / 2.0, 2.0 * d);
  }
  if (placed < n) throw SimulationError("poured base: could not insert the particles to pour");

  SettleOptions settle_options;
  settle_options.tolerance = 1e-5;
  settle_options.min_time = 0.05;
  settle_options.max_time = 2.0;
  if (progress)
    settle_options.on_check = [&](double t, double ratio) {
      std::ostringstream line;
      line << std::setprecision(3) << "pouring the base: " << placed << " particles, t = " << t << " s of at most "
           << settle_options.max_time << " s, kinetic energy " << ratio << " m g d per particle (at rest below "
           << settle_options.tolerance << ")";
      progress(line.str());
    };
  const SettleResult rest = settle(sim, settle_options);

  PouredBase<Dim> out;
  out.n_poured = placed;
  out.settle_time = rest.time;
  out.at_rest = rest.at_rest;
  out.base.box.length = box;
  out.base.wall = -hb;
  const auto& p = sim.particles();
  // Insertion order (the stable id), so that a seed gives the same file.
  std::vector<BaseParticle<Dim>> kept(p.size());
  std::vector<char> keep(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double top = p.x[i][y] + (pour.trim == Trim::top ? p.radius[i] : 0.0);
    if (top > 0.0) continue;  // the trimming rule: tops (or centres) above y = 0 go
    BaseParticle<Dim> b;
    b.centre = p.x[i];
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      const int a = DimTraits<Dim>::lateral_axes[k];
      b.centre[a] = PeriodicBox<Dim>::wrap(b.centre[a], box[k]);
    }
    b.diameter = 2.0 * p.radius[i];
    kept[p.id[i]] = b;
    keep[p.id[i]] = 1;
  }
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (keep[i]) out.base.particles.push_back(kept[i]);
  std::ostringstream m;
  m << "poured (" << placed << " particles onto the wall at y = -" << hb / d
    << " d";
  if (pour.mu != PourOptions{}.mu || pour.e != PourOptions{}.e) m << ", contacts mu = " << pour.mu << ", e = " << pour.e;
  m << ", settled in " << rest.time << " s of simulated time) and trimmed ("
    << (pour.trim == Trim::top ? "tops" : "centres") << " above y = 0 removed)";
  out.method = m.str();
  if (!rest.at_rest) {
    std::ostringstream s;
    s << "the pour was not at rest after " << rest.time << " s (kinetic energy " << rest.energy_ratio
      << " m g d per particle); trimmed as it was";
    out.notes.push_back(s.str());
  }
  if (out.base.particles.empty())
    throw SimulationError("poured base: no particle lies below y = 0 after the pour");
  return out;
}

template PouredBase<2> poured_base<2>(double, double, DimTraits<2>::Lateral, unsigned, const PourOptions&,
                                      const BaseProgress&);
template PouredBase<3> poured_base<3>(double, double, DimTraits<3>::Lateral, unsigned, const PourOptions&,
                                      const BaseProgress&);

}  // namespace dem
