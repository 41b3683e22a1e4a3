// The programs' allocation functions (apps/huge_pages.cpp), linked into this
// test alone: large blocks aligned and on huge pages where the kernel has
// them, small ones as malloc's, every block released.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// The kernel's transparent-huge-page mode, "always", "madvise" or "never" ("" if unknown).
std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

/// kB of huge pages in the mapping of /proc/self/smaps that holds `p`.
long huge_kb_at(const void* p) {
  std::ifstream in("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= at && at < hi;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
  }
  return -1;
}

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
