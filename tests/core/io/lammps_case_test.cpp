/** @file
 * @brief The contact law as the LAMMPS deck writes it: LAMMPS's `damping
 *  tsuji` given the mapped e' exerts this engine's damping force (LAMMPS's
 *  formula, from its pair_granular documentation, against
 *  HertzMindlin); unreachable e refused; e = 1 undamped. The impact on
 *  LAMMPS itself: tests/python/test_cli_lammps.py.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/common/errors.hpp"
#include "core/engine/laws/hertz_mindlin.hpp"
#include "core/io/lammps_case.hpp"

namespace {

using namespace dem;

/// LAMMPS: eta_n = alpha(e) sqrt(m* k_n), k_n = 4/3 E* a for hertz/material,
/// alpha the fit of Tsuji et al. (1992).
double lammps_eta(double e_arg, double e_star, double a, double m_eff) {
  const double alpha = 1.2728 - 4.2783 * e_arg + 11.087 * std::pow(e_arg, 2) - 22.348 * std::pow(e_arg, 3) +
                       27.467 * std::pow(e_arg, 4) - 18.022 * std::pow(e_arg, 5) + 4.8218 * std::pow(e_arg, 6);
  return alpha * std::sqrt(m_eff * 4.0 / 3.0 * e_star * a);
}

TEST(LammpsCase, TsujiArgumentGivesThisEnginesDamping) {
  const Material m;
  for (double e : {0.12, 0.2, 0.5, 0.7, 0.9, 0.99}) {
    PairProperties p;
    p.restitution = e;
    const LawCoefficients<double> c = HertzMindlin::make(m, m, p);
    const double r_eff = 0.00125, delta = 1e-5, m_eff = 1.6e-4;
    const double a = std::sqrt(r_eff * delta);
    const double ours = HertzMindlin::normal(c, delta, 0.0, r_eff, m_eff).damping;
    const double e_arg = lammps_tsuji_restitution(e);
    EXPECT_LT(e_arg, e) << e;  // LAMMPS's fit damps less than this engine at the same argument
    EXPECT_NEAR(lammps_eta(e_arg, HertzMindlin::effective_youngs(m, m), a, m_eff), ours, 1e-9 * ours) << "e " << e;
  }
}

TEST(LammpsCase, UnreachableRestitutionIsRefused) {
  EXPECT_THROW(lammps_tsuji_restitution(0.1), InputError);
  EXPECT_NO_THROW(lammps_tsuji_restitution(0.115));
}

TEST(LammpsCase, DeckWritesTheMappedLaw) {
  const auto dir = std::filesystem::temp_directory_path() / ("lammps_case_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  LammpsDeck deck;
  deck.data_file = "case.data";
  deck.flow_flow = {0.5, 0.5};
  deck.flow_base = {1.0, 0.3};
  deck.wall_y = -0.001;
  deck.steps = 10;
  write_lammps_deck(deck, (dir / "in.chute").string());
  std::ifstream in(dir / "in.chute");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::ostringstream e_arg;
  e_arg.precision(17);
  e_arg << lammps_tsuji_restitution(0.5);
  EXPECT_NE(s.find("pair_coeff      1 1 hertz/material 5000000000 " + e_arg.str() +
                   " 0.34999999999999998 tangential mindlin NULL 0.0 0.5 damping tsuji"),
            std::string::npos)
      << s;
  // e = 1: no damping at all, on the base pair and the wall alike.
  EXPECT_NE(s.find("pair_coeff      1 2 hertz/material 5000000000 0 0.34999999999999998 tangential mindlin NULL "
                   "0.0 0.29999999999999999 damping velocity"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("wall/gran granular hertz/material 5000000000 0 "), std::string::npos) << s;
  deck.damping = LammpsDamping::coeff_restitution;
  deck.flow_base = {0.7, 0.3};
  write_lammps_deck(deck, (dir / "in.chute").string());
  std::ifstream in2(dir / "in.chute");
  std::stringstream text2;
  text2 << in2.rdbuf();
  EXPECT_NE(text2.str().find("hertz/material 5000000000 0.5 0.34999999999999998 tangential mindlin NULL 0.0 0.5 "
                             "damping coeff_restitution"),
            std::string::npos)
      << text2.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
