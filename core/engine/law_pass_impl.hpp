#pragma once
/** @file
 * @brief The body of the law pass (law_pass.hpp), a template on the lane
 *  type `T`; included only by the per-ISA translation units.
 */
#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "core/engine/contact_law.hpp"
#include "core/engine/law_pass.hpp"
#include "core/engine/laws/laws.hpp"

namespace dem::law_pass_detail {

template <class T>
constexpr std::size_t width() {
  if constexpr (std::is_same_v<T, double>) return 1;
  else return T::size;
}

/// A batch whose lane l is f(l).
template <class T, class F, std::size_t... L>
[[gnu::always_inline]] inline T lanes_of(F&& f, std::index_sequence<L...>) {
  if constexpr (std::is_same_v<T, double>) return f(0);
  else return T{f(L)...};
}
template <class T, class F>
[[gnu::always_inline]] inline T lanes_of(F&& f) {
  return lanes_of<T>(f, std::make_index_sequence<width<T>()>());
}
template <class T>
[[gnu::always_inline]] inline T load_lanes(const double* p) {
  if constexpr (std::is_same_v<T, double>) return *p;
  else return T::load_unaligned(p);
}
template <class T>
[[gnu::always_inline]] inline void store_lanes(double* p, const T& x) {
  if constexpr (std::is_same_v<T, double>) *p = x;
  else x.store_unaligned(p);
}
/// The motion records (LawPassArgs::motion) of the particles `idx[0..W)`,
/// slot by slot: out[s] holds slot s of each lane's record. One value at a
/// time here; the AVX2 and AVX-512 translation units specialise it with a
/// load per record and a transpose.
template <class T>
struct MotionRecords {
  static constexpr int stride = 8;
  [[gnu::always_inline]] static void load(const double* motion, const int* idx, T (&out)[stride]) {
    for (int s = 0; s < stride; ++s)
      out[s] = lanes_of<T>([&](std::size_t l) { return motion[static_cast<std::size_t>(idx[l]) * stride + s]; });
  }
};

template <class T, class Law, int Features, int Dim>
void run(const LawPassArgs<Dim>& a) {
  using Args = LawPassArgs<Dim>;
  static_assert(MotionRecords<T>::stride == Args::motion_stride);
  constexpr std::size_t W = width<T>();
  constexpr int NW = LawPassArgs<Dim>::n_omega;
  constexpr int K = LawCoefficients<double>::size;
  const T dt(a.dt);
  for (std::size_t k = 0; k < a.n; k += W) {
    const int* const ci = a.i + k;
    const int* const cj = a.j + k;
    const std::size_t* const ce = a.entry + k;
    LaneVec<T, Dim> dx;
    for (int d = 0; d < Dim; ++d) dx[d] = load_lanes<T>(a.dx[d] + k);
    T mi[Args::motion_stride], mj[Args::motion_stride];
    MotionRecords<T>::load(a.motion, ci, mi);
    MotionRecords<T>::load(a.motion, cj, mj);
    const T ri = mi[Args::slot_radius];
    const T rj = mj[Args::slot_radius];
    const T r = lane_sqrt(dot(dx, dx));
    const T inv_r = T(1.0) / r;
    LaneVec<T, Dim> n;
    for (int d = 0; d < Dim; ++d) n[d] = dx[d] * inv_r;
    const T overlap = ri + rj - r;
    LaneOmega<T, Dim> wi, wj, w_sum;
    for (int d = 0; d < NW; ++d) {
      wi[d] = mi[Args::slot_w + d];
      wj[d] = mj[Args::slot_w + d];
      w_sum[d] = ri * wi[d] + rj * wj[d];
    }
    LaneVec<T, Dim> vi, vj;
    for (int d = 0; d < Dim; ++d) {
      vi[d] = mi[Args::slot_v + d];
      vj[d] = mj[Args::slot_v + d];
    }
    const LaneVec<T, Dim> wxn = cross_wr<T, Dim>(w_sum, n);
    LaneVec<T, Dim> v_rel;
    for (int d = 0; d < Dim; ++d) v_rel[d] = vi[d] - vj[d] - wxn[d];
    // The pair's coefficients, lane by lane.
    const double* pair[W];
    for (std::size_t l = 0; l < W; ++l)
      pair[l] = a.coefficients + K * (a.species[ci[l]] * a.n_species + a.species[cj[l]]);
    LawCoefficients<T> c;
    c.k_n = lanes_of<T>([&](std::size_t l) { return pair[l][0]; });
    c.k_t = lanes_of<T>([&](std::size_t l) { return pair[l][1]; });
    c.damping = lanes_of<T>([&](std::size_t l) { return pair[l][2]; });
    c.mu = lanes_of<T>([&](std::size_t l) { return pair[l][3]; });
    if constexpr ((Features & tangential_damping) != 0)
      c.tangential_damping = lanes_of<T>([&](std::size_t l) { return pair[l][4]; });
    if constexpr ((Features & rolling_resistance) != 0)
      c.rolling_friction = lanes_of<T>([&](std::size_t l) { return pair[l][5]; });
    // R* and m* (a fixed particle has infinite mass: m* is the moving one's).
    const T r_eff = ri * rj / (ri + rj);
    const T m_eff = T(1.0) / (mi[Args::slot_inv_mass] + mj[Args::slot_inv_mass]);
    LaneVec<T, Dim> xi;
    for (int d = 0; d < Dim; ++d) xi[d] = lanes_of<T>([&](std::size_t l) { return a.springs[ce[l] * Dim + d]; });
    LaneOmega<T, Dim> w_rel;
    if constexpr ((Features & rolling_resistance) != 0)
      for (int d = 0; d < NW; ++d) w_rel[d] = wi[d] - wj[d];
    const ContactForce<T, Dim> f = contact_force<Law, Features>(c, overlap, n, v_rel, w_rel, r_eff, m_eff, dt, xi);
    const LaneOmega<T, Dim> tn = cross_rf<T, Dim>(n, f.force);
    for (int d = 0; d < Dim; ++d) {
      store_lanes(a.force[d] + k, f.force[d]);
      // Lanes in order: a padding lane (a copy of the last contact) writes
      // the same spring after it.
      if constexpr (std::is_same_v<T, double>) {
        a.springs[ce[0] * Dim + d] = xi[d];
      } else {
        alignas(64) double buf[W];
        xi[d].store_aligned(buf);
        for (std::size_t l = 0; l < W; ++l) a.springs[ce[l] * Dim + d] = buf[l];
      }
    }
    for (int d = 0; d < NW; ++d) {
      store_lanes(a.lever_i[d] + k, ri * tn[d]);
      store_lanes(a.lever_j[d] + k, rj * tn[d]);
      if constexpr ((Features & rolling_resistance) != 0) store_lanes(a.rolling[d] + k, f.rolling[d]);
    }
    store_lanes(a.overlap + k, overlap);
    store_lanes(a.d_min + k, T(2.0) * lane_min(ri, rj));
  }
}

/// The kernels of lane type T for one law: [features].
template <class T, class Law, int Dim, int... F>
constexpr std::array<LawPass<Dim>, n_feature_sets> kernels_of(std::integer_sequence<int, F...>) {
  return {&run<T, Law, F, Dim>...};
}

/// The kernels of lane type T: [law][features], over every law of Laws.
template <class T, int Dim, class... L>
constexpr std::array<std::array<LawPass<Dim>, n_feature_sets>, sizeof...(L)> kernel_table(LawList<L...>) {
  return {kernels_of<T, L, Dim>(std::make_integer_sequence<int, n_feature_sets>{})...};
}

template <class T, int Dim>
LawPass<Dim> select(ContactLaw law, int features) {
  static constexpr auto table = kernel_table<T, Dim>(Laws{});
  return table[static_cast<std::size_t>(law)][features & (n_feature_sets - 1)];
}

}  // namespace dem::law_pass_detail
