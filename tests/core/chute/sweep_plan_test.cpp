/** @file
 * @brief Sweep plans: the cases of a preset's parameter list, extra axes and
 *  seeds; the results table and figures from case summaries.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/chute/sweep_plan.hpp"
#include "core/common/errors.hpp"
#include "core/chute/sweep_results.hpp"

namespace dem {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SweepPlan, AxesMultiplyAndSeedsRepeat) {
  const auto def = read_sweep_definition(write_file("p1.cfg", "phi = 1\n#@ axis phi = 0.5 1 2\n#@ axis eps = 0 0.4\n"));
  ASSERT_EQ(def.axes.size(), 2u);
  const auto cases = plan_sweep(def, {}, {1, 2});
  ASSERT_EQ(cases.size(), 12u);
  EXPECT_EQ(cases.front().name, "phi-0.5_eps-0_seed1");
  EXPECT_EQ(cases[1].name, "phi-0.5_eps-0_seed2");
  const std::vector<std::string> args{"--phi", "0.5", "--eps", "0", "--seed", "1", "--base-seed", "1"};
  EXPECT_EQ(cases.front().args, args);
  EXPECT_EQ(cases.back().name, "phi-2_eps-0.4_seed2");
}

TEST(SweepPlan, ExtraAxisReplacesOrAdds) {
  const auto def = read_sweep_definition(write_file("p2.cfg", "#@ axis hb = 1.0 1.2 1.4 1.8\n"));
  const auto replaced = plan_sweep(def, {parse_sweep_axis("hb=1.8")}, {1});
  ASSERT_EQ(replaced.size(), 1u);
  EXPECT_EQ(replaced[0].name, "hb-1.8_seed1");
  const auto added = plan_sweep(def, {parse_sweep_axis("--mu-base=0.2,0.8")}, {1});
  EXPECT_EQ(added.size(), 8u);
  EXPECT_EQ(added[1].parameters[1], (std::pair<std::string, std::string>{"mu-base", "0.2"}));
}

/// A key given twice would drop the first --vary's values: refused, as a value repeated.
TEST(SweepPlan, RepeatedAxisOrValueIsRefused) {
  const auto def = read_sweep_definition(write_file("p2b.cfg", "#@ axis hb = 1.0 1.8\n"));
  EXPECT_THROW(plan_sweep(def, {parse_sweep_axis("phi=1"), parse_sweep_axis("phi=2")}, {1}), InputError);
  EXPECT_THROW(plan_sweep(def, {parse_sweep_axis("phi=1,2,1")}, {1}), InputError);
  EXPECT_EQ(plan_sweep(def, {parse_sweep_axis("phi=1,2")}, {1}).size(), 4u);
}

TEST(SweepPlan, ExplicitCasesNameThemselves) {
  const auto def = read_sweep_definition(
      write_file("p3.cfg", "#@ case = --base-type layer --eta 0.2\n#@ case = --base-type two-layer --eta 0.2\n"));
  const auto cases = plan_sweep(def, {}, {3});
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].name, "base-type-layer_eta-0.2_seed3");
  EXPECT_EQ(cases[1].name, "base-type-two-layer_eta-0.2_seed3");
  EXPECT_EQ(plan_sweep(read_sweep_definition(write_file("p4.cfg", "theta = 30\n")), {}, {1}).size(), 1u);
}

TEST(SweepPlan, BadDefinitionsAreRefusedWithTheirLine) {
  try {
    read_sweep_definition(write_file("bad.cfg", "phi = 1\n#@ axis hb =\n"));
    FAIL() << "an axis without values was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cfg:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_sweep_definition(write_file("bad2.cfg", "#@ sweep hb 1\n")), InputError);
  EXPECT_THROW(parse_sweep_axis("hb"), InputError);
  EXPECT_THROW(parse_sweep_axis("hb="), InputError);
  EXPECT_THROW(plan_sweep({}, {}, {}), InputError);
  EXPECT_THROW(read_sweep_definition(::testing::TempDir() + "/none.cfg"), IoError);
}

TEST(SweepResults, RowsFromSummariesIntoTheTable) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sweep_rows";
  fs::create_directories(dir / "a");
  std::ofstream(dir / "a" / "summary.json")
      << R"({"inputs": {"theta_deg": 25, "mu_base": 0.5, "e_base": 0.5}, "phi": 1, "Ra": 0.7,
            "Rp": 0.7, "predicted_class": "non-slip", "flow_state": "steady", "v_xb": 0.1,
            "v_xs": 2.0, "ratio": 0.05, "flow_height_dp": 16, "flow_rate": 0.4,
            "order_parameter": {"name": "psi6", "mean": 0.6}, "steady_time": 3, "run_time": 9})";
  SweepCase a{"a", {}, {{"eps", "0.4"}, {"seed", "1"}}};
  SweepCase b{"b", {}, {{"eps", "0.8"}, {"seed", "1"}}};
  const SweepRow ra = read_sweep_row((dir / "a").string(), a);
  const SweepRow rb = read_sweep_row((dir / "b").string(), b);
  EXPECT_TRUE(ra.finished);
  EXPECT_DOUBLE_EQ(ra.ratio, 0.05);
  EXPECT_DOUBLE_EQ(ra.theta, 25.0);
  EXPECT_FALSE(rb.finished);
  EXPECT_EQ(rb.error, "no summary.json");
  const std::string csv = (dir / "results.csv").string();
  write_sweep_results(csv, {ra, rb});
  std::ifstream in(csv);
  std::string header, line1, line2;
  std::getline(in, header), std::getline(in, line1), std::getline(in, line2);
  EXPECT_EQ(header.rfind("case,eps,seed,Phi,theta_deg,", 0), 0u) << header;
  EXPECT_NE(line1.find(",0.05,"), std::string::npos) << line1;
  EXPECT_NE(line2.find("no summary.json"), std::string::npos) << line2;
  EXPECT_TRUE(std::isnan(ra.last_state_ratio)) << "a steady flow has its measured ratio";
}

/// A summary that is cut, of the other dimension, or holds text where a
/// number belongs is no finished case (it was counted done, or its cell left empty).
TEST(SweepResults, DamagedOrForeignSummariesAreNotFinished) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sweep_damaged";
  const std::string whole = R"({"dim": 2, "inputs": {"theta_deg": 25}, "phi": 1, "Ra": 0.7, "flow_state": "steady", "ratio": 0.05})";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"cut", whole.substr(0, whole.size() / 2)},
      {"three_d", R"({"dim": 3, "inputs": {}, "flow_state": "steady", "ratio": 0.05})"},
      {"text", R"({"dim": 2, "inputs": {}, "flow_state": "steady", "Ra": "high"})"},
      {"foreign", R"({"name": "not ours"})"},
      {"whole", whole}};
  for (const auto& [name, text] : cases) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "summary.json") << text;
    const SweepRow r = read_sweep_row((dir / name).string(), SweepCase{name, {}, {}}, 2);
    EXPECT_EQ(r.finished, name == "whole") << name << ": " << r.error;
    if (name != "whole") {
      EXPECT_FALSE(r.error.empty()) << name;
    }
  }
  EXPECT_NE(read_sweep_row((dir / "three_d").string(), SweepCase{"three_d", {}, {}}, 2).error.find("3D"),
            std::string::npos);
  EXPECT_NE(read_sweep_row((dir / "text").string(), SweepCase{"text", {}, {}}, 2).error.find("'Ra'"), std::string::npos);
}

TEST(SweepResults, TheBaseColumnsAreOfTheSummarysTopParticleLayer) {
  // A two-layer base: eta and open_fraction bottom first; the columns take the top layer's.
  const fs::path dir = fs::path(::testing::TempDir()) / "sweep_base";
  fs::create_directories(dir / "t");
  fs::create_directories(dir / "old");
  std::ofstream(dir / "t" / "summary.json")
      << R"({"inputs": {"theta_deg": 30}, "phi": 1, "Ra": 1.0, "flow_state": "steady", "ratio": 0.06,
            "base": {"d": 0.005, "Hb_over_d": 1.8165, "eta": [0.9069, 0.3], "open_fraction": [0.0, 1.0]}})";
  std::ofstream(dir / "old" / "summary.json") << R"({"inputs": {"theta_deg": 30}, "phi": 1, "flow_state": "steady"})";
  const SweepRow t = read_sweep_row((dir / "t").string(), SweepCase{"t", {}, {{"seed", "1"}}});
  const SweepRow old = read_sweep_row((dir / "old").string(), SweepCase{"old", {}, {{"seed", "1"}}});
  EXPECT_DOUBLE_EQ(t.hb_over_d, 1.8165);
  EXPECT_DOUBLE_EQ(t.eta_s, 0.3);
  EXPECT_DOUBLE_EQ(t.open_fraction_s, 1.0);
  // A summary written before the base was described: empty columns, not zeros.
  EXPECT_TRUE(std::isnan(old.hb_over_d) && std::isnan(old.eta_s) && std::isnan(old.open_fraction_s));
  const std::string csv = (dir / "results.csv").string();
  write_sweep_results(csv, {t, old});
  std::ifstream in(csv);
  std::string header, line1, line2;
  std::getline(in, header), std::getline(in, line1), std::getline(in, line2);
  EXPECT_NE(line1.find(",1.8165,0.3,1,"), std::string::npos) << line1;
  EXPECT_NE(line2.find(",,,,"), std::string::npos) << line2;
}

TEST(SweepResults, UnsteadyFlowsKeepTheirLastStateRatio) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sweep_unsteady";
  fs::create_directories(dir / "c");
  std::ofstream(dir / "c" / "summary.json")
      << R"({"inputs": {"theta_deg": 30}, "phi": 2, "Ra": 0.46, "flow_state": "accelerating",
            "v_xb": null, "v_xs": null, "ratio": null, "run_time": 9, "v_xb_layer": null,
            "last_state": {"ratio": 0.21, "v_xb": 1.8, "v_xs": 8.4}})";
  const SweepRow rc = read_sweep_row((dir / "c").string(), SweepCase{"c", {}, {{"hb", "1.0"}}});
  ASSERT_TRUE(rc.finished);
  EXPECT_TRUE(std::isnan(rc.ratio));
  EXPECT_DOUBLE_EQ(rc.last_state_ratio, 0.21);
  const std::string csv = (dir / "results.csv").string();
  write_sweep_results(csv, {rc});
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header), std::getline(in, line);
  EXPECT_NE(header.find(",run_time,last_state_ratio,mu_bulk,inertial_number_bulk,basal_ratio,"), std::string::npos) << header;
  EXPECT_NE(line.find(",accelerating,"), std::string::npos) << line;
  EXPECT_NE(line.find(",0.21,"), std::string::npos) << line;
}

SweepRow sensitivity_row(const std::string& eps, const std::string& mu, double ratio, const char* state = "steady",
                         double last = SweepRow::none) {
  SweepRow r;
  r.name = "eps-" + eps + "_mu-base-" + mu;
  r.parameters = {{"eps", eps}, {"mu-base", mu}, {"seed", "1"}};
  r.finished = true;
  r.flow_state = state;
  r.ratio = ratio;
  r.last_state_ratio = last;
  r.ra = eps == "0" ? 0.7 : 0.4;
  return r;
}

TEST(SweepResults, SensitivityIsThePopulationSpreadOverOneParameter) {
  // Two bases (eps 0 and 0.4) at mu-base 0.1, 0.5, 1: Eq. 12 over each.
  const std::vector<SweepRow> rows = {
      sensitivity_row("0", "0.1", 0.02), sensitivity_row("0.4", "0.1", 0.30),
      sensitivity_row("0", "0.5", 0.05), sensitivity_row("0.4", "0.5", SweepRow::none, "accelerating", 0.60),
      sensitivity_row("0", "1", 0.08),   sensitivity_row("0.4", "1", 0.45)};
  const std::vector<Sensitivity> s = sensitivity(rows, "mu-base");
  ASSERT_EQ(s.size(), rows.size());
  // eps 0: 0.02, 0.05, 0.08: mean 0.05, sigma sqrt((0.0009 * 2) / 3).
  EXPECT_NEAR(s[0].sigma, std::sqrt(0.0018 / 3.0), 1e-15);
  EXPECT_EQ(s[0].cases, 3);
  EXPECT_EQ(s[0].not_steady, 0);
  EXPECT_DOUBLE_EQ(s[2].sigma, s[0].sigma);
  EXPECT_DOUBLE_EQ(s[4].sigma, s[0].sigma);
  // One row stands for each group.
  EXPECT_TRUE(s[0].first_of_group && s[1].first_of_group);
  EXPECT_FALSE(s[2].first_of_group || s[3].first_of_group || s[4].first_of_group || s[5].first_of_group);
  // eps 0.4: the accelerating flow at its last state: 0.30, 0.60, 0.45.
  EXPECT_NEAR(s[1].sigma, std::sqrt(0.045 / 3.0), 1e-15);
  EXPECT_EQ(s[1].not_steady, 1);
  // Not varied: undefined.
  EXPECT_TRUE(std::isnan(sensitivity(rows, "e-base")[0].sigma));
  // An arrested case leaves its group without sigma (0/0 has no ratio).
  std::vector<SweepRow> arrested = rows;
  arrested[4] = sensitivity_row("0", "1", SweepRow::none, "arrested", 0.0);
  const std::vector<Sensitivity> a = sensitivity(arrested, "mu-base");
  EXPECT_TRUE(std::isnan(a[0].sigma));
  EXPECT_NEAR(a[1].sigma, s[1].sigma, 1e-15);
  // The columns of results.csv.
  const std::string csv = (fs::path(::testing::TempDir()) / "sensitivity_results.csv").string();
  write_sweep_results(csv, rows);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header), std::getline(in, line);
  EXPECT_TRUE(header.ends_with(
      ",basal_ratio,v_xb_layer,ratio_layer,Hb_over_d,eta_s,open_fraction_s,sigma_mu,sigma_e,error,format_version"))
      << header;
  EXPECT_TRUE(line.ends_with("," + std::to_string(results_format_version))) << line;
  std::ostringstream sigma;
  sigma << std::setprecision(8) << s[0].sigma;
  EXPECT_NE(line.find("," + sigma.str() + ",,"), std::string::npos) << line;
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

TEST(SweepSeeds, ListsReadSignsAndWideSeedsRefused) {
  EXPECT_EQ(parse_sweep_seeds("1,2,30"), (std::vector<unsigned>{1, 2, 30}));
  EXPECT_EQ(parse_sweep_seeds("4294967295"), (std::vector<unsigned>{4294967295u}));
  EXPECT_TRUE(parse_sweep_seeds("").empty());  // plan_sweep refuses no seeds
  for (const char* bad : {"-1", "+1", "1,,2", "4294967296", "1.5", "x"})
    try {
      parse_sweep_seeds(bad);
      ADD_FAILURE() << "accepted: '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--seeds: "), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace dem
