// The law pass four contacts at a time (AVX2 with FMA): compiled with
// -mavx2 -mfma where the compiler targets x86-64, called only on machines
// that have both (simd_isa()).
#include "core/engine/law_pass_impl.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <xsimd/xsimd.hpp>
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
