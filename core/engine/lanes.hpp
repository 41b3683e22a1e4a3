#pragma once
/** @file
 * @brief Arithmetic written once for one contact (`double`) and for a
 *  batch of contacts (an `xsimd::batch<double, Arch>`, one contact a lane).
 *
 * The contact laws (contact_law.hpp) are templates on the number type `T`;
 * these helpers are what they use besides `+ - * /` and comparisons. For a
 * batch they call xsimd's functions (found by argument-dependent lookup, so
 * this header does not include xsimd); for `double` they have the same
 * semantics lane for lane, including the edge cases the laws rely on:
 * `lane_min(NaN, b)` is `b` (x86's `minpd`), `lane_abs` clears the sign bit.
 * So the scalar path and a vector path give the same results to round-off
 * (bitwise where the compiler contracts nothing into FMAs).
 */
#include <cmath>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem {

/** @brief Square root of `x >= 0` without the errno check of std::sqrt
 *  (same value: IEEE square root). */
[[gnu::always_inline]] inline double sqrt_nonneg(double x) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x)));
#else
  return std::sqrt(x);
#endif
}

template <class T>
[[gnu::always_inline]] inline T lane_sqrt(const T& x) {
  if constexpr (std::is_same_v<T, double>) return sqrt_nonneg(x);
  else return sqrt(x);
}
/// `a < b ? a : b`: the second operand when either is NaN, as `minpd`.
template <class T>
[[gnu::always_inline]] inline T lane_min(const T& a, const T& b) {
  if constexpr (std::is_same_v<T, double>) return a < b ? a : b;
  else return min(a, b);
}
/// `a > b ? a : b`, as `maxpd`.
template <class T>
[[gnu::always_inline]] inline T lane_max(const T& a, const T& b) {
  if constexpr (std::is_same_v<T, double>) return a > b ? a : b;
  else return max(a, b);
}
template <class T>
[[gnu::always_inline]] inline T lane_abs(const T& a) {
  if constexpr (std::is_same_v<T, double>) return std::fabs(a);
  else return abs(a);
}
/// Whether any lane of `mask` is set.
template <class M>
[[gnu::always_inline]] inline bool lane_any(const M& mask) {
  if constexpr (std::is_same_v<M, bool>) return mask;
  else return any(mask);
}
/// `a` where `mask`, else `b`, lane by lane.
template <class M, class T>
[[gnu::always_inline]] inline T lane_select(const M& mask, const T& a, const T& b) {
  if constexpr (std::is_same_v<T, double>) return mask ? a : b;
  else return select(mask, a, b);
}

/** @brief A vector of `N` components, each a `T` (one contact's or a
 *  batch's): the contact laws' vectors, written once for both. */
template <class T, int N>
struct LaneVec {
  T c[N];
  T& operator[](int k) { return c[k]; }
  const T& operator[](int k) const { return c[k]; }
  static constexpr int size() { return N; }
};

template <class T, int N>
[[gnu::always_inline]] inline T dot(const LaneVec<T, N>& a, const LaneVec<T, N>& b) {
  T s = a[0] * b[0];
  for (int k = 1; k < N; ++k) s = s + a[k] * b[k];
  return s;
}
/// Angular quantities of dimension `Dim`: one component (about z) in 2D.
template <class T, int Dim>
using LaneOmega = LaneVec<T, Dim == 3 ? 3 : 1>;

/// omega x r (2D: omega along z).
template <class T, int Dim>
[[gnu::always_inline]] inline LaneVec<T, Dim> cross_wr(const LaneOmega<T, Dim>& w, const LaneVec<T, Dim>& r) {
  if constexpr (Dim == 3)
    return {{w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]}};
  else
    return {{-(w[0] * r[1]), w[0] * r[0]}};
}
/// r x f (2D: its z component).
template <class T, int Dim>
[[gnu::always_inline]] inline LaneOmega<T, Dim> cross_rf(const LaneVec<T, Dim>& r, const LaneVec<T, Dim>& f) {
  if constexpr (Dim == 3)
    return {{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]}};
  else
    return {{r[0] * f[1] - r[1] * f[0]}};
}

}  // namespace dem
