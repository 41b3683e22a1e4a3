/** @file
 * @brief The base generators of Table I against their closed forms, the
 *  random ones against their targets (eta, H_b) and for overlaps, and bad
 *  requests refused.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "core/bases/base_checks.hpp"
#include "core/bases/generate.hpp"
#include "core/common/errors.hpp"
#include "core/engine/threads.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/base_vtk.hpp"
#include "core/roughness/bounds.hpp"
#include "core/roughness/slip_class.hpp"
#include "tests/dims.hpp"

namespace dem {
namespace {


constexpr double d = 0.005;
const double dense_eta = std::numbers::pi / (3.0 * std::numbers::sqrt3);

SlipThresholds thresholds() { return load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"); }

template <int Dim>
GeneratedBase<Dim> make(BaseRequest r) {
  r.d = d;
  return generate_base<Dim>(r);
}

/** A poured base of one layer in a box of 6 d x 4 d: seconds to pour. */
BaseRequest small_pour() {
  BaseRequest r;
  r.type = BaseType::poured;
  r.box_x = 6 * d;
  r.box_z = 4 * d;
  r.hb = 1.0;
  return r;
}

/** Smallest centre distance over d, periodic images included (lateral axes). */
template <int Dim>
double nearest_distance(const Base<Dim>& base) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < base.n_particles(); ++i)
    for (std::size_t j = i + 1; j < base.n_particles(); ++j) {
      auto dx = (base.particles[j].centre - base.particles[i].centre).eval();
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
        const int a = DimTraits<Dim>::lateral_axes[k];
        dx[a] = base.box.minimum_image(dx[a], k);
      }
      best = std::min(best, dx.norm());
    }
  return best / d;
}

DEM_TYPED_SUITE(BaseGenerators);

TYPED_TEST(BaseGenerators, DenseRegularLayerHasItsClosedForms) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r;
  r.type = Dim == 3 ? BaseType::hex : BaseType::line;
  for (auto o : {HexOrientation::streamwise, HexOrientation::spanwise}) {
    r.orientation = o;
    const auto g = make<Dim>(r);
    EXPECT_NEAR(nearest_distance(g.base), 1.0, 1e-12);
    EXPECT_NEAR(g.base.top_height(), 0.0, 1e-15);
    EXPECT_NEAR(g.base.thickness(), d, 1e-15);
    const auto report = measure_base(g, thresholds());
    ASSERT_EQ(report.layers.size(), 2u);
    // 3D: eta = pi / (3 sqrt 3), R_a = 0.5774 (1/sqrt 3); 2D: a touching
    // line, eta = pi/4, R_a = 1/(1 + Phi) = 0.5 (Fig. 9's dense-on-flat curve).
    EXPECT_NEAR(report.layers[1].eta, Dim == 3 ? dense_eta : std::numbers::pi / 4.0, 1e-12);
    EXPECT_NEAR(report.ra, Dim == 3 ? 1.0 / std::numbers::sqrt3 : 0.5, 1e-4);
    EXPECT_NEAR(report.ra, roughness_bounds<Dim>(1.0, Convention::geometric).dense_on_flat, 1e-9);
    if (Dim == 2) break;
  }
}

TYPED_TEST(BaseGenerators, OptimalLayerHasTheCriticalDensityAndTwoLayersTheirThickness) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r;
  r.type = BaseType::optimal;
  for (double phi : {0.5, 1.0, 2.0}) {
    r.phi = phi;
    r.layers = 1;
    const auto one = make<Dim>(r);
    const auto report = measure_base(one, thresholds());
    EXPECT_NEAR(report.layers[1].eta, optimal_density<Dim>(phi, Convention::geometric), 1e-9) << phi;
    EXPECT_NEAR(report.layers[1].ra_std, 0.0, 1e-6) << "every void is critical";
  }
  r.phi = 1.0;
  r.layers = 2;
  const auto two = make<Dim>(r);
  // Fig. 10b/10d: 1.82 d (3D, pockets of a dense layer), 1.87 d (2D).
  EXPECT_NEAR(two.base.thickness() / d, optimal_two_layer_thickness<Dim>(1.0), 1e-9);
  EXPECT_NEAR(two.base.thickness() / d, Dim == 3 ? 1.0 + std::sqrt(2.0 / 3.0) : 1.0 + std::sqrt(3.0) / 2.0,
              1e-9);
  EXPECT_GE(nearest_distance(two.base), 1.0 - 1e-12);
  const auto report = measure_base(two, thresholds());
  ASSERT_EQ(report.layers.size(), 3u);
  EXPECT_NEAR(report.layers[2].eta, optimal_density<Dim>(1.0, Convention::geometric), 1e-9);
}

TYPED_TEST(BaseGenerators, PouredBaseReportsItsProgressAndIsTheSameWithout) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r = small_pour();
  std::vector<std::string> lines;
  r.progress = [&](const std::string& line) { lines.push_back(line); };
  const auto with = make<Dim>(r);
  ASSERT_GE(lines.size(), 2u);  // one line per settling check (every 100 steps)
  EXPECT_NE(lines.front().find("pouring the base"), std::string::npos) << lines.front();
  EXPECT_NE(lines.back().find("kinetic energy"), std::string::npos) << lines.back();
  r.progress = {};
  const auto without = make<Dim>(r);
  ASSERT_EQ(with.base.n_particles(), without.base.n_particles());
  for (std::size_t k = 0; k < with.base.n_particles(); ++k)
    EXPECT_EQ(with.base.particles[k].centre, without.base.particles[k].centre);
}

// A pouring is chaotic: on another thread count (another order of the force
// sums) it gives another realisation. So it runs on one thread whatever the
// caller set (seen from inside through the progress callback, called at each
// settling check), and the caller's setting is given back afterwards.
TYPED_TEST(BaseGenerators, PouredBaseIsPouredOnOneThreadWhateverTheCallerSet) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r = small_pour();
  std::vector<int> inside;
  r.progress = [&](const std::string&) { inside.push_back(omp_get_max_threads()); };
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  const auto three = make<Dim>(r);
  EXPECT_EQ(omp_get_max_threads(), 3) << "the caller's thread count is given back";
  omp_set_num_threads(before);
  ASSERT_FALSE(inside.empty());
  for (int n : inside) EXPECT_EQ(n, 1) << "threads during the pour";
  r.progress = {};
  const auto one = make<Dim>(r);
  ASSERT_EQ(three.base.n_particles(), one.base.n_particles());
  for (std::size_t k = 0; k < one.base.n_particles(); ++k)
    EXPECT_EQ(three.base.particles[k].centre, one.base.particles[k].centre);
}

TYPED_TEST(BaseGenerators, PouredBaseIsTrimmedBelowTheTopWithoutOverlaps) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r;
  r.type = BaseType::poured;
  r.box_x = 8 * d;
  r.box_z = 5 * d;
  for (double hb : {1.0, 1.8}) {
    r.hb = hb;
    const auto g = make<Dim>(r);
    ASSERT_GT(g.base.n_particles(), 0u);
    EXPECT_LE(g.base.top_height(), 1e-15);
    EXPECT_LE(g.base.thickness(), hb * d * (1.0 + 1e-9));
    EXPECT_GE(g.base.thickness(), (hb - 0.5) * d) << "poured to H_b = " << hb;
    const OverlapReport o = find_overlaps(g.base, d);
    EXPECT_LT(o.max_overlap, 1e-3) << "largest overlap, in d";
  }
  r.hb = 1.8;
  r.seed = 1;
  const auto a = make<Dim>(r);
  r.seed = 2;
  const auto b = make<Dim>(r);
  EXPECT_NE(a.base.particles.front().centre, b.base.particles.front().centre) << "seeds give realisations";
}

/// The pour's options: the centre rule keeps every particle the top rule
/// keeps and more of the same pour, up to d/2 higher; a frictionless pour
/// packs denser than the paper's (mu = 0.5).
TYPED_TEST(BaseGenerators, PourOptionsTrimAndContacts) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r;
  r.type = BaseType::poured;
  r.box_x = 10 * d;
  r.box_z = 6 * d;
  r.hb = 1.8;
  const auto top = make<Dim>(r);
  r.pour.trim = Trim::centre;
  const auto centre = make<Dim>(r);
  EXPECT_GT(centre.base.n_particles(), top.base.n_particles());
  // Both are shifted to their top at y = 0: matched by the lateral coordinates.
  std::size_t found = 0;
  for (const auto& p : top.base.particles)
    for (const auto& q : centre.base.particles) {
      bool same = true;
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
        same = same && p.centre[DimTraits<Dim>::lateral_axes[k]] == q.centre[DimTraits<Dim>::lateral_axes[k]];
      found += same ? 1 : 0;
    }
  EXPECT_EQ(found, top.base.n_particles()) << "the same pour, trimmed less";
  EXPECT_GT(centre.base.thickness(), top.base.thickness());
  EXPECT_LE(centre.base.thickness(), (r.hb + 0.5) * d * (1.0 + 1e-9));
  EXPECT_NE(centre.method.find("centres above y = 0 removed"), std::string::npos) << centre.method;
  r.pour.trim = Trim::top;
  r.pour.mu = 0.0;
  const auto frictionless = make<Dim>(r);
  if (Dim == 3) {  // a random loose against a random close packing; a 2D strip of ten discs is too few to tell
    EXPECT_GT(frictionless.base.n_particles(), top.base.n_particles()) << "a frictionless pour packs denser";
  }
  EXPECT_NE(frictionless.method.find("mu = 0"), std::string::npos) << frictionless.method;
  r.pour.mu = -0.1;
  EXPECT_THROW(make<Dim>(r), InputError);
  r.pour.mu = 0.5;
  r.pour.e = 1.5;
  EXPECT_THROW(make<Dim>(r), InputError);
}

TYPED_TEST(BaseGenerators, FlatBaseIsTheWallOnlyAndReadsBack) {
  constexpr int Dim = TypeParam::value;
  BaseRequest r;
  r.type = BaseType::flat;
  const auto g = make<Dim>(r);
  EXPECT_EQ(g.base.n_particles(), 0u);
  const auto report = measure_base(g, thresholds());
  EXPECT_EQ(report.ra, 0.0);
  EXPECT_EQ(report.slip_class, SlipClass::slip);
  const std::string path = ::testing::TempDir() + "/flat_" + std::to_string(Dim) + ".csv";
  write_base_csv(g.base, path);
  const auto file = read_base_csv<Dim>(path);
  EXPECT_EQ(file.base.n_particles(), 0u);
  ASSERT_TRUE(file.base.wall.has_value());
  EXPECT_EQ(*file.base.wall, 0.0);
}

TYPED_TEST(BaseGenerators, BadRequestsAreRefused) {
  constexpr int Dim = TypeParam::value;
  auto refused = [](BaseRequest r) {
    r.d = d;
    EXPECT_THROW(generate_base<Dim>(r), InputError);
  };
  BaseRequest r;
  r.type = BaseType::poured;
  r.hb = 0.9;  // H_b < d
  refused(r);
  r = {};
  r.type = BaseType::flat;
  r.box_x = 0.5 * d;  // a box smaller than a particle
  refused(r);
  r = {};
  r.phi = -1.0;
  refused(r);
  r = {};
  r.type = Dim == 3 ? BaseType::line : BaseType::hex;  // a type of the other dimension
  refused(r);
  EXPECT_THROW(parse_base_type<Dim>("pyramid"), InputError);
  if constexpr (Dim == 3) {
    r = {};
    r.type = BaseType::layer;
    r.eta = -0.1;
    refused(r);
    r.eta = 0.61;  // above close packing
    refused(r);
  }
  r = {};
  r.type = BaseType::staggered;
  r.delta = 1.9;  // beyond close packing (Eq. 16 in 2D, its 3D form: 1.8165)
  refused(r);
  if constexpr (Dim == 3) {
    r.delta = 1.82;
    refused(r);
  }
  r.type = BaseType::arcs;
  r.delta = 1.5;
  refused(r);
}

TEST(BaseGenerators3D, RandomLayersReachEveryEtaOfSet7WithoutOverlap) {
  BaseRequest r;
  r.type = BaseType::layer;
  for (double eta : {0.2, 0.3, 0.35, 0.4, 0.5, 0.6}) {
    r.eta = eta;
    const auto g = make<3>(r);
    const auto report = measure_base(g, thresholds());
    ASSERT_EQ(report.layers.size(), 2u);
    EXPECT_NEAR(report.layers[1].eta / eta, 1.0, 0.01) << "eta " << eta;
    EXPECT_GE(nearest_distance(g.base), 1.0 - 1e-12) << "eta " << eta;
    ASSERT_TRUE(g.psi6.has_value());
    // Hard discs are liquid below c = 1.5 eta ~ 0.70: the layer is disordered.
    if (eta <= 0.4) {
      EXPECT_LT(*g.psi6, 0.3) << "eta " << eta;
    }
    if (eta >= 0.6) {
      EXPECT_GT(*g.psi6, 0.7) << "eta " << eta;
    }
  }
}

TEST(BaseGenerators3D, ARandomLayersMonteCarloReportsEachSweep) {
  BaseRequest r;
  r.type = BaseType::layer;
  r.mc_sweeps = 25;
  std::vector<std::string> lines;
  r.progress = [&](const std::string& line) { lines.push_back(line); };
  const auto g = make<3>(r);
  ASSERT_EQ(lines.size(), 25u);
  const std::string n = std::to_string(g.base.n_particles());
  EXPECT_NE(lines.front().find("layer of " + n + " discs: Monte Carlo sweep 1 of 25, acceptance"), std::string::npos)
      << lines.front();
  EXPECT_NE(lines.back().find("sweep 25 of 25"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("ETA 0 s"), std::string::npos) << lines.back();
}

TEST(BaseGenerators3D, TwoLayersPutTheUpperOneInPockets) {
  BaseRequest r;
  r.type = BaseType::two_layer;
  for (double eta : {0.2, 0.3}) {
    r.eta = eta;
    const auto g = make<3>(r);
    const auto report = measure_base(g, thresholds());
    ASSERT_EQ(report.layers.size(), 3u);
    EXPECT_NEAR(report.layers[1].eta, dense_eta, 1e-12);
    EXPECT_NEAR(report.layers[2].eta / eta, 1.0, 0.01);
    EXPECT_GE(nearest_distance(g.base), 1.0 - 1e-12);
    // In a pocket: 1 + sqrt(2/3) d thick, each upper sphere touching three.
    EXPECT_NEAR(g.base.thickness() / d, 1.0 + std::sqrt(2.0 / 3.0), 1e-9);
  }
}

TEST(BaseGenerators3D, GeneratedBaseReadsBackFromVtk) {
  BaseRequest r;
  r.type = BaseType::two_layer;
  r.eta = 0.2;
  const auto g = make<3>(r);
  const auto report = measure_base(g, thresholds(), true);
  const std::string path = ::testing::TempDir() + "/two_layer.vtp";
  write_base_vtp(g.base, report, path);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(g.base.n_particles()));
  auto* layer = data->GetPointData()->GetArray("layer");
  ASSERT_NE(layer, nullptr);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    EXPECT_DOUBLE_EQ(x[1], g.base.particles[i].centre[1]);
    EXPECT_EQ(layer->GetTuple1(i), report.particle_layer[i] + 2);
  }
}

TEST(BaseGenerators2D, LineStaggeredAndArcsHaveTheirSpacings) {
  BaseRequest r;
  r.type = BaseType::line;
  for (double eps : {0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0}) {
    r.eps = eps;
    const auto g = make<2>(r);
    EXPECT_NEAR(nearest_distance(g.base), 1.0 + eps, 1e-12);
    EXPECT_NEAR(g.base.box.length[0] / ((1.0 + eps) * d), static_cast<double>(g.base.n_particles()), 1e-9);
  }
  r.type = BaseType::staggered;
  r.delta = 1.2;
  const auto s = make<2>(r);
  EXPECT_NEAR(s.base.thickness() / d, 1.2, 1e-12);
  // Eq. 16: L_ij = 2 d sqrt(delta (2 - delta)) = 1.9596 d along each row.
  EXPECT_NEAR(s.base.box.length[0] / (s.base.n_particles() / 2) / d, 2.0 * std::sqrt(1.2 * 0.8), 1e-12);
  r.type = BaseType::arcs;
  r.delta = 0.5;
  r.eps = 0.4;
  const auto a = make<2>(r);
  EXPECT_NEAR(a.base.thickness() / d, 0.5, 1e-12) << "arcs stand delta*d above the plane";
  ASSERT_TRUE(a.base.critical.has_value());
  EXPECT_EQ(a.base.critical->kind, CriticalModel::Kind::arcs);
}

}  // namespace
}  // namespace dem
