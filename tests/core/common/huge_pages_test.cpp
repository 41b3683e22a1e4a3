// The library's huge-page advice (core/common/huge_pages.hpp): an advised
// array keeps its contents and capacity, and lies on huge pages once
// touched where the kernel has them.
#include "core/common/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "huge_pages.hpp"

namespace dem {
namespace {

TEST(HugePageAdvice, AReservedArrayKeepsItsElementsAndGetsItsCapacity) {
  std::vector<int> v{1, 2, 3};
  reserve_on_huge_pages(v, std::size_t{4} << 20);
  EXPECT_GE(v.capacity(), std::size_t{4} << 20);
  EXPECT_EQ(v, (std::vector<int>{1, 2, 3}));
  const int* before = v.data();
  reserve_on_huge_pages(v, 10);  // already large enough: left as it is
  EXPECT_EQ(v.data(), before);
  advise_huge_pages(v.data(), 100);  // no whole huge page inside: nothing
  advise_huge_pages(nullptr, 0);
  EXPECT_EQ(v[2], 3);
}

TEST(HugePageAdvice, ATouchedAdvisedArrayLiesOnHugePages) {
  std::vector<double> v;
  reserve_on_huge_pages(v, std::size_t{8} << 20);  // 64 MiB
  v.resize(std::size_t{8} << 20, 1.0);
  const std::string mode = testing::thp_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "transparent huge pages: '" << mode << "'";
  EXPECT_GT(testing::huge_kb_at(v.data() + v.size() / 2), 0) << "no huge page under a touched, advised 64 MiB array";
}

}  // namespace
}  // namespace dem
