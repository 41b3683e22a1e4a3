/** @file
 * @brief The chute experiment on tiny systems: bitwise restart, plug flow on
 *  a flat frictionless base, bad input. Runs are short (a few hundred
 *  particles, fractions of a second of simulated time).
 */
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/bases/lattice.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/chute/chute_output.hpp"
#include "tests/dims.hpp"

namespace dem::testing {
namespace {

/** A flat base: no particles, the plane only, box of n_x (x n_z) d_p. */
template <int Dim>
Base<Dim> flat_base(double dp, double n_x, double n_z) {
  Base<Dim> b;
  b.box.length[0] = n_x * dp;
  if constexpr (Dim == 3) b.box.length[1] = n_z * dp;
  b.origin = "flat plane";
  return b;
}

/** A tiny, fast configuration. */
inline ChuteConfig tiny_config() {
  ChuteConfig c;
  c.height_dp = 3.0;
  c.settle_max_time = 0.15;
  c.settle_tolerance = 1e-3;
  c.max_time = 0.3;
  c.steady_window = 4.0;
  c.measure_window = 2.0;
  c.sample_interval = 0.5;
  c.checkpoint_interval = 0.05;
  c.snapshot_interval = 0.0;
  return c;
}

DEM_TYPED_SUITE(ChuteExperimentTest);

/// Positions, velocities and spins of two runs, bitwise.
template <int Dim>
void expect_same_particles(const ChuteExperiment<Dim>& a, const ChuteExperiment<Dim>& b) {
  const auto& pa = a.simulation().particles();
  const auto& pb = b.simulation().particles();
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(a.simulation().n_steps(), b.simulation().n_steps());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.x[i], pb.x[i]) << "particle " << i;
    ASSERT_EQ(pa.v[i], pb.v[i]) << "particle " << i;
    ASSERT_EQ(DimTraits<Dim>::squared_norm(pa.w[i] - pb.w[i]), 0.0) << "particle " << i;
  }
  EXPECT_EQ(a.timeseries().size(), b.timeseries().size());
  EXPECT_EQ(a.timeseries().back().kinetic, b.timeseries().back().kinetic);
}

// Saved at the second checkpoint after the tilt (what a killed run resumes
// from), and at a sample that is not a checkpoint (what SIGINT or SIGTERM
// saves): both continue as the unbroken run.
TYPED_TEST(ChuteExperimentTest, RestartContinuesBitwise) {
  constexpr int Dim = TypeParam::value;
  for (const bool at_checkpoint : {true, false}) {
    SCOPED_TRACE(at_checkpoint ? "at a checkpoint" : "between checkpoints");
    ChuteConfig c = tiny_config();
    c.mu_base = 0.5;
    const Base<Dim> base = flat_base<Dim>(c.dp, 8, 5);
    ChuteExperiment<Dim> a(c, base);
    std::string saved;
    int n_checkpoints = 0, n_flow_samples = 0;
    while (!a.done()) {
      a.advance();
      if (a.phase() == ChutePhase::settle) continue;
      ++n_flow_samples;
      if (at_checkpoint ? a.checkpoint_due() && ++n_checkpoints == 2 : !a.checkpoint_due() && n_flow_samples >= 7) {
        saved = a.save();
        break;
      }
    }
    ASSERT_FALSE(saved.empty());
    const long builds_at_save = a.simulation().neighbor_list().n_builds();
    ChuteExperiment<Dim> b = ChuteExperiment<Dim>::load(saved);
    for (int k = 0; k < 12 && !a.done(); ++k) {
      a.advance();
      b.advance();
    }
    expect_same_particles(a, b);
    EXPECT_GT(a.simulation().neighbor_list().n_builds(), builds_at_save);  // the list was rebuilt since
    EXPECT_EQ(a.simulation().neighbor_list().n_builds(), b.simulation().neighbor_list().n_builds());
  }
}

// Checkpoints do not touch the trajectory: a run that writes them is
// bitwise the run that does not.
TYPED_TEST(ChuteExperimentTest, CheckpointsLeaveTheTrajectory) {
  constexpr int Dim = TypeParam::value;
  ChuteConfig c = tiny_config();
  c.mu_base = 0.5;
  c.max_time = 0.15;
  const Base<Dim> base = flat_base<Dim>(c.dp, 8, 5);
  ChuteExperiment<Dim> a(c, base);
  c.checkpoint_interval = 0.0;
  ChuteExperiment<Dim> b(c, base);
  int n_checkpoints = 0;
  while (!a.done() && !b.done()) {
    a.advance();
    b.advance();
    if (a.checkpoint_due()) {
      ++n_checkpoints;
      (void)a.save();
    }
  }
  EXPECT_GT(n_checkpoints, 2);
  EXPECT_TRUE(a.done() && b.done());
  expect_same_particles(a, b);
}

TYPED_TEST(ChuteExperimentTest, SkinIsInFlowParticleDiameters) {
  constexpr int Dim = TypeParam::value;
  ChuteConfig c = tiny_config();
  EXPECT_EQ(c.skin, 0.3);  // the default
  c.skin = 0.5;
  EXPECT_DOUBLE_EQ(ChuteExperiment<Dim>(c, flat_base<Dim>(c.dp, 8, 5)).simulation().neighbor_list().skin(),
                   0.5 * c.dp);
  // 0: a tenth of the largest diameter (a base
  // particle twice d_p here), which a run resumed from a format-5
  // checkpoint keeps.
  c.skin = 0.0;
  Base<Dim> base = flat_base<Dim>(c.dp, 8, 5);
  BaseParticle<Dim> big;
  big.centre.setZero();
  big.diameter = 2.0 * c.dp;
  base.particles.push_back(big);
  EXPECT_DOUBLE_EQ(ChuteExperiment<Dim>(c, base).simulation().neighbor_list().skin(), 0.2 * c.dp);
}

TYPED_TEST(ChuteExperimentTest, TimeLeftBoundsTheRestOfTheRun) {
  constexpr int Dim = TypeParam::value;
  const ChuteConfig c = tiny_config();
  ChuteExperiment<Dim> e(c, flat_base<Dim>(c.dp, 8, 5));
  const double window = c.measure_window * c.time_unit();
  EXPECT_NEAR(e.time_left(), c.settle_max_time + c.max_time + window, 1e-12);
  // At every step the bound holds the time the run still takes, and it
  // falls as the run goes (within a step: a phase may end early).
  std::vector<std::pair<double, double>> seen;  // (time, bound)
  while (!e.done()) {
    e.advance();
    seen.emplace_back(e.simulation().time(), e.time_left());
  }
  const double end = e.simulation().time();
  EXPECT_EQ(e.time_left(), 0.0);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_GE(seen[k].second, end - seen[k].first - 1e-9) << "at t = " << seen[k].first;
    if (k > 0) {
      EXPECT_LE(seen[k].second, seen[k - 1].second + 1e-12) << "at t = " << seen[k].first;
    }
  }
}

TYPED_TEST(ChuteExperimentTest, FlatFrictionlessBaseGivesPlugFlow) {
  constexpr int Dim = TypeParam::value;
  ChuteConfig c = tiny_config();
  c.mu_base = 0.0;
  c.max_time = 0.2;
  ChuteExperiment<Dim> e(c, flat_base<Dim>(c.dp, 8, 5));
  while (!e.done()) e.advance();
  const ChuteResult r = e.result();
  // Nothing holds the flow back: it keeps accelerating, as a plug.
  EXPECT_EQ(r.state, FlowState::accelerating);
  EXPECT_GT(r.measures.v_xs, 0.1);
  EXPECT_NEAR(r.measures.ratio, 1.0, 0.05);
}

TYPED_TEST(ChuteExperimentTest, ProfileStartsAtTheFlatPlaneBelowTheBase) {
  // The chute frame puts the base top at y = 0; the substrate plane lies
  // below it, and the profile grid starts there, so that phi_base holds the
  // whole base.
  constexpr int Dim = TypeParam::value;
  ChuteConfig c = tiny_config();
  c.max_time = 0.05;
  const Base<Dim> base = example_base<Dim>();
  ChuteExperiment<Dim> e(c, base);
  EXPECT_DOUBLE_EQ(e.result().base_bottom, base.wall_height() - base.top_height());
  ASSERT_LT(e.result().base_bottom, -0.5 * c.dp);
  while (!e.done()) e.advance();
  const Profile& prof = e.result().profile;
  ASSERT_FALSE(prof.y.empty());
  EXPECT_LE(prof.y.front(), e.result().base_bottom + c.profile_spacing * c.dp);
  double base_sum = 0.0;
  for (const double v : prof.phi_base) base_sum += v;
  EXPECT_GT(base_sum, 0.0);
}

TYPED_TEST(ChuteExperimentTest, ArrestedFlowHasNoLastStateRatio) {
  // Zero velocities to round-off: their ratio would read like a slip value.
  constexpr int Dim = TypeParam::value;
  ChuteExperiment<Dim> e(tiny_config(), flat_base<Dim>(0.005, 8, 5));
  ChuteResult r = e.result();
  r.measures.v_xb = -4.9e-14, r.measures.v_xs = -8.8e-14, r.measures.ratio = 0.556;
  r.state = FlowState::arrested;
  const ChuteOutputOptions options;
  const nlohmann::json arrested = nlohmann::json::parse(chute_summary_json(e, r, options));
  EXPECT_TRUE(arrested["last_state"]["ratio"].is_null()) << arrested["last_state"];
  EXPECT_DOUBLE_EQ(arrested["last_state"]["v_xs"].get<double>(), -8.8e-14);
  r.state = FlowState::accelerating;
  const nlohmann::json moving = nlohmann::json::parse(chute_summary_json(e, r, options));
  EXPECT_DOUBLE_EQ(moving["last_state"]["ratio"].get<double>(), 0.556);
}

TYPED_TEST(ChuteExperimentTest, BadInputIsRefused) {
  constexpr int Dim = TypeParam::value;
  ChuteConfig c = tiny_config();
  const Base<Dim> base = flat_base<Dim>(c.dp, 8, 5);
  c.theta_deg = 95;
  EXPECT_THROW(ChuteExperiment<Dim>(c, base), InputError);
  c = tiny_config();
  c.height_dp = 0.01;
  EXPECT_THROW(ChuteExperiment<Dim>(c, base), InputError);
  c = tiny_config();
  Base<Dim> wide = example_base<Dim>();
  wide.box.length *= 0.5;  // particles beyond the box
  EXPECT_THROW(ChuteExperiment<Dim>(c, wide), InputError);
}

}  // namespace
}  // namespace dem::testing
