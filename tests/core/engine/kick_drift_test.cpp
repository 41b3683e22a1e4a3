/** @file
 * @brief The AVX-512 drift pass against the one-particle form
 *  (VelocityVerlet::kick_drift_reset with another instruction set): the
 *  same positions, velocities, spins, reset forces and torques, motion
 *  records and displacement statistics, bitwise, for free, held and turning
 *  particles, one and two kicks, with and without reference positions, on
 *  one and two threads, and a count of particles that leaves a tail.
 */
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/engine/kick_drift.hpp"
#include "core/engine/motion_record.hpp"
#include "core/engine/velocity_verlet.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::RestoreThreads;
using testing::cpu_has_avx512;

/// Bitwise equality of two doubles (NaN and the sign of zero included).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Particles<3> random_particles(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles<3> p;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng)), v(u(rng), u(rng), u(rng));
    const bool fixed = k % 7 == 3 || k % 11 == 0;
    const std::size_t i = p.add(x, v, dp * (1.0 + 0.3 * u(rng)), 2500.0, 0, fixed, Inertia::sphere, k % 3 == 0);
    if (fixed) {
      // What add() zeroes for a fixed particle set anyway: both forms must
      // leave it in place (and a held one unturned) by its flag, not
      // because its velocity or inverse mass or inertia happen to be zero.
      p.v[i] = v;
      p.inv_mass[i] = 1.0 / (1.0 + u(rng) * u(rng));
      p.inv_inertia[i] = 1e3 * p.inv_mass[i];
    }
    for (int a = 0; a < 3; ++a) {
      p.f[i][a] = 1e-3 * u(rng);
      p.torque[i][a] = 1e-7 * u(rng);
      p.w[i][a] = 20.0 * u(rng);
    }
  }
  return p;
}

TEST(KickDrift, Avx512IsTheOneParticleForm) {
  if (kick_drift_avx512<3>() == nullptr || !cpu_has_avx512())
    GTEST_SKIP() << "no AVX-512 drift pass in this build or on this machine";
  const RestoreThreads restore;
  using R = MotionRecord<3>;
  const std::size_t n = 2 * 1024 + 64 * 3 + 13;  // two threads (threads_for), a tail within a block
  const Eigen::Vector3d gravity(4.9, -8.5, 0.3), centre(1e-4, -2e-4, 3e-4);
  std::size_t checked = 0;
  for (const int threads : {1, 2})
    for (const int kicks : {1, 2})
      for (const bool with_ref : {false, true}) {
        omp_set_num_threads(threads);
        Particles<3> one = random_particles(n, 11u + kicks), eight = one;
        std::vector<Eigen::Vector3d> ref;
        if (with_ref) {
          std::mt19937 rng(5);
          std::uniform_real_distribution<double> u(-1e-3, 1e-3);
          for (const auto& x : one.x) ref.push_back(x + Eigen::Vector3d(u(rng), u(rng), u(rng)));
        }
        std::vector<double> rec_one(n * R::stride, -1.0), rec_eight(n * R::stride, -2.0);
        const DriftStats<3> s1 = VelocityVerlet<3>::kick_drift_reset(one, 1e-5, kicks, gravity, ref, centre,
                                                                     rec_one.data(), SimdIsa::avx2_fma);
        const DriftStats<3> s8 = VelocityVerlet<3>::kick_drift_reset(eight, 1e-5, kicks, gravity, ref, centre,
                                                                     rec_eight.data(), SimdIsa::avx512);
        const std::string where = std::to_string(threads) + " threads, " + std::to_string(kicks) + " kicks" +
                                  (with_ref ? ", reference positions" : "");
        for (std::size_t i = 0; i < n; ++i)
          for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(same_bits(one.x[i][a], eight.x[i][a])) << "x of " << i << ", " << where;
            ASSERT_TRUE(same_bits(one.v[i][a], eight.v[i][a])) << "v of " << i << ", " << where;
            ASSERT_TRUE(same_bits(one.f[i][a], eight.f[i][a])) << "f of " << i << ", " << where;
            ASSERT_TRUE(same_bits(one.w[i][a], eight.w[i][a])) << "w of " << i << ", " << where;
            ASSERT_TRUE(same_bits(one.torque[i][a], eight.torque[i][a])) << "torque of " << i << ", " << where;
          }
        for (std::size_t k = 0; k < rec_one.size(); ++k)
          ASSERT_TRUE(same_bits(rec_one[k], rec_eight[k])) << "record slot " << k << ", " << where;
        EXPECT_TRUE(same_bits(s1.v2_max, s8.v2_max)) << where;
        EXPECT_TRUE(same_bits(s1.d2_max, s8.d2_max)) << where;
        EXPECT_TRUE(same_bits(s1.d2_centred_max, s8.d2_centred_max)) << where;
        for (int a = 0; a < 3; ++a) {
          EXPECT_TRUE(same_bits(s1.d_lo[a], s8.d_lo[a])) << where;
          EXPECT_TRUE(same_bits(s1.d_hi[a], s8.d_hi[a])) << where;
        }
        if (with_ref) {
          EXPECT_GT(s1.d2_max, 0.0);
        }
        EXPECT_GT(s1.v2_max, 0.0);
        // The pass moved them: the comparison is not of untouched arrays.
        const Particles<3> start = random_particles(n, 11u + kicks);
        std::size_t moved = 0, turned = 0;
        for (std::size_t i = 0; i < n; ++i) {
          moved += one.x[i] != start.x[i];
          turned += one.fixed[i] == Particles<3>::turning && one.w[i] != start.w[i];
          if (one.fixed[i]) {  // in place; a held one unturned
            ASSERT_EQ(one.x[i], start.x[i]) << i << ", " << where;
            ASSERT_EQ(one.v[i], start.v[i]) << i << ", " << where;
            if (one.fixed[i] == Particles<3>::held) {
              ASSERT_EQ(one.w[i], start.w[i]) << i << ", " << where;
            }
          }
        }
        EXPECT_GT(moved, n / 2) << where;
        EXPECT_GT(turned, 0u) << where;
        ++checked;
      }
  EXPECT_EQ(checked, 8u);
}

TEST(KickDrift, NaNVelocityIsReportedByBothForms) {
  // A non-finite velocity makes v2_max NaN (Simulation's blow-up check),
  // whichever form ran; here in a particle the vector pass takes.
  if (kick_drift_avx512<3>() == nullptr || !cpu_has_avx512())
    GTEST_SKIP() << "no AVX-512 drift pass in this build or on this machine";
  for (const SimdIsa isa : {SimdIsa::avx2_fma, SimdIsa::avx512}) {
    Particles<3> p = random_particles(100, 3);
    std::size_t i = 0;
    while (p.fixed[i]) ++i;
    p.v[i][1] = std::nan("");
    const DriftStats<3> s =
        VelocityVerlet<3>::kick_drift_reset(p, 1e-5, 1, Eigen::Vector3d(0, -9.81, 0), {}, Eigen::Vector3d::Zero(),
                                            nullptr, isa);
    EXPECT_TRUE(std::isnan(s.v2_max)) << simd_isa_name(isa);
  }
}

}  // namespace
}  // namespace dem
