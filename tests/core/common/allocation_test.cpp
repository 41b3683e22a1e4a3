// The allocation failure's message: what, its size, what sets it; the
// innermost call names it.
#include "core/common/allocation.hpp"

#include <gtest/gtest.h>

#include <new>
#include <string>

namespace dem {
namespace {

TEST(Allocation, BadAllocBecomesANamedFailure) {
  try {
    allocating("the flow", 2.5e7, 600.0, "--height", []() -> int { throw std::bad_alloc(); });
    FAIL() << "no exception";
  } catch (const OutOfMemoryError& e) {
    EXPECT_EQ(std::string(e.what()), "out of memory making the flow (25000000 particles, about 15 GB): its size is set by --height");
  }
}

TEST(Allocation, InnermostNamesTheFailureAndValuesPassThrough) {
  EXPECT_EQ(allocating("a", 1.0, 1.0, "x", [] { return 7; }), 7);
  try {
    allocating("the run", 1e6, 600.0, "--height", [] {
      return allocating("the particles of 'f.csv'", -1.0, 0.0, "the file", []() -> int { throw std::bad_alloc(); });
    });
    FAIL() << "no exception";
  } catch (const OutOfMemoryError& e) {
    EXPECT_EQ(std::string(e.what()), "out of memory making the particles of 'f.csv': its size is set by the file");
  }
}

}  // namespace
}  // namespace dem
