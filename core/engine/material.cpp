#include "core/engine/material.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/engine/laws/laws.hpp"

namespace dem {

const char* contact_law_name(ContactLaw law) {
  return visit_law(law, []<class Law>() { return Law::name; });
}

std::ostream& operator<<(std::ostream& out, ContactLaw law) { return out << contact_law_name(law); }

std::istream& operator>>(std::istream& in, ContactLaw& law) {
  std::string s;
  in >> s;
  bool found = false;
  for_each_law([&]<class Law>() {
    if (s == Law::name) law = Law::id, found = true;
  });
  if (!found) in.setstate(std::ios::failbit);
  return in;
}

void InteractionTable::validate() const {
  auto fail = [](const std::string& who, const std::string& rule, double got) {
    std::ostringstream msg;
    msg << who << ": " << rule << ", got " << got;
    throw InputError(msg.str());
  };
  for (int s = 0; s < n_species(); ++s) {
    const Material& m = materials_[s];
    const std::string who = "species " + std::to_string(s);
    if (!(m.youngs_modulus > 0.0)) fail(who, "Young's modulus E must be positive", m.youngs_modulus);
    if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
      fail(who, "Poisson's ratio nu must lie in (-1, 0.5)", m.poisson_ratio);
    if (!(m.density > 0.0)) fail(who, "density rho must be positive", m.density);
  }
  if (!(mass_damping_time_ >= 0.0 && std::isfinite(mass_damping_time_)))
    fail("the table", "the damping time Delta t of gamma_n = ln e / Delta t must not be negative",
         mass_damping_time_);
  for (int a = 0; a < n_species(); ++a)
    for (int b = a; b < n_species(); ++b) {
      const PairProperties& p = pair(a, b);
      const std::string who = "pair of species " + std::to_string(a) + " and " + std::to_string(b);
      if (!(p.restitution > 0.0 && p.restitution <= 1.0))
        fail(who, "restitution e must lie in (0, 1]", p.restitution);
      if (!(p.friction >= 0.0)) fail(who, "friction mu must not be negative", p.friction);
      if (!(p.tangential_damping >= 0.0))
        fail(who, "tangential damping must not be negative", p.tangential_damping);
      if (!(p.rolling_friction >= 0.0))
        fail(who, "rolling friction mu_r must not be negative", p.rolling_friction);
      check_pair_for_law(law_, p, [&](const char* what, double value) { fail(who, what, value); });
    }
}

}  // namespace dem
