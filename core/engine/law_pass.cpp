#include "core/engine/law_pass.hpp"

#include <cstdlib>
#include <string>

#include "core/common/errors.hpp"

namespace dem {

namespace {

bool cpu_has_avx2_fma() {
#if defined(__x86_64__) || defined(__i386__)
  // GCC's checks include the OS's support of the AVX state (XGETBV).
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

bool cpu_has_avx512() {
#if defined(__x86_64__) || defined(__i386__)
  // GCC's checks include the OS's support of the AVX-512 state (XGETBV).
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

SimdIsa choose() {
  const bool sse2 = law_pass_sse2<3>(ContactLaw::hertz_mindlin, 0) != nullptr;
  const bool avx2 = law_pass_avx2<3>(ContactLaw::hertz_mindlin, 0) != nullptr && cpu_has_avx2_fma();
  const bool avx512 = law_pass_avx512<3>(ContactLaw::hertz_mindlin, 0) != nullptr && cpu_has_avx512();
  const char* env = std::getenv("DEM_SIMD");
  if (env == nullptr || *env == '\0')
    return avx512 ? SimdIsa::avx512 : avx2 ? SimdIsa::avx2_fma : sse2 ? SimdIsa::sse2 : SimdIsa::scalar;
  const std::string s = env;
  if (s == "scalar") return SimdIsa::scalar;
  if (s == "sse2" && sse2) return SimdIsa::sse2;
  if (s == "avx2" && avx2) return SimdIsa::avx2_fma;
  if (s == "avx512" && avx512) return SimdIsa::avx512;
  if (s == "sse2" || s == "avx2" || s == "avx512")
    throw InputError("DEM_SIMD=" + s + ": this " + (s == "sse2" ? "build" : "build or machine") +
                     " cannot run it (available: scalar" + (sse2 ? ", sse2" : "") + (avx2 ? ", avx2" : "") +
                     (avx512 ? ", avx512" : "") + ")");
  throw InputError("DEM_SIMD=" + s + ": unknown instruction set (scalar, sse2, avx2 or avx512)");
}

}  // namespace

SimdIsa simd_isa() {
  static const SimdIsa isa = choose();
  return isa;
}

const char* simd_isa_name(SimdIsa isa) {
  switch (isa) {
    case SimdIsa::scalar: return "scalar";
    case SimdIsa::sse2: return "sse2";
    case SimdIsa::avx2_fma: return "avx2+fma";
    case SimdIsa::avx512: return "avx512";
  }
  return "scalar";
}

std::size_t simd_lanes(SimdIsa isa) {
  switch (isa) {
    case SimdIsa::scalar: return 1;
    case SimdIsa::sse2: return 2;
    case SimdIsa::avx2_fma: return 4;
    case SimdIsa::avx512: return 8;
  }
  return 1;
}

template <int Dim>
LawPass<Dim> law_pass(SimdIsa isa, ContactLaw law, int features) {
  LawPass<Dim> f = nullptr;
  if (isa == SimdIsa::avx512) f = law_pass_avx512<Dim>(law, features);
  else if (isa == SimdIsa::avx2_fma) f = law_pass_avx2<Dim>(law, features);
  else if (isa == SimdIsa::sse2) f = law_pass_sse2<Dim>(law, features);
  if (f == nullptr) f = law_pass_scalar<Dim>(law, features);
  return f;
}

template LawPass<2> law_pass<2>(SimdIsa, ContactLaw, int);
template LawPass<3> law_pass<3>(SimdIsa, ContactLaw, int);

}  // namespace dem
