// The law pass four contacts at a time (AVX2 with FMA): compiled with
// -mavx2 -mfma where the compiler targets x86-64, called only on machines
// that have both (simd_isa()).
#include "core/engine/law_pass_impl.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

#include <xsimd/xsimd.hpp>

namespace dem::law_pass_detail {

/// Four motion records, two 256-bit loads each, transposed four slots at a
/// time (two rounds of four shuffles per half).
template <>
struct MotionRecords<xsimd::batch<double, xsimd::fma3<xsimd::avx2>>> {
  using T = xsimd::batch<double, xsimd::fma3<xsimd::avx2>>;
  static constexpr int stride = 8;
  [[gnu::always_inline]] static void load(const double* motion, const int* idx, T (&out)[stride]) {
    for (int half = 0; half < 2; ++half) {
      __m256d r[4];
      for (int l = 0; l < 4; ++l) r[l] = _mm256_loadu_pd(motion + static_cast<std::size_t>(idx[l]) * stride + 4 * half);
      const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
      const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
      out[4 * half + 0] = T(_mm256_permute2f128_pd(t0, t2, 0x20));
      out[4 * half + 1] = T(_mm256_permute2f128_pd(t1, t3, 0x20));
      out[4 * half + 2] = T(_mm256_permute2f128_pd(t0, t2, 0x31));
      out[4 * half + 3] = T(_mm256_permute2f128_pd(t1, t3, 0x31));
    }
  }
};

}  // namespace dem::law_pass_detail
#endif

namespace dem {

template <int Dim>
LawPass<Dim> law_pass_avx2(ContactLaw law, int features) {
#if defined(__AVX2__) && defined(__FMA__)
  return law_pass_detail::select<xsimd::batch<double, xsimd::fma3<xsimd::avx2>>, Dim>(law, features);
#else
  (void)law, (void)features;
  return nullptr;
#endif
}

template LawPass<2> law_pass_avx2<2>(ContactLaw, int);
template LawPass<3> law_pass_avx2<3>(ContactLaw, int);

}  // namespace dem
