#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "core/chute/chute_config.hpp"
#include "core/common/errors.hpp"

namespace dem {
namespace {

TEST(ChuteConfigFields, EachParameterOnceWithDistinctNamesAndKeys) {
  std::set<std::string> options, keys;
  std::set<const void*> members;
  ChuteConfig c;
  for (const ChuteConfigField& f : chute_config_fields()) {
    EXPECT_TRUE(options.insert(f.option).second) << "option listed twice: " << f.option;
    if (f.json_key) {
      EXPECT_TRUE(keys.insert(f.json_key).second) << "key listed twice: " << f.json_key;
    }
    const void* address = std::visit([&](auto m) -> const void* { return &(c.*m); }, f.member);
    EXPECT_TRUE(members.insert(address).second) << "member bound twice: " << f.option;
    EXPECT_GT(std::string(f.help).size(), 5u) << f.option;
  }
  // The keys the sweep reads, the default run's.
  EXPECT_STREQ(chute_config_field("theta").json_key, "theta_deg");
  EXPECT_STREQ(chute_config_field("mu-base").json_key, "mu_base");
  EXPECT_STREQ(chute_config_field("e-base").json_key, "e_base");
  EXPECT_THROW(chute_config_field("no-such-option"), std::logic_error);
}

TEST(ChuteConfigFields, TheLinearLawsParametersBelongToItsRunsOnly) {
  ChuteConfig hertz, linear;
  linear.law = ContactLaw::linear;
  const ChuteConfigField& k = chute_config_field("stiffness");
  EXPECT_FALSE(k.applies_to(hertz));
  EXPECT_TRUE(k.applies_to(linear));
  EXPECT_TRUE(chute_config_field("dt").applies_to(hertz));
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

// Each number option's range is its row of the table: a value just outside
// either end is refused, naming the option and the rule; the ends themselves
// as the range says.
TEST(ChuteConfigFields, EachRangeIsChecked) {
  int checked = 0;
  for (const ChuteConfigField& f : chute_config_fields())
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(ChuteConfig{}.*member)>;
          if constexpr (std::is_floating_point_v<T>) {
            const OptionRange& r = f.range;
            for (const double bad : {r.lo_open ? r.lo : r.lo - 1e-3, r.hi_open ? r.hi : r.hi + 1e-3,
                                     std::numeric_limits<double>::quiet_NaN()}) {
              if (std::isinf(bad)) continue;
              ChuteConfig c;
              c.theta_deg = 30.0;
              c.*member = bad;
              try {
                c.validate();
                ADD_FAILURE() << "--" << f.option << " " << bad << " accepted";
              } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find(std::string("--") + f.option + " " + r.rule()), std::string::npos)
                    << e.what();
              }
              ++checked;
            }
          }
        },
        f.member);
  EXPECT_GT(checked, 50);
  EXPECT_EQ(positive.rule(), "must be positive");
  EXPECT_EQ(non_negative.rule(), "must not be negative");
  EXPECT_EQ(open_closed(0.0, 1.0).rule(), "must lie in (0, 1]");
  EXPECT_TRUE(open_closed(0.0, 1.0).contains(1.0));
  EXPECT_FALSE(open_closed(0.0, 1.0).contains(0.0));
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

/// Every member of `c` differs from the default's: a value no default has.
ChuteConfig every_member_changed() {
  ChuteConfig c;
  double x = 0.123456789012345;
  for (const ChuteConfigField& f : chute_config_fields())
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(c.*member)>;
          if constexpr (std::is_floating_point_v<T>) c.*member = (x += 1.0 / 3.0);
          else if constexpr (std::is_integral_v<T>) c.*member = static_cast<T>(c.*member + 7);
          else c.*member = static_cast<T>(1 - static_cast<int>(c.*member));  // the other choice
        },
        f.member);
  c.length_dp = 17.25;
  c.width_dp = 3.0 + 1e-13;
  return c;
}

// A checkpoint's configuration is the table's text: every member comes back
// bit for bit, whatever the struct's layout.
TEST(ChuteConfigText, EveryMemberRoundTripsExactly) {
  const ChuteConfig c = every_member_changed(), d = parse_chute_config_text(chute_config_text(c), "test");
  for (const ChuteConfigField& f : chute_config_fields())
    std::visit([&](auto member) { EXPECT_TRUE(c.*member == d.*member) << f.option; }, f.member);
  EXPECT_EQ(d.length_dp, 17.25);
  EXPECT_EQ(d.width_dp, 3.0 + 1e-13);
  EXPECT_NE(chute_config_text(c), chute_config_text(ChuteConfig{}));
  EXPECT_NE(chute_config_text(c).find("base-spin = free\n"), std::string::npos);
  EXPECT_NE(chute_config_text(c).find("law = linear\n"), std::string::npos);
}

// A key the text lacks keeps its default (text of an older program); what
// does not read is refused with its line.
TEST(ChuteConfigText, MissingKeysDefaultBadLinesRefused) {
  const ChuteConfig d = parse_chute_config_text("dp = 0.004\ntheta = 28\n", "ckpt");
  EXPECT_EQ(d.dp, 0.004);
  EXPECT_EQ(d.theta_deg, 28.0);
  EXPECT_EQ(d.mu_base, ChuteConfig{}.mu_base);
  EXPECT_EQ(d.length_dp, ChuteConfig{}.length_dp);
  auto refused = [](const std::string& text, const std::string& words) {
    try {
      parse_chute_config_text(text, "ckpt");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("dp = 0.004\nno-such = 1\n", "ckpt, line 2: unknown parameter 'no-such'");
  refused("dp = 0.004x\n", "ckpt, line 1: '0.004x' is not a value of dp");
  refused("law = hooke\n", "'hooke' is not a value of law");
  refused("dp 0.004\n", "ckpt, line 1: expected 'key = value'");
  refused("dp = 1\ndp = 2\n", "line 2: 'dp' given twice");
}

}  // namespace
}  // namespace dem
