// The law pass eight contacts at a time (AVX-512 F, CD, DQ, BW and VL, the
// set of every AVX-512 CPU since Skylake-SP and Zen 4; FMA is part of F):
// compiled with -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl where
// the compiler targets x86-64, called only on machines that have all five
// (simd_isa(); the narrow phase, narrow_phase_avx512.cpp, needs VL). xsimd's
// AVX-512 DQ batches need BW at compile time.
#include "core/engine/law_pass_impl.hpp"

#if defined(__AVX512F__) && defined(__AVX512CD__) && defined(__AVX512DQ__) && defined(__AVX512BW__)
#include <immintrin.h>

#include <xsimd/xsimd.hpp>

namespace dem::law_pass_detail {

/// Eight motion records, one 512-bit load each, transposed into the eight
/// slots (three rounds of eight shuffles).
template <>
struct MotionRecords<xsimd::batch<double, xsimd::avx512bw>> {
  using T = xsimd::batch<double, xsimd::avx512bw>;
  static constexpr int stride = 8;
  [[gnu::always_inline]] static void load(const double* motion, const int* idx, T (&out)[stride]) {
    __m512d r[8], t[8], u[8];
    for (int l = 0; l < 8; ++l) r[l] = _mm512_loadu_pd(motion + static_cast<std::size_t>(idx[l]) * stride);
    for (int k = 0; k < 4; ++k) {  // t[2k]: slots 0, 2, 4, 6 of rows 2k, 2k+1; t[2k+1]: slots 1, 3, 5, 7
      t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);
      t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);
    }
    for (int h = 0; h < 2; ++h)  // rows 4h..4h+3: u[4h] slots 0, 4; u[4h+1] 2, 6; u[4h+2] 1, 5; u[4h+3] 3, 7
      for (int k = 0; k < 2; ++k) {
        u[4 * h + 2 * k] = _mm512_shuffle_f64x2(t[4 * h + k], t[4 * h + k + 2], 0x88);
        u[4 * h + 2 * k + 1] = _mm512_shuffle_f64x2(t[4 * h + k], t[4 * h + k + 2], 0xDD);
      }
    constexpr int first[4] = {0, 2, 1, 3};  // the lower slot of u[m] and u[m + 4]; the higher is 4 more
    for (int m = 0; m < 4; ++m) {
      out[first[m]] = T(_mm512_shuffle_f64x2(u[m], u[m + 4], 0x88));
      out[first[m] + 4] = T(_mm512_shuffle_f64x2(u[m], u[m + 4], 0xDD));
    }
  }
};

}  // namespace dem::law_pass_detail
#endif

namespace dem {

template <int Dim>
LawPass<Dim> law_pass_avx512(ContactLaw law, int features) {
#if defined(__AVX512F__) && defined(__AVX512CD__) && defined(__AVX512DQ__) && defined(__AVX512BW__)
  return law_pass_detail::select<xsimd::batch<double, xsimd::avx512bw>, Dim>(law, features);
#else
  (void)law, (void)features;
  return nullptr;
#endif
}

template LawPass<2> law_pass_avx512<2>(ContactLaw, int);
template LawPass<3> law_pass_avx512<3>(ContactLaw, int);

}  // namespace dem
