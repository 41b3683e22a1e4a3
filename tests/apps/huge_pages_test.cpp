// The programs' allocation functions (apps/huge_pages.cpp), linked into this
// test alone: large blocks aligned and on huge pages where the kernel has
// them, small ones as malloc's, every block released.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "huge_pages.hpp"

namespace {

using dem::testing::huge_kb_at;
using dem::testing::thp_mode;

TEST(HugePages, ALargeBlockIsAlignedAndOnHugePages) {
  constexpr std::size_t n = std::size_t{64} << 20;
  std::unique_ptr<char[]> block(new char[n]);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(block.get()) % (std::size_t{2} << 20), 0u);
  std::memset(block.get(), 1, n);
  const std::string mode = thp_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "transparent huge pages: '" << mode << "'";
  EXPECT_GT(huge_kb_at(block.get() + n / 2), 0) << "no huge page under a touched 64 MiB block";
}

TEST(HugePages, SmallAndEmptyBlocksAreOrdinary) {
  std::vector<std::unique_ptr<int>> small;
  for (int i = 0; i < 1000; ++i) small.push_back(std::make_unique<int>(i));
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(*small[i], i);
  int* none = new int[0];
  EXPECT_NE(none, nullptr);
  delete[] none;
  std::vector<double> grown;
  for (int i = 0; i < (1 << 21); ++i) grown.push_back(i);  // through 4 MiB and beyond
  EXPECT_EQ(grown[(1 << 21) - 1], (1 << 21) - 1);
}

TEST(HugePages, AFailedAllocationThrowsBadAlloc) {
  volatile std::size_t too_many = std::size_t{1} << 62;  // more than any machine has
  char* volatile kept = nullptr;
  EXPECT_THROW(kept = new char[too_many], std::bad_alloc);
  EXPECT_EQ(kept, nullptr);
}

}  // namespace
