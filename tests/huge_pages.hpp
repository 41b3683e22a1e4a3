#pragma once
// What the kernel says of transparent huge pages, for the tests of the
// programs' allocation functions and of the library's advice.
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace dem::testing {

/// The kernel's transparent-huge-page mode, "always", "madvise" or "never" ("" if unknown).
inline std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

/// kB of huge pages in the mapping of /proc/self/smaps that holds `p`.
inline long huge_kb_at(const void* p) {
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

}  // namespace dem::testing
