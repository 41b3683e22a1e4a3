// The law pass one contact at a time (no SIMD): the reference the vector
// kernels are tested against, and the kernel of machines without SSE2.
#include "core/engine/law_pass_impl.hpp"

namespace dem {

template <int Dim>
LawPass<Dim> law_pass_scalar(ContactLaw law, int features) {
  return law_pass_detail::select<double, Dim>(law, features);
}

template LawPass<2> law_pass_scalar<2>(ContactLaw, int);
template LawPass<3> law_pass_scalar<3>(ContactLaw, int);

}  // namespace dem
