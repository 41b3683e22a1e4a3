#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <variant>

#include "core/chute/chute_config.hpp"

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
