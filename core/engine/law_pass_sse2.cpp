// The law pass two contacts at a time (SSE2, every x86-64).
#include "core/engine/law_pass_impl.hpp"

#if defined(__SSE2__)
#include <xsimd/xsimd.hpp>
#endif

namespace dem {

template <int Dim>
LawPass<Dim> law_pass_sse2(ContactLaw law, int features) {
#if defined(__SSE2__)
  return law_pass_detail::select<xsimd::batch<double, xsimd::sse2>, Dim>(law, features);
#else
  (void)law, (void)features;
  return nullptr;
#endif
}

template LawPass<2> law_pass_sse2<2>(ContactLaw, int);
template LawPass<3> law_pass_sse2<3>(ContactLaw, int);

}  // namespace dem
