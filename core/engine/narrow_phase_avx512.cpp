// The narrow phase eight list entries at a time (narrow_phase.hpp). Built
// with -ffp-contract=off besides the AVX-512 flags: the squared distance
// must be rounded as the one-entry-at-a-time form rounds it (Eigen's
// squaredNorm: (x x + y y) + z z), or a pair at the contact distance could
// be decided otherwise.
#include "core/engine/narrow_phase.hpp"

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
#include <immintrin.h>
#define DEM_NARROW_PHASE_AVX512 1
#endif

namespace dem {

#if defined(DEM_NARROW_PHASE_AVX512)
namespace {

/// Eight records of four doubles (x, y, [z,] r), `idx` their particles,
/// transposed into the four slots: rows k and k + 4 share a register, the
/// unpacks pair rows 2k and 2k + 1, the permutes put the pairs in order.
[[gnu::always_inline]] inline void load_records(const double* records, const int* idx, __m512d (&col)[4]) {
  // After the unpacks, a register holds one slot of rows (0, 1, 4, 5) at
  // lanes (0, 1, 4, 5) and another at (2, 3, 6, 7); these gather a slot of
  // the eight rows from two such registers, in row order.
  const __m512i first = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i second = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  __m512d rows[4];
  for (int k = 0; k < 4; ++k)
    rows[k] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(records + std::size_t(idx[k]) * 4)),
                                 _mm256_loadu_pd(records + std::size_t(idx[k + 4]) * 4), 1);
  const __m512d t0 = _mm512_unpacklo_pd(rows[0], rows[1]), t1 = _mm512_unpackhi_pd(rows[0], rows[1]);
  const __m512d t2 = _mm512_unpacklo_pd(rows[2], rows[3]), t3 = _mm512_unpackhi_pd(rows[2], rows[3]);
  col[0] = _mm512_permutex2var_pd(t0, first, t2);
  col[1] = _mm512_permutex2var_pd(t1, first, t3);
  col[2] = _mm512_permutex2var_pd(t0, second, t2);
  col[3] = _mm512_permutex2var_pd(t1, second, t3);
}

template <int Dim>
std::size_t touching_pairs(NarrowPhaseArgs<Dim>& a) {
  constexpr int S = NarrowPhaseArgs<Dim>::position_stride;
  static_assert(S == 4, "one 256-bit load a record");
  __m512d table[Dim][4];
  for (int d = 0; d < Dim; ++d)
    for (int q = 0; q < 4; ++q) table[d][q] = _mm512_loadu_pd(a.shift_table + 32 * d + 8 * q);
  const __m512i lanes = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  const __m512i sixteen = _mm512_set1_epi64(16);
  // The arrays in locals: stores through them could otherwise alias `a`.
  const double* const position = a.position;
  const int* const owners = a.owners;
  const int* const neighbors = a.neighbors;
  const std::uint8_t* const images = a.images;
  const std::uint8_t* const held_flags = a.held;
  int* const contact_i = a.contact_i;
  int* const contact_j = a.contact_j;
  std::size_t* const contact_e = a.contact_e;
  std::size_t* const stale_out = a.stale;
  double* out_dx[Dim];
  for (int d = 0; d < Dim; ++d) out_dx[d] = a.dx[d];
  std::size_t n_c = 0, n_s = 0;
  // The chunk's entries eight at a time, whoever owns them (lanes past the
  // last entry: particle 0 against itself, masked out).
  const std::size_t e_end = a.offsets[a.c1];
  for (std::size_t e0 = a.offsets[a.c0]; e0 < e_end; e0 += 8) {
    const std::size_t left = e_end - e0;
    const __mmask8 m = left >= 8 ? __mmask8(0xFF) : __mmask8((1u << left) - 1u);
    const __m256i i = _mm256_maskz_loadu_epi32(m, owners + e0);
    const __m256i j = _mm256_maskz_loadu_epi32(m, neighbors + e0);
    alignas(32) int is[8], js[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(is), i);
    _mm256_store_si256(reinterpret_cast<__m256i*>(js), j);
    __m512d own[4], other[4];
    load_records(position, is, own);
    load_records(position, js, other);
    const __m512i image = _mm512_cvtepu8_epi64(_mm_maskz_loadu_epi8(m, images + e0));
    const __mmask8 upper = _mm512_test_epi64_mask(image, sixteen);
    __m512d dx[Dim];
    for (int d = 0; d < Dim; ++d) {  // (x_i - x_j) - shift, as Eigen's xi - x[j] - shift(e)
      const __m512d shift = _mm512_mask_blend_pd(upper, _mm512_permutex2var_pd(table[d][0], image, table[d][1]),
                                                 _mm512_permutex2var_pd(table[d][2], image, table[d][3]));
      dx[d] = _mm512_sub_pd(_mm512_sub_pd(own[d], other[d]), shift);
    }
    __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx[0], dx[0]), _mm512_mul_pd(dx[1], dx[1]));
    if constexpr (Dim == 3) d2 = _mm512_add_pd(d2, _mm512_mul_pd(dx[2], dx[2]));
    const __m512d rsum = _mm512_add_pd(own[Dim], other[Dim]);
    const __mmask8 touch = _mm512_mask_cmp_pd_mask(m, d2, _mm512_mul_pd(rsum, rsum), _CMP_LT_OQ);
    const __m512i entry = _mm512_add_epi64(_mm512_set1_epi64(static_cast<long long>(e0)), lanes);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(contact_i + n_c), _mm256_maskz_compress_epi32(touch, i));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(contact_j + n_c), _mm256_maskz_compress_epi32(touch, j));
    _mm512_storeu_si512(contact_e + n_c, _mm512_maskz_compress_epi64(touch, entry));
    for (int d = 0; d < Dim; ++d) _mm512_storeu_pd(out_dx[d] + n_c, _mm512_maskz_compress_pd(touch, dx[d]));
    n_c += static_cast<std::size_t>(__builtin_popcount(touch));
    const __m128i held = _mm_maskz_loadu_epi8(m, held_flags + e0);
    const __mmask8 stale = static_cast<__mmask8>(_mm_test_epi8_mask(held, held)) & static_cast<__mmask8>(~touch);
    _mm512_storeu_si512(stale_out + n_s, _mm512_maskz_compress_epi64(stale, entry));
    n_s += static_cast<std::size_t>(__builtin_popcount(stale));
  }
  a.n_stale = n_s;
  return n_c;
}

}  // namespace
#endif

template <int Dim>
NarrowPhase<Dim> narrow_phase_avx512() {
#if defined(DEM_NARROW_PHASE_AVX512)
  return &touching_pairs<Dim>;
#else
  return nullptr;
#endif
}

template NarrowPhase<2> narrow_phase_avx512<2>();
template NarrowPhase<3> narrow_phase_avx512<3>();

}  // namespace dem
