#pragma once
/** @file
 * @brief The narrow phase of the contact pass on AVX-512: the list entries
 *  of a chunk of particles tested eight at a time, the touching pairs
 *  compressed into the contact arrays (ContactForces, which keeps the
 *  one-entry-at-a-time form for other instruction sets and for boxes it
 *  prefetches in). The same operations in the same order as that form, so
 *  the same pairs and separations, bitwise.
 */
#include <array>
#include <cstddef>
#include <cstdint>

namespace dem {

/** @brief What the narrow phase reads and writes for particles [c0, c1). */
template <int Dim>
struct NarrowPhaseArgs {
  /// Per particle position_stride doubles: its position (Dim), its radius, zeros.
  const double* position = nullptr;
  static constexpr int position_stride = 4;
  static_assert(Dim + 1 <= position_stride);
  const std::size_t* offsets = nullptr;  ///< the list's: entries of i are [offsets[i], offsets[i + 1])
  const int* neighbors = nullptr;        ///< the list's, per entry
  const int* owners = nullptr;           ///< the list's, per entry: the particle it is listed under
  const std::uint8_t* images = nullptr;  ///< the list's image codes, per entry
  const std::uint8_t* held = nullptr;    ///< the list's held flags, per entry
  /// The shift of each image code, axis by axis: shift_table[a * 32 + code] (27 codes used).
  const double* shift_table = nullptr;
  std::size_t c0 = 0, c1 = 0;
  /// out: the touching pairs (owner, neighbour, entry, separation per axis),
  /// each array with room for the chunk's entries plus 8.
  int* contact_i = nullptr;
  int* contact_j = nullptr;
  std::size_t* contact_e = nullptr;
  std::array<double*, Dim> dx{};
  std::size_t* stale = nullptr;  ///< out: entries held but apart, room as above
  std::size_t n_stale = 0;       ///< out
};

/// Returns the number of touching pairs written.
template <int Dim>
using NarrowPhase = std::size_t (*)(NarrowPhaseArgs<Dim>&);

/** @brief The AVX-512 narrow phase, or nullptr where this build has none
 *  (compiled with -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl;
 *  call it only where simd_isa() is SimdIsa::avx512). */
template <int Dim>
NarrowPhase<Dim> narrow_phase_avx512();

}  // namespace dem
