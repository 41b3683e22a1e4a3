// The drift pass eight particles at a time (kick_drift.hpp). Built with
// -ffp-contract=off besides the AVX-512 flags: every product and sum must
// be rounded as the one-particle form rounds it (no fused multiply-add).
// The particles' vectors are stored x, y, z after one another; eight
// particles' are three registers, split into one register an axis for the
// arithmetic and merged back for the stores.
#include "core/engine/kick_drift.hpp"

#include "core/engine/motion_record.hpp"

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
#include <immintrin.h>
#define DEM_KICK_DRIFT_AVX512 1
#endif

namespace dem {

#if defined(DEM_KICK_DRIFT_AVX512)
namespace {

/// Index vectors of the splits and merges of eight 3-vectors (24 doubles,
/// flat index 3 k + c for particle k, axis c, in three registers). Plain
/// arrays, no library template: nothing compiled here may be shared with
/// the portable code.
struct Interleave3 {
  // split: axis c of the 8 particles, from (r0, r1) then (that, r2)
  long long split_a[3][8] = {}, split_b[3][8] = {};
  // merge: register r of the flat layout, from (X, Y) then (that, Z)
  long long merge_a[3][8] = {}, merge_b[3][8] = {};
  constexpr Interleave3() {
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 8; ++k) {
        const int j = 3 * k + c;  // flat index
        split_a[c][k] = j < 16 ? j : 0;
        split_b[c][k] = j < 16 ? k : 8 + (j - 16);
      }
    for (int r = 0; r < 3; ++r)
      for (int l = 0; l < 8; ++l) {
        const int j = 8 * r + l, c = j % 3, k = j / 3;
        merge_a[r][l] = c == 0 ? k : c == 1 ? 8 + k : 0;
        merge_b[r][l] = c == 2 ? 8 + k : l;
      }
  }
};
constexpr Interleave3 interleave3{};

[[gnu::always_inline]] inline __m512i index(const long long (&a)[8]) { return _mm512_loadu_si512(a); }

/// Loads eight 3-vectors from `p` (24 doubles) as one register an axis.
[[gnu::always_inline]] inline void load3(const double* p, __m512d (&out)[3]) {
  const __m512d r0 = _mm512_loadu_pd(p), r1 = _mm512_loadu_pd(p + 8), r2 = _mm512_loadu_pd(p + 16);
  for (int c = 0; c < 3; ++c)
    out[c] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(r0, index(interleave3.split_a[c]), r1),
                                    index(interleave3.split_b[c]), r2);
}

/// Stores eight 3-vectors, one register an axis, to `p` (24 doubles).
[[gnu::always_inline]] inline void store3(double* p, const __m512d (&in)[3]) {
  for (int r = 0; r < 3; ++r)
    _mm512_storeu_pd(p + 8 * r,
                     _mm512_permutex2var_pd(_mm512_permutex2var_pd(in[0], index(interleave3.merge_a[r]), in[1]),
                                            index(interleave3.merge_b[r]), in[2]));
}

/// Stores the 8 x 8 matrix of rows `row` (row s: slot s of eight records)
/// as eight records of eight doubles from `p`.
[[gnu::always_inline]] inline void store_transposed(double* p, const __m512d (&row)[8]) {
  __m512d t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(row[2 * k], row[2 * k + 1]);  // rows 2k, 2k+1 at records 0, 2, 4, 6
    t[2 * k + 1] = _mm512_unpackhi_pd(row[2 * k], row[2 * k + 1]);  // at records 1, 3, 5, 7
  }
  for (int h = 0; h < 2; ++h) {  // rows 0-3, then 4-7
    u[4 * h + 0] = _mm512_shuffle_f64x2(t[4 * h], t[4 * h + 2], 0x88);      // records 0, 4
    u[4 * h + 1] = _mm512_shuffle_f64x2(t[4 * h], t[4 * h + 2], 0xDD);      // records 2, 6
    u[4 * h + 2] = _mm512_shuffle_f64x2(t[4 * h + 1], t[4 * h + 3], 0x88);  // records 1, 5
    u[4 * h + 3] = _mm512_shuffle_f64x2(t[4 * h + 1], t[4 * h + 3], 0xDD);  // records 3, 7
  }
  constexpr int S = 8;
  _mm512_storeu_pd(p + 0 * S, _mm512_shuffle_f64x2(u[0], u[4], 0x88));
  _mm512_storeu_pd(p + 4 * S, _mm512_shuffle_f64x2(u[0], u[4], 0xDD));
  _mm512_storeu_pd(p + 2 * S, _mm512_shuffle_f64x2(u[1], u[5], 0x88));
  _mm512_storeu_pd(p + 6 * S, _mm512_shuffle_f64x2(u[1], u[5], 0xDD));
  _mm512_storeu_pd(p + 1 * S, _mm512_shuffle_f64x2(u[2], u[6], 0x88));
  _mm512_storeu_pd(p + 5 * S, _mm512_shuffle_f64x2(u[2], u[6], 0xDD));
  _mm512_storeu_pd(p + 3 * S, _mm512_shuffle_f64x2(u[3], u[7], 0x88));
  _mm512_storeu_pd(p + 7 * S, _mm512_shuffle_f64x2(u[3], u[7], 0xDD));
}

/// The eight lanes of `v` folded by `op`, lane 0 first.
template <class Op>
double lanes(__m512d v, Op op) {
  double l[8];
  _mm512_storeu_pd(l, v);
  double r = l[0];
  for (int k = 1; k < 8; ++k) r = op(r, l[k]);
  return r;
}

/// (a a + b b) + c c, as Eigen's squaredNorm of a 3-vector.
[[gnu::always_inline]] inline __m512d squared_norm(__m512d a, __m512d b, __m512d c) {
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(a, a), _mm512_mul_pd(b, b)), _mm512_mul_pd(c, c));
}

std::size_t kick_drift(KickDriftArgs<3>& a) {
  using R = MotionRecord<3>;
  static_assert(R::stride == 8 && R::slot_v == 0 && R::slot_w == 3 && R::slot_radius == 6 && R::slot_inv_mass == 7,
                "one record a row of the transpose");
  const std::size_t count = (a.i1 - a.i0) / 8 * 8;
  const __m512d h = _mm512_set1_pd(a.h), dt = _mm512_set1_pd(a.dt), zero = _mm512_setzero_pd();
  const __m512d inf = _mm512_set1_pd(__builtin_inf()), minus_inf = _mm512_set1_pd(-__builtin_inf());
  __m512d gravity[3], centre[3];
  for (int c = 0; c < 3; ++c) gravity[c] = _mm512_set1_pd(a.gravity[c]), centre[c] = _mm512_set1_pd(a.centre[c]);
  __m512d v2_max = zero, v2_sum = zero, x_sum = zero, d2_max = zero, d2c_max = zero;
  __m512d lo[3] = {inf, inf, inf}, hi[3] = {minus_inf, minus_inf, minus_inf};
  const __m128i turning = _mm_set1_epi8(2);
  for (std::size_t i = a.i0; i < a.i0 + count; i += 8) {
    const __m128i fixed = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(a.fixed + i));
    const __mmask8 moving = static_cast<__mmask8>(_mm_cmpeq_epi8_mask(fixed, _mm_setzero_si128()));
    const __mmask8 turns = moving | static_cast<__mmask8>(_mm_cmpeq_epi8_mask(fixed, turning));
    const __m512d inv_m = _mm512_loadu_pd(a.inv_mass + i), inv_i = _mm512_loadu_pd(a.inv_inertia + i);
    const __m512d am = _mm512_mul_pd(h, inv_m), bm = _mm512_mul_pd(h, inv_i);
    __m512d x[3], v[3], f[3], w[3], t[3];
    load3(a.x + 3 * i, x);
    load3(a.v + 3 * i, v);
    load3(a.f + 3 * i, f);
    load3(a.w + 3 * i, w);
    load3(a.torque + 3 * i, t);
    for (int c = 0; c < 3; ++c) {
      __m512d vc = v[c], wc = w[c];
      if (a.kicks == 2) {
        vc = _mm512_add_pd(vc, _mm512_mul_pd(am, f[c]));
        wc = _mm512_add_pd(wc, _mm512_mul_pd(bm, t[c]));
      }
      vc = _mm512_add_pd(vc, _mm512_mul_pd(am, f[c]));
      wc = _mm512_add_pd(wc, _mm512_mul_pd(bm, t[c]));
      v[c] = _mm512_mask_blend_pd(moving, v[c], vc);
      w[c] = _mm512_mask_blend_pd(turns, w[c], wc);
      x[c] = _mm512_mask_blend_pd(moving, x[c], _mm512_add_pd(x[c], _mm512_mul_pd(dt, v[c])));
      f[c] = _mm512_maskz_div_pd(moving, gravity[c], inv_m);
    }
    store3(a.x + 3 * i, x);
    store3(a.v + 3 * i, v);
    store3(a.f + 3 * i, f);
    store3(a.w + 3 * i, w);
    for (int r = 0; r < 3; ++r) _mm512_storeu_pd(a.torque + 3 * i + 8 * r, zero);
    const __m512d v2 = squared_norm(v[0], v[1], v[2]);
    v2_max = _mm512_mask_max_pd(v2_max, moving, v2, v2_max);  // std::max(v2_max, v2)
    v2_sum = _mm512_mask_add_pd(v2_sum, moving, v2_sum, v2);
    x_sum = _mm512_mask_add_pd(x_sum, moving, x_sum, _mm512_add_pd(_mm512_add_pd(x[0], x[1]), x[2]));
    if (a.x_ref) {
      __m512d ref[3], d[3], dc[3];
      load3(a.x_ref + 3 * i, ref);
      for (int c = 0; c < 3; ++c) {
        d[c] = _mm512_sub_pd(x[c], ref[c]);
        dc[c] = _mm512_sub_pd(d[c], centre[c]);
        lo[c] = _mm512_min_pd(d[c], lo[c]);  // std::min(lo, d)
        hi[c] = _mm512_max_pd(d[c], hi[c]);
      }
      d2_max = _mm512_max_pd(squared_norm(d[0], d[1], d[2]), d2_max);
      d2c_max = _mm512_max_pd(squared_norm(dc[0], dc[1], dc[2]), d2c_max);
    }
    if (a.motion) {
      const __m512d row[8] = {v[0], v[1], v[2], w[0], w[1], w[2], _mm512_loadu_pd(a.radius + i), inv_m};
      store_transposed(a.motion + R::stride * i, row);
    }
  }
  // The lanes reduced through memory (GCC 12's _mm512_reduce_* set off
  // -Wuninitialized on its own headers, GCC bug 105593).
  // (std::max and std::min written out: no library template here.)
  const auto max = [](double p, double q) { return p < q ? q : p; };
  const auto min = [](double p, double q) { return q < p ? q : p; };
  const auto sum = [](double p, double q) { return p + q; };
  a.v2_max = lanes(v2_max, max);
  a.v2_sum = lanes(v2_sum, sum);
  a.x_sum = lanes(x_sum, sum);
  a.d2_max = lanes(d2_max, max);
  a.d2c_max = lanes(d2c_max, max);
  for (int c = 0; c < 3; ++c) {
    a.lo[c] = lanes(lo[c], min);
    a.hi[c] = lanes(hi[c], max);
  }
  return count;
}

}  // namespace
#endif

template <>
KickDriftKernel<2> kick_drift_avx512<2>() {
  return nullptr;
}

template <>
KickDriftKernel<3> kick_drift_avx512<3>() {
#if defined(DEM_KICK_DRIFT_AVX512)
  return &kick_drift;
#else
  return nullptr;
#endif
}

}  // namespace dem
