#pragma once
/** @file
 * @brief The contact law over the touching pairs of a chunk: the vector
 *  stage of the contact pass (ContactForces), one function per law, feature
 *  set and instruction set, chosen at run time.
 *
 * Arrays in, arrays out (raw pointers, no Eigen): the per-ISA kernels are
 * compiled in their own translation units (law_pass_sse2.cpp,
 * law_pass_avx2.cpp with -mavx2 -mfma, law_pass_avx512.cpp with -mavx512f
 * -mavx512cd -mavx512dq -mavx512bw -mavx512vl) and share no inline function with the rest of the
 * program, so no AVX2 or AVX-512 code can leak into the portable one.
 */
#include <array>
#include <cstddef>
#include <string>

#include "core/engine/material.hpp"
#include "core/engine/motion_record.hpp"

namespace dem {

/// The widest batch of any kernel: the caller reserves this many lanes
/// beyond its contacts and pads its contact arrays to a multiple of the
/// kernel's batch (simd_lanes()), the padding lanes repeating the last
/// contact (so each kernel's last batch reads lanes that exist; they write
/// the last contact's spring again, to the same value, in the same batch).
inline constexpr std::size_t max_lanes = 8;

/** @brief The instruction sets the contact law is compiled for. */
enum class SimdIsa { scalar, sse2, avx2_fma, avx512 };

/** @brief The best instruction set of this machine among those built
 *  (AVX-512 F + CD + DQ + BW + VL where the CPU and the OS support them, else AVX2
 *  with FMA, else SSE2 on x86-64, else scalar), unless the environment
 *  variable `DEM_SIMD` (`scalar`, `sse2`, `avx2`, `avx512`) names another;
 *  read once.
 *  @throws InputError for a `DEM_SIMD` this build or machine cannot run. */
SimdIsa simd_isa();
/** @brief `scalar`, `sse2`, `avx2+fma`, `avx512`. */
const char* simd_isa_name(SimdIsa isa);

/** @brief The touching pairs of a chunk and where the law reads and writes. */
template <int Dim>
struct LawPassArgs {
  static constexpr int n_omega = Dim == 3 ? 3 : 1;
  std::size_t n = 0;                    ///< contacts (the arrays hold them padded to a multiple of simd_lanes())
  const int* i = nullptr;               ///< the particle the force acts on
  const int* j = nullptr;               ///< the other one
  const std::size_t* entry = nullptr;   ///< the pair's neighbour-list entry (its spring)
  std::array<const double*, Dim> dx{};  ///< x_i - x_j (image of j), per axis
  /// What the law reads of each particle, one MotionRecord of
  /// motion_stride doubles (64 bytes, a cache line) a particle: velocity at
  /// slot_v, angular velocity at slot_w, radius, inverse mass; the rest
  /// zero. One load a record and a transpose fill the lanes
  /// (law_pass_avx2.cpp, law_pass_avx512.cpp), where one value at a time
  /// took a load and an insert each.
  const double* motion = nullptr;
  static constexpr int motion_stride = MotionRecord<Dim>::stride;
  static constexpr int slot_v = MotionRecord<Dim>::slot_v, slot_w = MotionRecord<Dim>::slot_w,
                       slot_radius = MotionRecord<Dim>::slot_radius, slot_inv_mass = MotionRecord<Dim>::slot_inv_mass;
  const int* species = nullptr;
  const double* coefficients = nullptr;  ///< LawCoefficients<double> of species pair (a, b) at a n_species + b
  int n_species = 1;
  double dt = 0.0;
  double* springs = nullptr;  ///< tangential springs, Dim per list entry (read and advanced)
  std::array<double*, Dim> force{};        ///< out: force on i
  /// out: r_i n x F and r_j n x F, the levers of the force on i and on j
  /// (torque on i: -r_i n x F, on j: -r_j n x F, besides the rolling torque)
  std::array<double*, n_omega> lever_i{}, lever_j{};
  double* d_min = nullptr;  ///< out: the smaller diameter, 2 min(r_i, r_j)
  std::array<double*, n_omega> rolling{};  ///< out: rolling torque on i (with ContactFeature::rolling_resistance)
  double* overlap = nullptr;               ///< out
};

template <int Dim>
using LawPass = void (*)(const LawPassArgs<Dim>&);

/** @brief The law pass of `law` with `features` (ContactFeature bits) for `isa`. */
template <int Dim>
LawPass<Dim> law_pass(SimdIsa isa, ContactLaw law, int features);

/// The kernels of each instruction set (law_pass_*.cpp).
template <int Dim>
LawPass<Dim> law_pass_scalar(ContactLaw law, int features);
template <int Dim>
LawPass<Dim> law_pass_sse2(ContactLaw law, int features);
template <int Dim>
LawPass<Dim> law_pass_avx2(ContactLaw law, int features);
template <int Dim>
LawPass<Dim> law_pass_avx512(ContactLaw law, int features);
/// The contacts one batch of `isa`'s kernel takes (1 for scalar).
std::size_t simd_lanes(SimdIsa isa);

}  // namespace dem
