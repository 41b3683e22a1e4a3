#include <gtest/gtest.h>

#include <string>

#include "core/chute/run_size.hpp"
#include "core/common/errors.hpp"

namespace dem {
namespace {

std::string refusal(const RunSize& size, double max_particles, double max_steps) {
  try {
    check_run_size(size, max_particles, max_steps);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A run past either limit is refused with its size, the limit and what to check.
TEST(RunSize, LimitsRefuseWithTheSizeAndTheOptionsToCheck) {
  const RunSize size{9000.0, 1000.0, 1.3e6};
  EXPECT_EQ(size.particles(), 1e4);
  EXPECT_EQ(size.text(), "1e+04 particles (9e+03 flow, 1e+03 base; about 0.006 GB) for up to 1.3e+06 steps");
  EXPECT_EQ(refusal(size, 1e4, 1.3e6), "");
  EXPECT_NE(refusal(size, 9999.0, 1e10).find("more particles than --max-particles 1e+04 (check --height"),
            std::string::npos);
  EXPECT_NE(refusal(size, 1e7, 1e6).find("more steps than --max-steps 1e+06 (check --time, --settle-time, --dt"),
            std::string::npos);
  EXPECT_NE(refusal(RunSize{1.0, 0.0, 1e300 * 1e300}, 1e7, 1e10).find("--max-steps"), std::string::npos)
      << "an infinite step count passes";
}

// The bound: particle-steps at 10^7 a second and thread, in s, min or h.
TEST(RunSize, TimeBoundInTheUnitThatReadsBest) {
  EXPECT_EQ(run_time_bound(RunSize{1e3, 0.0, 1e5}, 1), "10 s");
  EXPECT_EQ(run_time_bound(RunSize{1e4, 0.0, 2.4e5}, 2), "2 min");
  EXPECT_EQ(run_time_bound(RunSize{1e5, 0.0, 1e6}, 1), "2.8 h");
}

}  // namespace
}  // namespace dem
