#pragma once
/** @file
 * @brief The registry of the contact laws: the list `Laws`, from which
 *  everything that depends on the law is generated (the `--law` names,
 *  the dispatch of code written for any law, the coefficients, collision
 *  time and stable step, the law pass's kernel table). A new law is one
 *  file in this folder (the concept: contact_law.hpp) and one entry of
 *  `Laws`; nothing outside this folder branches on a law.
 */
#include <cmath>
#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/common/errors.hpp"
#include "core/engine/contact_law.hpp"
#include "core/engine/laws/hertz_mindlin.hpp"
#include "core/engine/laws/linear_spring_dashpot.hpp"

namespace dem {

/** @brief A list of law types. */
template <class... L>
struct LawList {
  static constexpr std::size_t size = sizeof...(L);
};

/** @brief Every contact law, in the order of ContactLaw's values (each
 *  law's `id` is its place here). */
using Laws = LawList<HertzMindlin, LinearSpringDashpot>;

namespace law_detail {
template <class... L>
constexpr bool ids_in_order(LawList<L...>) {
  std::size_t i = 0;
  return ((static_cast<std::size_t>(L::id) == i++) && ...);
}
static_assert(ids_in_order(Laws{}), "each law's id is its place in Laws");

template <class F, class... L>
decltype(auto) visit(ContactLaw law, F&& f, LawList<L...>) {
  using First = std::tuple_element_t<0, std::tuple<L...>>;
  using R = decltype(f.template operator()<First>());
  if constexpr (std::is_void_v<R>) {
    const bool found = ((L::id == law ? (f.template operator()<L>(), true) : false) || ...);
    if (!found) throw InputError("unknown contact law " + std::to_string(static_cast<int>(law)));
  } else {
    std::optional<R> out;
    ((L::id == law ? (out.emplace(f.template operator()<L>()), true) : false) || ...);
    if (!out) throw InputError("unknown contact law " + std::to_string(static_cast<int>(law)));
    return R(std::move(*out));  // a value, not a reference into `out`
  }
}

template <class F, class... L>
void for_each(F&& f, LawList<L...>) {
  (f.template operator()<L>(), ...);
}
}  // namespace law_detail

/** @brief `f.template operator()<Law>()` with the law type of `law`.
 *  @throws InputError for a value that names no law of `Laws`. */
template <class F>
decltype(auto) visit_law(ContactLaw law, F&& f) {
  return law_detail::visit(law, std::forward<F>(f), Laws{});
}

/** @brief `f.template operator()<Law>()` for every law of `Laws`, in order. */
template <class F>
void for_each_law(F&& f) {
  law_detail::for_each(std::forward<F>(f), Laws{});
}

/** @brief The names of every law, "a, b or c", for messages and help. */
inline std::string contact_law_names() {
  std::string out;
  std::size_t i = 0;
  for_each_law([&]<class Law>() {
    out += (i == 0 ? "" : (i + 1 == Laws::size ? " or " : ", ")) + std::string(Law::name);
    ++i;
  });
  return out;
}

/** @brief Whether `law` takes its stiffness from the pair (`--stiffness`,
 *  `--collision-time`: PairProperties::stiffness) rather than from the
 *  materials' elastic constants. */
inline bool law_takes_stiffness(ContactLaw law) {
  return visit_law(law, []<class Law>() { return Law::takes_stiffness; });
}

/** @brief Whether `law` is the elastic solid's (its stiffness from E and
 *  nu), so that the Rayleigh time bounds its step. */
inline bool law_is_elastic_solid(ContactLaw law) {
  return visit_law(law, []<class Law>() { return !Law::takes_stiffness; });
}

/** @brief The names of the laws that take their stiffness from the pair,
 *  for messages ("add --law linear"). */
inline std::string laws_taking_stiffness() {
  std::string out;
  for_each_law([&]<class Law>() {
    if (Law::takes_stiffness) out += (out.empty() ? "" : " or ") + std::string(Law::name);
  });
  return out;
}

/** @brief The law's own checks of a pair's properties: `fail(what, value)`
 *  for each property the law needs and the pair lacks. */
template <class Fail>
void check_pair_for_law(ContactLaw law, const PairProperties& p, Fail&& fail) {
  visit_law(law, [&]<class Law>() { Law::check(p, fail); });
}

/** @brief `f.template operator()<Law, Features>()` with the law of `law`
 *  and the ContactFeature bits `features` as compile-time arguments. */
template <class F>
decltype(auto) with_law(ContactLaw law, int features, F&& f) {
  return visit_law(law, [&]<class Law>() -> decltype(auto) {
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
  });
}

/** @brief The coefficients of a species pair under `law`; with a
 *  `mass_damping_time` T > 0 (InteractionTable::mass_damping_time), the
 *  damping factor is the rate \f$-\ln e / T\f$, 1/s, of the feature
 *  mass_velocity_damping (normal_force()). */
inline LawCoefficients<double> make_coefficients(ContactLaw law, const Material& a, const Material& b,
                                                 const PairProperties& p, double mass_damping_time = 0.0) {
  LawCoefficients<double> c = visit_law(law, [&]<class Law>() { return Law::make(a, b, p); });
  if (mass_damping_time > 0.0) c.damping = p.restitution < 1.0 ? -std::log(p.restitution) / mass_damping_time : 0.0;
  return c;
}

/** @brief The law's collision time and stable step (see contact_law.hpp). */
inline double collision_time(ContactLaw law, const LawCoefficients<double>& c, double m_eff, double r_eff, double v) {
  return visit_law(law, [&]<class Law>() { return Law::collision_time(c, m_eff, r_eff, v); });
}
inline double stable_step(ContactLaw law, const LawCoefficients<double>& c, double m_eff, double r_eff) {
  return visit_law(law, [&]<class Law>() { return Law::stable_step(c, m_eff, r_eff); });
}

}  // namespace dem
