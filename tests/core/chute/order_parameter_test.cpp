/** @file
 * @brief The local order parameters of the flow (core/chute/order_parameter):
 *  Steinhardt's q6 of the cubic lattices and of a rotated cluster in 3D,
 *  |psi_6| of the triangular and square lattices in 2D, the species and
 *  fixed particles left out.
 */
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/chute/order_parameter.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;

/// A fully periodic box of `cells`^3 cubic unit cells of side `a`, a particle
/// of diameter 0.5 a at each of `basis` (fractions of a) in every cell.
Simulation<3> cubic_lattice(const std::vector<Eigen::Vector3d>& basis, int cells, double a) {
  SimulationBox<3> box;
  box.length = Eigen::Vector3d::Constant(cells * a);
  box.periodic.fill(true);
  Simulation<3> sim(box, testing::one_species(0.5, 0.5), testing::config_with_dt(1e-6));
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Eigen::Vector3d& b : basis)
          sim.add_particle(a * (Eigen::Vector3d(i, j, k) + b), Eigen::Vector3d::Zero(), 0.5 * a, 0);
  return sim;
}

// Steinhardt, Nelson and Ronchetti (1983), Table I: q6 of the first shell of
// simple cubic (6 neighbours) 0.35355, bcc (8) 0.62854, fcc (12) 0.57452.
TEST(OrderParameter, Q6OfTheCubicLatticesIsSteinhardts) {
  const double a = 2.0 * dp;
  struct Lattice {
    const char* name;
    std::vector<Eigen::Vector3d> basis;
    double cutoff;  // in a: between the first and the second shell
    double q6;
  };
  const std::vector<Lattice> lattices = {
      {"sc", {{0, 0, 0}}, 1.2, 0.35355},
      {"bcc", {{0, 0, 0}, {0.5, 0.5, 0.5}}, 0.93, 0.62854},
      {"fcc", {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}, 0.85, 0.57452}};
  for (const Lattice& l : lattices) {
    const Simulation<3> sim = cubic_lattice(l.basis, 4, a);
    const std::vector<double> q6 = local_order(sim, 0, l.cutoff * a);
    ASSERT_EQ(q6.size(), sim.particles().size());
    for (double q : q6) ASSERT_NEAR(q, l.q6, 5e-5) << l.name;
  }
}

// q6 is rotation invariant: an fcc cluster (a particle and its 12
// neighbours) turned by an arbitrary rotation, in an open box, gives the
// centre 0.57452 whatever the axes.
TEST(OrderParameter, Q6DoesNotDependOnTheAxes) {
  const double s = dp;  // neighbour distance
  std::vector<Eigen::Vector3d> shell;
  for (int u : {-1, 1})
    for (int v : {-1, 1}) {
      shell.emplace_back(u, v, 0);
      shell.emplace_back(u, 0, v);
      shell.emplace_back(0, u, v);
    }
  for (const double angle : {0.0, 0.3, 1.1, 2.5}) {
    const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(angle, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
    SimulationBox<3> box;  // open on every axis
    Simulation<3> sim(box, testing::one_species(0.5, 0.5), testing::config_with_dt(1e-6));
    sim.add_particle(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.5 * s, 0);
    for (const Eigen::Vector3d& r : shell)
      sim.add_particle(rot * (r * (s / std::sqrt(2.0))), Eigen::Vector3d::Zero(), 0.5 * s, 0);
    const std::vector<double> q6 = local_order(sim, 0, 1.2 * s);
    EXPECT_NEAR(q6[0], 0.57452, 5e-5) << "rotation by " << angle;
  }
}

// Only moving particles of the species count, as neighbours and as centres.
TEST(OrderParameter, OtherSpeciesAndFixedParticlesAreLeftOut) {
  const double a = 2.0 * dp;
  SimulationBox<3> box;
  box.length = Eigen::Vector3d::Constant(4 * a);
  box.periodic.fill(true);
  InteractionTable table(2, Material{}, PairProperties{});
  Simulation<3> sim(box, table, testing::config_with_dt(1e-6));
  // A simple cubic lattice of species 0, one site of species 1, one fixed.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        const int n = (i * 4 + j) * 4 + k;
        sim.add_particle(a * Eigen::Vector3d(i, j, k), Eigen::Vector3d::Zero(), 0.5 * a, n == 21 ? 1 : 0,
                         n == 42);
      }
  const std::vector<double> q6 = local_order(sim, 0, 1.2 * a);
  EXPECT_EQ(q6[21], 0.0);  // other species
  EXPECT_EQ(q6[42], 0.0);  // fixed
  // Particle 0 at the origin: its six neighbours are all of species 0 and
  // moving, hence the simple cubic value.
  EXPECT_NEAR(q6[0], 0.35355, 5e-5);
  // A neighbour of the missing site 21 = (1, 1, 1): (1, 1, 2) = 22 keeps five.
  EXPECT_GT(std::abs(q6[22] - 0.35355), 1e-3);
}

// 2D: |psi_6| is 1 on a triangular lattice (six neighbours at 60 deg) and
// 0 on a square one (e^{6i 90 deg} = -1: the four terms cancel).
TEST(OrderParameter, Psi6OfTheTriangularAndSquareLattices) {
  const double s = 2.0 * dp;
  {
    const int nx = 6, ny = 6;  // rows of the triangular lattice: the box is periodic over whole cells
    SimulationBox<2> box;
    box.length = Eigen::Vector2d(nx * s, ny * s * std::sqrt(3.0) / 2.0);
    box.periodic.fill(true);
    Simulation<2> sim(box, testing::one_species(0.5, 0.5), testing::config_with_dt(1e-6));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        sim.add_particle(Eigen::Vector2d((i + 0.5 * (j % 2)) * s, j * s * std::sqrt(3.0) / 2.0),
                         Eigen::Vector2d::Zero(), 0.5 * s, 0);
    for (double psi : local_order(sim, 0, 1.2 * s)) ASSERT_NEAR(psi, 1.0, 1e-12);
  }
  {
    SimulationBox<2> box;
    box.length = Eigen::Vector2d::Constant(6 * s);
    box.periodic.fill(true);
    Simulation<2> sim(box, testing::one_species(0.5, 0.5), testing::config_with_dt(1e-6));
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) sim.add_particle(Eigen::Vector2d(i * s, j * s), Eigen::Vector2d::Zero(), 0.5 * s, 0);
    for (double psi : local_order(sim, 0, 1.2 * s)) ASSERT_NEAR(psi, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace dem
