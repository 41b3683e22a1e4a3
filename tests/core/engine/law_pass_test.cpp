/** @file
 * @brief The law pass of every instruction set against the scalar one, on
 *  a few thousand random contacts, for every law and feature set: the same
 *  forces, torques and springs, bitwise on SSE2 (the same IEEE operations
 *  in the same order), to round-off on AVX2 (FMA contracts some of them).
 *  And the scalar pass against the law evaluated on one contact
 *  (contact_force), which the wall contacts and the diagnostics use.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/engine/laws/laws.hpp"
#include "core/engine/law_pass.hpp"
#include "dims.hpp"

namespace dem {
namespace {


/// Random particles and touching pairs, and the arrays the pass writes.
template <int Dim>
struct Contacts {
  static constexpr int NW = Dim == 3 ? 3 : 1;
  std::size_t n = 0;
  std::vector<int> i, j, species;
  std::vector<std::size_t> entry;
  std::array<std::vector<double>, Dim> dx, force;
  std::array<std::vector<double>, NW> lever_i, lever_j, rolling;
  std::vector<double> v, w, radius, inv_mass, springs, overlap, d_min;
  std::vector<double> motion;  ///< LawPassArgs::motion of v, w, radius, inv_mass
  std::vector<LawCoefficients<double>> coefficients;

  Contacts(std::size_t n_contacts, ContactLaw law, unsigned seed) : n(n_contacts) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const std::size_t n_particles = 2 * n + 1;
    for (std::size_t k = 0; k < n_particles; ++k) {
      radius.push_back(0.0025 * (1.0 + 0.3 * u(rng)));
      // Some fixed, never particle i (odd indices): no pair of two fixed ones.
      inv_mass.push_back(k % 2 == 0 && k % 7 == 0 ? 0.0 : 1.0 / (1.6e-4 * (1.0 + 0.3 * u(rng))));
      species.push_back(k % 3 == 0 ? 1 : 0);
      for (int a = 0; a < Dim; ++a) v.push_back(u(rng));
      for (int a = 0; a < NW; ++a) w.push_back(200.0 * u(rng));
    }
    const std::size_t padded = (n + max_lanes - 1) / max_lanes * max_lanes;
    for (std::size_t k = 0; k < padded; ++k) {
      const std::size_t c = std::min(k, n - 1);  // padding lanes repeat the last contact
      i.push_back(static_cast<int>(2 * c + 1));
      j.push_back(static_cast<int>(2 * c + 2 - (c % 5 == 0 ? 2 * c + 2 : 0)));  // particle 0 is shared
      entry.push_back(c);
    }
    for (std::size_t c = 0; c < n; ++c) {
      const double rsum = radius[i[c]] + radius[j[c]];
      double len = 0.0;
      double d[Dim];
      for (int a = 0; a < Dim; ++a) {
        d[a] = u(rng);
        len += d[a] * d[a];
      }
      len = std::sqrt(len);
      // Overlaps up to 2 % of the sum of the radii, some tiny.
      const double r = rsum * (1.0 - (c % 11 == 0 ? 1e-9 : 0.02 * (0.5 + 0.5 * u(rng))));
      for (int a = 0; a < Dim; ++a) dx[a].push_back(d[a] / len * r);
      // Springs: zero (new contacts), small, large (sliding), some along the normal.
      for (int a = 0; a < Dim; ++a) {
        const double s = c % 4 == 0 ? 0.0 : (c % 4 == 1 ? 1e-7 : 2e-5) * u(rng);
        springs.push_back(c % 13 == 0 ? 1e-6 * d[a] / len : s);
      }
    }
    for (int a = 0; a < Dim; ++a) {
      dx[a].resize(padded, dx[a][n - 1]);
      force[a].assign(padded, 0.0);
    }
    for (int a = 0; a < NW; ++a) lever_i[a].assign(padded, 0.0), lever_j[a].assign(padded, 0.0), rolling[a].assign(padded, 0.0);
    overlap.assign(padded, 0.0);
    d_min.assign(padded, 0.0);
    const Material m;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        PairProperties p;
        p.restitution = a == b ? 0.5 : 0.2;
        p.friction = a == b ? 0.5 : (a + b == 1 ? 0.0 : 1.0);  // mu = 0 on the mixed pairs
        p.tangential_damping = 0.3;
        p.rolling_friction = a == b ? 0.1 : 0.4;
        p.stiffness = 6e4;
        coefficients.push_back(make_coefficients(law, m, m, p));
      }
  }

  LawPassArgs<Dim> args() {
    LawPassArgs<Dim> a;
    a.n = n;
    a.i = i.data(), a.j = j.data(), a.entry = entry.data();
    for (int d = 0; d < Dim; ++d) a.dx[d] = dx[d].data(), a.force[d] = force[d].data();
    for (int d = 0; d < NW; ++d)
      a.lever_i[d] = lever_i[d].data(), a.lever_j[d] = lever_j[d].data(), a.rolling[d] = rolling[d].data();
    a.d_min = d_min.data();
    using Args = LawPassArgs<Dim>;
    const std::size_t n_particles = radius.size();
    motion.assign(n_particles * Args::motion_stride, 0.0);
    for (std::size_t k = 0; k < n_particles; ++k) {
      double* const r = &motion[k * Args::motion_stride];
      for (int d = 0; d < Dim; ++d) r[Args::slot_v + d] = v[k * Dim + d];
      for (int d = 0; d < NW; ++d) r[Args::slot_w + d] = w[k * NW + d];
      r[Args::slot_radius] = radius[k];
      r[Args::slot_inv_mass] = inv_mass[k];
    }
    a.motion = motion.data();
    a.species = species.data();
    a.coefficients = &coefficients.data()->k_n;
    a.n_species = 2;
    a.dt = 1e-5;
    a.springs = springs.data();
    a.overlap = overlap.data();
    return a;
  }
};

/// Largest difference of two arrays of the contacts, relative to the largest magnitude of the first.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b, std::size_t n) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    diff = std::max(diff, std::abs(a[k] - b[k]));
    scale = std::max(scale, std::abs(a[k]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

DEM_TYPED_SUITE(LawPassTest);

template <int Dim>
void compare(SimdIsa isa, double tolerance) {
  for (ContactLaw law : {ContactLaw::hertz_mindlin, ContactLaw::linear})
    for (int features = 0; features < n_feature_sets; ++features) {
      const std::string what = std::string(contact_law_name(law)) + ", features " + std::to_string(features) +
                               ", " + simd_isa_name(isa);
      Contacts<Dim> ref(3001, law, 7), vec(3001, law, 7);
      law_pass_scalar<Dim>(law, features)(ref.args());
      const dem::LawPass<Dim> pass = law_pass<Dim>(isa, law, features);
      ASSERT_NE(pass, nullptr);
      pass(vec.args());
      const std::size_t n = ref.n;
      double worst = 0.0;
      std::string where;
      // Springs with tangential damping: while sliding, the spring is the
      // capped force less the viscous one over k_t, ill-conditioned where the
      // two nearly cancel; its round-off is then that much larger.
      auto check = [&](const std::vector<double>& x, const std::vector<double>& y, std::size_t m, const char* name) {
        const double scale = std::string(name) == "springs" && (features & tangential_damping) ? 1e-3 : 1.0;
        const double d = scale * relative_difference(x, y, m);
        if (d > worst) worst = d, where = name;
      };
      for (int a = 0; a < Dim; ++a) check(ref.force[a], vec.force[a], n, "force");
      for (int a = 0; a < Contacts<Dim>::NW; ++a) {
        check(ref.lever_i[a], vec.lever_i[a], n, "r_i n x F");
        check(ref.lever_j[a], vec.lever_j[a], n, "r_j n x F");
        check(ref.rolling[a], vec.rolling[a], n, "rolling torque");
      }
      check(ref.springs, vec.springs, n * Dim, "springs");
      check(ref.overlap, vec.overlap, n, "overlap");
      check(ref.d_min, vec.d_min, n, "d_min");
      if (tolerance == 0.0) EXPECT_EQ(worst, 0.0) << what << ": " << where;
      else EXPECT_LT(worst, tolerance) << what << ": " << where;
      // Something happened: forces, sliding springs, rolling torques where asked.
      double f_max = 0.0, roll_max = 0.0;
      for (std::size_t k = 0; k < n; ++k) f_max = std::max(f_max, std::abs(ref.force[0][k]));
      for (std::size_t k = 0; k < n; ++k) roll_max = std::max(roll_max, std::abs(ref.rolling[0][k]));
      EXPECT_GT(f_max, 0.0) << what;
      EXPECT_EQ(roll_max > 0.0, (features & rolling_resistance) != 0) << what;
    }
}

TYPED_TEST(LawPassTest, Sse2IsBitwiseTheScalarPass) {
  constexpr int Dim = TypeParam::value;
  if (law_pass_sse2<Dim>(ContactLaw::hertz_mindlin, 0) == nullptr) GTEST_SKIP() << "no SSE2 kernel in this build";
  compare<Dim>(SimdIsa::sse2, 0.0);
}

TYPED_TEST(LawPassTest, Avx2IsTheScalarPassToRoundOff) {
  constexpr int Dim = TypeParam::value;
  if (law_pass_avx2<Dim>(ContactLaw::hertz_mindlin, 0) == nullptr || !__builtin_cpu_supports("avx2") ||
      !__builtin_cpu_supports("fma"))
    GTEST_SKIP() << "no AVX2+FMA kernel in this build or on this machine";
  compare<Dim>(SimdIsa::avx2_fma, 1e-9);
}

TYPED_TEST(LawPassTest, Avx512IsTheScalarPassToRoundOff) {
  constexpr int Dim = TypeParam::value;
  if (law_pass_avx512<Dim>(ContactLaw::hertz_mindlin, 0) == nullptr || !__builtin_cpu_supports("avx512f") ||
      !__builtin_cpu_supports("avx512cd") || !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512bw") ||
      !__builtin_cpu_supports("avx512vl"))
    GTEST_SKIP() << "no AVX-512 kernel in this build or on this machine";
  compare<Dim>(SimdIsa::avx512, 1e-9);
}

TYPED_TEST(LawPassTest, LanesAreEachKernelsBatch) {
  EXPECT_EQ(simd_lanes(SimdIsa::scalar), 1u);
  EXPECT_EQ(simd_lanes(SimdIsa::sse2), 2u);
  EXPECT_EQ(simd_lanes(SimdIsa::avx2_fma), 4u);
  EXPECT_EQ(simd_lanes(SimdIsa::avx512), 8u);
  for (SimdIsa isa : {SimdIsa::scalar, SimdIsa::sse2, SimdIsa::avx2_fma, SimdIsa::avx512})
    EXPECT_EQ(max_lanes % simd_lanes(isa), 0u) << simd_isa_name(isa);
}

TYPED_TEST(LawPassTest, PassIsTheLawOfOneContact) {
  constexpr int Dim = TypeParam::value;
  constexpr int NW = Contacts<Dim>::NW;
  for (ContactLaw law : {ContactLaw::hertz_mindlin, ContactLaw::linear}) {
    Contacts<Dim> c(257, law, 3);
    const std::vector<double> springs_before = c.springs;
    law_pass_scalar<Dim>(law, 3)(c.args());  // the vector passes are the scalar one (above)
    with_law(law, 3, [&]<class Law, int Features>() {
      for (std::size_t k = 0; k < c.n; ++k) {
        const int i = c.i[k], j = c.j[k];
        LaneVec<double, Dim> dx, n, v_rel, xi;
        for (int a = 0; a < Dim; ++a) dx[a] = c.dx[a][k];
        const double r = std::sqrt(dot(dx, dx));
        for (int a = 0; a < Dim; ++a) n[a] = dx[a] / r;
        LaneOmega<double, Dim> w_sum, w_rel;
        for (int a = 0; a < NW; ++a) {
          w_sum[a] = c.radius[i] * c.w[i * NW + a] + c.radius[j] * c.w[j * NW + a];
          w_rel[a] = c.w[i * NW + a] - c.w[j * NW + a];
        }
        const LaneVec<double, Dim> wxn = cross_wr<double, Dim>(w_sum, n);
        for (int a = 0; a < Dim; ++a) {
          v_rel[a] = c.v[i * Dim + a] - c.v[j * Dim + a] - wxn[a];
          xi[a] = springs_before[k * Dim + a];
        }
        const double r_eff = c.radius[i] * c.radius[j] / (c.radius[i] + c.radius[j]);
        const double m_eff = 1.0 / (c.inv_mass[i] + c.inv_mass[j]);
        const auto& coeff = c.coefficients[c.species[i] * 2 + c.species[j]];
        const ContactForce<double, Dim> f = contact_force<Law, Features>(
            coeff, c.radius[i] + c.radius[j] - r, n, v_rel, w_rel, r_eff, m_eff, 1e-5, xi);
        for (int a = 0; a < Dim; ++a) {
          EXPECT_NEAR(c.force[a][k], f.force[a], 1e-9 * (1.0 + std::abs(f.force[a]))) << k;
          EXPECT_NEAR(c.springs[k * Dim + a], xi[a], 1e-15 + 1e-9 * std::abs(xi[a])) << k;
        }
        for (int a = 0; a < NW; ++a) EXPECT_NEAR(c.rolling[a][k], f.rolling[a], 1e-12 + 1e-9 * std::abs(f.rolling[a]));
        // The levers r n x F of the force on i and on j, and the smaller diameter.
        const LaneOmega<double, Dim> nxf = cross_rf<double, Dim>(n, f.force);
        for (int a = 0; a < NW; ++a) {
          const double scale = 1e-12 + 1e-9 * c.radius[i] * std::sqrt(dot(f.force, f.force));
          EXPECT_NEAR(c.lever_i[a][k], c.radius[i] * nxf[a], scale) << k;
          EXPECT_NEAR(c.lever_j[a][k], c.radius[j] * nxf[a], scale) << k;
        }
        EXPECT_EQ(c.d_min[k], 2.0 * std::min(c.radius[i], c.radius[j])) << k;
      }
    });
  }
}

/// A stored spring with a part along the new normal is turned into the
/// tangent plane keeping its length (closed form: the projection, rescaled
/// to |xi|), for turns below the series' range (q < 1e-5), inside it and far
/// beyond (the exact rescaling); no slip, no relative motion, so the spring
/// is only turned.
TYPED_TEST(LawPassTest, TurnedSpringKeepsItsLengthInTheTangentPlane) {
  constexpr int Dim = TypeParam::value;
  const Material m;
  PairProperties pp;
  pp.friction = 1e6;  // no Coulomb cap
  for (ContactLaw law : {ContactLaw::hertz_mindlin, ContactLaw::linear}) {
    const LawCoefficients<double> c = make_coefficients(law, m, m, pp);
    with_law(law, 0, [&]<class Law, int Features>() {
      for (double q : {0.0, 1e-9, 3e-6, 2e-5, 1e-3, 0.3, 0.9}) {
        LaneVec<double, Dim> n{}, v{}, xi{};
        LaneOmega<double, Dim> w{};
        n[Dim - 1] = 1.0;  // the normal; the spring leans into it by asin(sqrt(q))
        const double len = 1e-6;
        xi[0] = len * std::sqrt(1.0 - q);
        xi[Dim - 1] = len * std::sqrt(q);
        const ContactForce<double, Dim> f =
            contact_force<Law, Features>(c, 1e-5, n, v, w, 0.0025, 1e-4, 1e-5, xi);
        (void)f;
        EXPECT_NEAR(xi[0], len, 1e-12 * len) << contact_law_name(law) << ", q " << q;
        for (int a = 1; a < Dim; ++a) EXPECT_EQ(xi[a], 0.0) << contact_law_name(law) << ", q " << q;
      }
    });
  }
}

}  // namespace
}  // namespace dem
