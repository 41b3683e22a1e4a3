#pragma once
/** @file
 * @brief Transparent huge pages for the large arrays of one pass.
 *
 * The first touch of a fresh page faults into the kernel, once per 4 KiB:
 * on a virtual machine about 75 ms for 32 MB, more than a pass over a
 * 10^6-sphere base takes to compute (docs/roughness-speed.md). Advised
 * before it is first written, an array is backed by 2 MiB pages where the
 * kernel's transparent huge pages are on `madvise` or `always` (Debian's
 * default is `madvise`): one fault per 2 MiB. Advice only: the array, its
 * contents and its size are the same whether the kernel takes it or not.
 * (The programs' own allocation functions do the same for every block of
 * 4 MiB or more, apps/huge_pages.cpp; these calls are for the library's
 * arrays wherever it runs: a program, the Python module, a consumer.)
 */
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace dem {

/// Size of a transparent huge page on x86-64 and most Linux systems.
inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;

/** @brief Advises the whole 2 MiB pages inside [data, data + bytes) as huge
 *  pages; nothing for a range holding none, or off Linux. */
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(MADV_HUGEPAGE)
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t lo = (begin + huge_page_bytes - 1) & ~(huge_page_bytes - 1);
  const std::uintptr_t hi = (begin + bytes) & ~(huge_page_bytes - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

/** @brief `v.reserve(n)` with the new block advised before any element of
 *  it is written (a block already large enough is left as it is). */
template <class T, class A>
void reserve_on_huge_pages(std::vector<T, A>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v.reserve(n);
  advise_huge_pages(v.data() + v.size(), (v.capacity() - v.size()) * sizeof(T));
}

}  // namespace dem
