#pragma once
/** @file
 * @brief Every contact law, and the call of code written for any law with
 *  the one a run uses.
 */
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
    switch (features & 3) {
      case 1: return f.template operator()<Law, 1>();
      case 2: return f.template operator()<Law, 2>();
      case 3: return f.template operator()<Law, 3>();
      default: return f.template operator()<Law, 0>();
    }
  };
  if (law == ContactLaw::linear) return with_features.template operator()<LinearSpringDashpot>();
  return with_features.template operator()<HertzMindlin>();
}

/** @brief The coefficients of a species pair under `law`. */
inline LawCoefficients<double> make_coefficients(ContactLaw law, const Material& a, const Material& b,
                                                 const PairProperties& p) {
  return law == ContactLaw::linear ? LinearSpringDashpot::make(a, b, p) : HertzMindlin::make(a, b, p);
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
