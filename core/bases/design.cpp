#include "core/bases/design.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/roughness/bounds.hpp"

namespace dem {

template <int Dim>
Design<Dim> design_base(const BaseRequest& request, std::optional<double> target,
                        const SlipThresholds& thresholds) {
  if (target && !(*target > 0.0 && *target <= 1.0))
    throw InputError("--target-ra must lie in (0, 1] (R_a is at most 1 by its definition, Eq. 1), got " +
                     std::to_string(*target));
  BaseRequest r = request;
  r.type = Dim == 3 ? BaseType::hex : BaseType::line;
  r.validate<Dim>();
  Design<Dim> out;
  out.target = target;

  struct Candidate {
    GeneratedBase<Dim> base;
    RoughnessReport<Dim> report;
  };
  auto evaluate = [&](double eps, int layers) {
    r.eps = eps;
    r.layers = layers;
    Candidate c{generate_base<Dim>(r), {}};
    c.report = measure_base(c.base, thresholds);
    ++out.evaluations;
    return c;
  };
  auto take = [&](Candidate&& c) {
    out.base = std::move(c.base);
    out.report = std::move(c.report);
  };

  const double d = r.base_diameter();
  const double eps_opt = roughness_bounds<Dim>(r.phi, Convention::geometric).optimal_spacing;
  // The widest spacing that still leaves two lattice periods in the box.
  double room = (r.box_x > 0.0 ? r.box_x : 30.0 * r.flow_diameter()) / (Dim == 3 ? std::numbers::sqrt3 : 2.0);
  if constexpr (Dim == 3) room = std::min(room, r.box_z > 0.0 ? r.box_z : 10.0 * r.flow_diameter());
  const double eps_max = std::max(eps_opt, room / d - 1.0);

  Candidate top = evaluate(eps_opt, 2);
  out.largest = top.report.ra;
  std::ostringstream msg;
  if (!target) {
    msg << "optimal: a layer at the optimal spacing eps = " << eps_opt
        << " resting on a dense layer, the largest R_a at Phi = " << r.phi;
    out.message = msg.str();
    out.reached = true;
    take(std::move(top));
    return out;
  }
  Candidate opt1 = evaluate(eps_opt, 1);
  Candidate dense = evaluate(0.0, 1);
  Candidate wide = evaluate(eps_max, 1);
  Candidate wide2 = evaluate(eps_max, 2);
  out.smallest = wide.report.ra;

  // Branches (layers, eps range) with R_a at both ends, in order of preference.
  struct Branch {
    int layers;
    double lo, hi;
    double r_lo, r_hi;
  };
  const Branch branches[] = {
      {1, 0.0, eps_opt, dense.report.ra, opt1.report.ra},
      {1, eps_opt, eps_max, opt1.report.ra, wide.report.ra},
      {2, eps_opt, eps_max, top.report.ra, wide2.report.ra},
  };
  const double t = *target;
  Candidate best = std::move(top);
  auto consider = [&](Candidate&& c) {
    if (std::abs(c.report.ra - t) < std::abs(best.report.ra - t)) best = std::move(c);
  };
  consider(std::move(opt1));
  consider(std::move(dense));
  consider(std::move(wide));
  consider(std::move(wide2));
  for (const Branch& b : branches) {
    if (b.hi <= b.lo || t < std::min(b.r_lo, b.r_hi) || t > std::max(b.r_lo, b.r_hi)) continue;
    const bool rising = b.r_hi > b.r_lo;
    double lo = b.lo, hi = b.hi;
    for (int it = 0; it < 40 && std::abs(best.report.ra - t) > 1e-4; ++it) {
      const double mid = 0.5 * (lo + hi);
      Candidate c = evaluate(mid, b.layers);
      const bool below = c.report.ra < t;
      consider(std::move(c));
      if (below == rising) lo = mid;
      else hi = mid;
    }
    if (std::abs(best.report.ra - t) <= out.tolerance) break;
  }
  out.reached = std::abs(best.report.ra - t) <= out.tolerance;
  msg << (out.reached ? "reached" : "not reachable") << ": R_a = " << best.report.ra << " for target " << t
      << " with a regular layer of spacing eps = " << best.base.request.eps
      << (best.base.request.layers == 2 ? " resting on a dense layer" : " on the flat plane");
  if (!out.reached)
    msg << "; at Phi = " << r.phi << " these bases span R_a = " << std::min(out.smallest, branches[0].r_lo)
        << " to " << out.largest << " (the largest: the optimal two-layer base, Fig. 10)";
  out.message = msg.str();
  take(std::move(best));
  return out;
}

template Design<2> design_base<2>(const BaseRequest&, std::optional<double>, const SlipThresholds&);
template Design<3> design_base<3>(const BaseRequest&, std::optional<double>, const SlipThresholds&);

}  // namespace dem
