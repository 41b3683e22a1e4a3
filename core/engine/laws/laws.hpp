#pragma once
/** @file
 * @brief Every contact law, and the call of code written for any law with
 *  the one a run uses.
 */
#include <cmath>
#include <utility>

#include "core/engine/contact_law.hpp"
#include "core/engine/laws/hertz_mindlin.hpp"
#include "core/engine/laws/linear_spring_dashpot.hpp"

namespace dem {

/** @brief `f.template operator()<Law, Features>()` with the law of `law`
 *  and the ContactFeature bits `features` as compile-time arguments. */
template <class F>
decltype(auto) with_law(ContactLaw law, int features, F&& f) {
  auto with_features = [&]<class Law>() -> decltype(auto) {
    switch (features & (n_feature_sets - 1)) {
      case 1: return f.template operator()<Law, 1>();
      case 2: return f.template operator()<Law, 2>();
      case 3: return f.template operator()<Law, 3>();
      case 4: return f.template operator()<Law, 4>();
      case 5: return f.template operator()<Law, 5>();
      case 6: return f.template operator()<Law, 6>();
      case 7: return f.template operator()<Law, 7>();
      default: return f.template operator()<Law, 0>();
    }
  };
  if (law == ContactLaw::linear) return with_features.template operator()<LinearSpringDashpot>();
  return with_features.template operator()<HertzMindlin>();
}

/** @brief The coefficients of a species pair under `law`; with a
 *  `mass_damping_time` T > 0 (InteractionTable::mass_damping_time), the
 *  damping factor is the rate \f$-\ln e / T\f$, 1/s, of the feature
 *  mass_velocity_damping (normal_force()). */
inline LawCoefficients<double> make_coefficients(ContactLaw law, const Material& a, const Material& b,
                                                 const PairProperties& p, double mass_damping_time = 0.0) {
  LawCoefficients<double> c = law == ContactLaw::linear ? LinearSpringDashpot::make(a, b, p) : HertzMindlin::make(a, b, p);
  if (mass_damping_time > 0.0) c.damping = p.restitution < 1.0 ? -std::log(p.restitution) / mass_damping_time : 0.0;
  return c;
}

/** @brief The law's collision time and stable step (see contact_law.hpp). */
inline double collision_time(ContactLaw law, const LawCoefficients<double>& c, double m_eff, double r_eff, double v) {
  return law == ContactLaw::linear ? LinearSpringDashpot::collision_time(c, m_eff, r_eff, v)
                                   : HertzMindlin::collision_time(c, m_eff, r_eff, v);
}
inline double stable_step(ContactLaw law, const LawCoefficients<double>& c, double m_eff, double r_eff) {
  return law == ContactLaw::linear ? LinearSpringDashpot::stable_step(c, m_eff, r_eff)
                                   : HertzMindlin::stable_step(c, m_eff, r_eff);
}

}  // namespace dem
