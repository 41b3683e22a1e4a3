/** @file
 * @brief The programs' allocation functions: large blocks on transparent
 *  huge pages.
 *
 * A block of 4 MiB or more is aligned to 2 MiB and advised
 * MADV_HUGEPAGE, so that the kernel backs it with 2 MiB pages where its
 * transparent huge pages are on `madvise` (Debian's default) or `always`:
 * a first touch then faults once per 2 MiB instead of once per 4 KiB. The
 * particle arrays, the base checks' grid and CGAL's triangulation blocks
 * of a large base are such blocks (docs/roughness-speed.md: the faults
 * of fresh pages were the largest single cost of R_a of a 10^6-sphere dump
 * on this project's virtual machines). Smaller blocks are malloc's; every
 * block is released by free. Only the programs replace these functions
 * (and tests/apps/huge_pages_test.cpp, which checks them): the libraries,
 * the Python module and the unit tests keep the system's.
 */
#include <cstddef>
#include <cstdlib>
#include <new>

#include "core/common/huge_pages.hpp"

namespace {

constexpr std::size_t large_block = std::size_t{4} << 20;

/// One try: a large block 2 MiB-aligned and advised, a small one malloc's.
void* try_allocate(std::size_t n) {
  if (n < large_block) return std::malloc(n == 0 ? 1 : n);
  void* p = nullptr;
  if (posix_memalign(&p, dem::huge_page_bytes, n) != 0) return nullptr;
  dem::advise_huge_pages(p, n);
  return p;
}

/// As the standard's operator new: the new-handler called until it gives up.
void* allocate(std::size_t n) {
  for (;;) {
    if (void* p = try_allocate(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
