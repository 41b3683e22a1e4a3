/** @file
 * @brief The table of the generators' parameters: each range refuses a value
 *  just outside it for every base type it applies to, naming the option and
 *  the value, and takes values inside it; the types it does not apply to
 *  take anything; the defaults pass; choices by name, and an unknown one
 *  named with the choices there are.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <variant>

#include "core/bases/base_parameters.hpp"
#include "core/common/errors.hpp"
#include "tests/dims.hpp"

namespace dem {
namespace {

DEM_TYPED_SUITE(BaseParameters);

constexpr BaseType all_types[] = {BaseType::poured, BaseType::layer, BaseType::two_layer, BaseType::hex,
                                  BaseType::optimal, BaseType::flat, BaseType::line, BaseType::staggered,
                                  BaseType::arcs};

/// The default request of type t, with arcs' delta in their range (the
/// default 1.2 is the staggered layer's: arcs need theirs given).
BaseRequest request_of(BaseType t) {
  BaseRequest r;
  r.type = t;
  return r;
}

/// Sets number parameter p of r to v (false for a choice).
bool set_number(const BaseParameter& p, BaseRequest& r, double v) {
  return std::visit(
      [&](auto get) {
        auto& x = get(r);
        using T = std::remove_reference_t<decltype(x)>;
        if constexpr (std::is_enum_v<T>) return false;
        else x = static_cast<T>(v);
        return true;
      },
      p.ref);
}

bool is_integer(const BaseParameter& p) {
  return std::holds_alternative<int& (*)(BaseRequest&)>(p.ref) || std::holds_alternative<long& (*)(BaseRequest&)>(p.ref) ||
         std::holds_alternative<unsigned& (*)(BaseRequest&)>(p.ref);
}

/// A value just outside the range, below (or above) it (a whole number for
/// a whole-number parameter); NaN when that end is open to infinity.
double outside(const BaseParameter& p, const OptionRange& range, bool below) {
  const double end = below ? range.lo : range.hi;
  if (!std::isfinite(end)) return std::numeric_limits<double>::quiet_NaN();
  const bool open = below ? range.lo_open : range.hi_open;
  const double step = is_integer(p) ? 1.0 : std::max(1e-6, 1e-3 * std::abs(end));
  return open && !is_integer(p) ? end : (below ? end - step : end + step);
}

/// Whether another check of p than c applies to type t.
bool other_check_applies(const BaseParameter& p, const BaseParameterCheck& c, BaseType t) {
  for (const BaseParameterCheck& o : p.checks)
    if (&o != &c && (o.types & base_types({t}))) return true;
  return false;
}

TYPED_TEST(BaseParameters, EachRangeRefusesValuesOutsideItForTheTypesItNames) {
  constexpr int Dim = TypeParam::value;
  int checked = 0;
  for (const auto& rows : {base_request_parameters<Dim>(), base_parameters<Dim>()})
    for (const BaseParameter& p : rows)
    for (const BaseParameterCheck& c : p.checks) {
      if (!c.types) continue;
      for (const BaseType t : all_types) {
        const bool applies = (c.types & base_types({t})) != 0;
        for (const bool below : {true, false}) {
          const double v = outside(p, c.range, below);
          if (std::isnan(v)) continue;
          BaseRequest r = request_of(t);
          ASSERT_TRUE(set_number(p, r, v)) << p.option;
          if (other_check_applies(p, c, t)) continue;
          if (!applies) {
            EXPECT_NO_THROW(check_base_parameters<Dim>(r)) << p.option << " " << v << " " << static_cast<int>(t);
            continue;
          }
          try {
            check_base_parameters<Dim>(r);
            ADD_FAILURE() << "--" << p.option << " " << v << " taken for type " << static_cast<int>(t);
          } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(std::string("--") + p.option), std::string::npos) << m;
            EXPECT_NE(m.find(c.range.rule()), std::string::npos) << m;
            EXPECT_NE(m.find("got"), std::string::npos) << m;
            ++checked;
          }
        }
        // Inside: the range's middle (or an end, when the other is infinite).
        if (other_check_applies(p, c, t)) continue;
        BaseRequest r = request_of(t);
        const double lo = std::isfinite(c.range.lo) ? c.range.lo : c.range.hi - 1.0;
        const double hi = std::isfinite(c.range.hi) ? c.range.hi : lo + 1.0;
        set_number(p, r, is_integer(p) ? std::round(lo) + (c.range.lo_open ? 1 : 0) : 0.5 * (lo + hi));
        EXPECT_NO_THROW(check_base_parameters<Dim>(r)) << p.option << " type " << static_cast<int>(t);
      }
    }
  EXPECT_GE(checked, Dim == 3 ? 20 : 16);  // the request's phi, d and box rows among them
}

TYPED_TEST(BaseParameters, TheDefaultsPassForEveryType) {
  constexpr int Dim = TypeParam::value;
  for (const BaseType t : all_types) {
    BaseRequest r;
    r.type = t;
    EXPECT_NO_THROW(check_base_parameters<Dim>(r)) << static_cast<int>(t);
  }
  // An unset delta is the type's own; a delta given is checked as given.
  BaseRequest r;
  r.type = BaseType::arcs;
  EXPECT_EQ(r.delta_value(), 0.5);
  r.type = BaseType::staggered;
  EXPECT_EQ(r.delta_value(), 1.2);
  r.type = BaseType::arcs;
  r.delta = 0.0;
  EXPECT_THROW(check_base_parameters<Dim>(r), InputError);
}

TYPED_TEST(BaseParameters, ChoicesByNameAndAnUnknownOneNamesThoseThereAre) {
  constexpr int Dim = TypeParam::value;
  for (const BaseParameter& p : base_parameters<Dim>()) {
    const auto names = choice_names(p.ref);
    if (names.empty()) continue;
    BaseRequest r;
    for (const char* name : names) {
      set_choice(p, r, name);
      EXPECT_EQ(parameter_text(p, r), name);
    }
    try {
      set_choice(p, r, "nope");
      ADD_FAILURE() << p.option << " took 'nope'";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("--") + p.option), std::string::npos) << m;
      for (const char* name : names) EXPECT_NE(m.find(name), std::string::npos) << m;
    }
  }
}

TYPED_TEST(BaseParameters, EachDimensionHasItsOwn) {
  constexpr int Dim = TypeParam::value;
  bool eta = false;
  for (const BaseParameter& p : base_parameters<Dim>()) eta |= std::string(p.option) == "eta";
  EXPECT_EQ(eta, Dim == 3);  // a 2D layer of discs is not a random-layer base here
}

}  // namespace
}  // namespace dem
