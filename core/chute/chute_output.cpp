#include "core/chute/chute_output.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <variant>

#include "core/chute/order_parameter.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/base_vtk.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/gnuplot.hpp"
#include "core/io/particles_vtk.hpp"
#include "core/roughness/roughness.hpp"
#include "core/roughness/slip_class.hpp"

namespace dem {

namespace fs = std::filesystem;

template <int Dim>
BaseSummary summarize_base(const Base<Dim>& base, double d, double phi, std::vector<std::string>& warnings) {
  const RoughnessOptions ro = roughness_options_for(base, phi);
  const RoughnessReport<Dim> rr = compute_roughness(base, d, ro, load_slip_thresholds());
  warnings.insert(warnings.end(), rr.warnings.begin(), rr.warnings.end());
  return {true,
          ro.phi,
          rr.ra,
          rr.rp,
          to_string(rr.slip_class),
          rr.rp_non_slip,
          ro.critical,
          ro.convention,
          ro.substrate,
          d,
          base.thickness() / d,
          rr.per_particle_layer(&LayerRoughness::eta),
          rr.per_particle_layer(&LayerRoughness::open_fraction)};
}

template BaseSummary summarize_base<2>(const Base<2>&, double, double, std::vector<std::string>&);
template BaseSummary summarize_base<3>(const Base<3>&, double, double, std::vector<std::string>&);

std::string checkpoint_path(const std::string& dir) { return (fs::path(dir) / "checkpoint.bin").string(); }

void copy_restart_outputs(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) throw IoError("cannot create " + to + ": " + ec.message());
  for (const char* name : {"snapshots", "chute.pvd"}) {
    const fs::path source = fs::path(from) / name;
    if (!fs::exists(source)) continue;
    fs::copy(source, fs::path(to) / name, fs::copy_options::recursive | fs::copy_options::skip_existing, ec);
    if (ec) throw IoError("cannot copy " + source.string() + " to " + to + ": " + ec.message());
  }
}

namespace {

std::string join(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

void write_timeseries(const std::string& path, const std::vector<TimeseriesRow>& rows, int dim) {
  write_atomically(path, [&](std::ostream& out) {
    out << "time_s,phase,kinetic_energy_J,kinetic_per_particle_mgd,flow_rate,mean_vx_m_s,"
        << order_parameter_name(dim) << ",n_trapped,max_overlap_d,v_xb,v_xs,ratio\n";
    out << std::setprecision(10);
    for (const auto& r : rows)
      out << r.time << ',' << to_string(static_cast<ChutePhase>(r.phase)) << ',' << r.kinetic << ','
          << r.energy_ratio << ',' << r.flow_rate << ',' << r.mean_vx << ',' << r.order << ','
          << r.n_trapped << ',' << r.max_overlap << ',' << r.v_xb << ',' << r.v_xs << ',' << r.ratio << '\n';
  });
}

void write_profile(const std::string& path, const Profile& p, double dp, int dim) {
  write_atomically(path, [&](std::ostream& out) {
    out << "y_m,y_over_dp,phi,phi_base,vx_m_s,vy_m_s,vz_m_s,temperature_m2_s2,"
        << order_parameter_name(dim) << ",kernel_number";
    // The rheology (Profile): stresses compressive positive, Pa (2D: N/m).
    std::vector<int> comps;
    for (int c = 0; c < n_stress_components; ++c)
      if (stress_component_in(c, dim)) comps.push_back(c);
    for (int c : comps) out << ",s" << stress_component_name(c);
    out << ",pressure,mu,shear_rate,inertial_number,density";
    for (int c : comps) out << ",s" << stress_component_name(c) << "_kinetic,s" << stress_component_name(c) << "_contact";
    out << ",pressure_kinetic,pressure_contact\n";
    out << std::setprecision(10);
    for (std::size_t k = 0; k < p.size(); ++k) {
      out << p.y[k] << ',' << p.y[k] / dp << ',' << p.phi[k] << ',' << p.phi_base[k] << ','
          << p.vx[k] << ',' << p.vy[k] << ',' << p.vz[k] << ',' << p.temperature[k] << ','
          << p.order[k] << ',' << p.number[k];
      for (int c : comps) out << ',' << p.stress(c, k);
      out << ',' << p.pressure[k] << ',' << p.mu[k] << ',' << p.shear_rate[k] << ',' << p.inertial_number[k] << ','
          << p.density[k];
      for (int c : comps) out << ',' << p.stress_kinetic[c][k] << ',' << p.stress_contact[c][k];
      out << ',' << p.pressure_kinetic[k] << ',' << p.pressure_contact[k] << '\n';
    }
  });
}

/// Runs gnuplot on the profile and time series; returns a warning or "".
/// The columns are named as the files name them (gnuplot reads the header).
/// Velocity in the paper's unit u / sqrt(g d_p), temperature in g d_p,
/// against y / d_p (Fig. 3); the packing fraction on its own panel.
std::string make_plots(const std::string& dir, const ChuteResult& r, double dp, double g) {
  const double h = r.measures.height / dp;
  const double u = std::sqrt(g * dp);
  const std::string when = r.profile_averaged ? "averaged over the steady window" : "last state, not steady";
  auto preamble = [&](std::ostream& out) {
    out << "# gnuplot script written by dem chute; rerun with: gnuplot plots.gp\n"
        << "# (for a PNG: set terminal pngcairo size 1200,520 and an output ending in .png)\n"
        << "set encoding utf8\nset datafile separator ','\nset datafile missing 'nan'\nset grid\n"
        << "u = " << u << "  # sqrt(g d_p), m/s\ngdp = " << g * dp << "  # g d_p, m^2/s^2\n";
  };
  auto velocity = [&](std::ostream& out) {
    out << "set terminal svg size 1200,520 dynamic\nset output 'velocity_profile.svg.tmp'\n"
        << "set multiplot layout 1,3 title 'Profiles across the depth (" << when << ")'\n"
        << "set ylabel 'y / d_p (base top at 0)'\nset key top left\n"
        << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb 'red' lw 2\n";
    if (h > 0)
      out << "set arrow 2 from graph 0, first " << h << " to graph 1, first " << h << " nohead dt 2 lc rgb 'blue'\n"
          << "set label 2 'free surface' at graph 0.03, first " << h << " offset 0,0.6 tc rgb 'blue'\n";
    out << "set label 1 'base top' at graph 0.03, first 0 offset 0,0.6 tc rgb 'red'\n"
        << "set title 'velocity'\nset xlabel 'u / (g d_p)^{1/2}'\n"
        << "plot 'profile.csv' using (column('vx_m_s') / u):'y_over_dp' with lines lw 2 title 'u_x'\n"
        << "unset label 1\nunset label 2\n"
        << "set title 'packing fraction'\nset xlabel 'φ'\nset xrange [0:1]\nset key top right\n"
        << "plot 'profile.csv' using 'phi':'y_over_dp' with lines lw 2 title 'flow', "
        << "'' using 'phi_base':'y_over_dp' with lines lw 2 lc rgb 'gray' title 'base'\nset autoscale x\n"
        << "set title 'granular temperature'\nset xlabel 'T / (g d_p)'\nset key top left\n"
        << "plot 'profile.csv' using (column('temperature_m2_s2') / gdp):'y_over_dp' with lines lw 2 title 'T'\n"
        << "unset multiplot\nset output\nunset arrow\nunset label\n";
  };
  auto energy = [&](std::ostream& out) {
    out << "set terminal svg size 640,480 dynamic\nset output 'energy.svg.tmp'\nset title 'Kinetic energy'\n"
        << "set xlabel 'time (s)'\nset ylabel 'kinetic energy per particle / (m g d_p)'\nset key top right\n"
        << "set logscale y\nset format y '%g'\n"
        << "plot 'timeseries.csv' using 'time_s':(column('kinetic_per_particle_mgd') > 0 ? "
           "column('kinetic_per_particle_mgd') : 1/0) with lines lw 2 title 'E_k'\n"
        << "set output\nunset logscale\nset format y '% h'\n";
  };
  // Rheology: mu and I across the depth; mu against I in the bulk (h/4 to 3h/4).
  auto rheology = [&](std::ostream& out) {
    out << "set terminal svg size 960,480 dynamic\nset output 'rheology.svg.tmp'\n"
        << "set multiplot layout 1,2 title 'Rheology (" << when << ")'\n"
        << "set title 'μ = -s_{xy}/s_{yy} and I across the depth'\nset xlabel 'μ, I'\n"
        << "set ylabel 'y / d_p'\nset yrange [0:" << (h > 0 ? h : 1.0) << "]\nset xrange [0:*<1.5]\n"
        << "plot 'profile.csv' using 'mu':'y_over_dp' with lines lw 2 title 'μ', "
           "'' using 'inertial_number':'y_over_dp' with lines lw 2 title 'I'\nset autoscale\n"
        << "set title 'μ(I), bulk (h/4 < y < 3h/4)'\nset xlabel 'I'\nset ylabel 'μ'\n"
        << "plot 'profile.csv' using ((column('y_over_dp') >= " << 0.25 * h << " && column('y_over_dp') <= "
        << 0.75 * h << ") ? column('inertial_number') : 1/0):'mu' with points pt 7 notitle\n"
        << "unset multiplot\nset output\n";
  };
  return run_gnuplot(dir, "plots.gp", preamble,
                     {{"velocity_profile.svg", velocity}, {"energy.svg", energy}, {"rheology.svg", rheology}});
}

nlohmann::json number_or_null(bool ok, double v) { return ok ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

template <int Dim>
void write_run_base(const Base<Dim>& base, const BaseSummary& summary, const std::string& dir) {
  write_base_csv(base, join(dir, "base.csv"));
  if (!summary.has_roughness || base.particles.empty()) return;  // the flat plane: no particle, no void
  RoughnessOptions ro = roughness_options_for(base, summary.phi);  // the summary's R_a's, voids kept
  ro.critical = summary.critical, ro.convention = summary.convention, ro.substrate = summary.substrate;
  ro.keep_voids = true;
  write_base_vtk_files(base, compute_roughness(base, summary.d, ro, load_slip_thresholds()), join(dir, "base.vtp"));
}

template void write_run_base<2>(const Base<2>&, const BaseSummary&, const std::string&);
template void write_run_base<3>(const Base<3>&, const BaseSummary&, const std::string&);

template <int Dim>
std::string chute_summary_json(const ChuteExperiment<Dim>& e, const ChuteResult& r,
                               const ChuteOutputOptions& options, const std::vector<std::string>& files) {
  using nlohmann::json;
  const ChuteConfig& c = e.config();
  json inputs = {{"time_unit_s", c.time_unit()},
                 {"base", e.base().origin},
                 {"box", std::vector<double>(e.base().box.length.data(),
                                             e.base().box.length.data() + Dim - 1)},
                 {"threads", options.threads},
                 {"thread_placement", options.thread_placement},
                 {"simd", simd_isa_name(e.simulation().contact_forces().isa())}};
  for (const ChuteConfigField& f : chute_config_fields())
    if (f.json_key && f.applies_to(c))
      std::visit(
          [&](auto member) {
            if constexpr (std::is_enum_v<std::remove_cvref_t<decltype(c.*member)>>) {
              std::ostringstream name;  // a choice by its option's name
              name << c.*member;
              inputs[f.json_key] = name.str();
            } else {
              inputs[f.json_key] = c.*member;
            }
          },
          f.member);
  // What the law adds (the linear law: the stiffness the run used, its collision time for two flow particles).
  const double flow_mass = particle_mass(c.dp, Material{}.density);
  for (const auto& [key, value] : visit_law(c.law, [&]<class Law>() {
         return Law::summary_inputs(e.simulation().contact_forces().coefficients(0, 0), flow_mass);
       }))
    inputs[key] = value;
  const bool steady = r.state == FlowState::steady;
  const FlowMeasures& m = r.measures;
  auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(); };
  auto finite_or_null_all = [&](const std::vector<double>& v) {
    json a = json::array();
    for (const double x : v) a.push_back(finite_or_null(x));
    return a;
  };
  // The momentum balance of the whole flow: the base carries the weight
  // (normal) and, less what accelerates the flow, its stream-wise part.
  json balance;
  if (r.basal.measured && r.weight_normal > 0.0 && r.weight_tangential > 0.0)
    balance = {{"normal", r.basal.normal / r.weight_normal - 1.0},
               {"shear", r.basal.tangential / r.weight_tangential - 1.0},
               {"acceleration", finite_or_null(r.acceleration)},
               {"shear_expected_from_acceleration", finite_or_null(-r.mass_per_area * r.acceleration / r.weight_tangential)}};
  const FlowMeasures& rm = r.rheology_measures;
  // mu and I are of the whole stress: without the contacts' part (snapshots)
  // there are none, rather than the kinetic part's, which would read as them.
  const bool whole_stress = r.profile.has_contact_stress;
  auto of_whole_stress = [&](double v) { return whole_stress ? finite_or_null(v) : json(); };
  const json rheology = {
      {"stress", whole_stress ? "kinetic and contact" : "kinetic only: the snapshots carry no contact forces (analyze --contacts)"},
      {"averaged_over", r.rheology_window},
      {"unit", Dim == 3 ? "Pa" : "N/m (2D: force per length)"},
      {"mu_bulk", of_whole_stress(rm.mu_bulk)},
      {"inertial_number_bulk", of_whole_stress(rm.inertial_bulk)},
      {"tan_theta", std::tan(c.theta_for(Dim) * std::numbers::pi / 180.0)},
      {"depth_averaged_velocity", rm.u_mean},
      {"froude", finite_or_null(rm.froude)},
      {"basal_traction", r.basal.measured ? json{{"normal", r.basal.normal},
                                                 {"tangential", r.basal.tangential},
                                                 {"ratio", r.basal.ratio},
                                                 {"sampled", r.basal.sampled},
                                                 {"samples", r.basal.samples}}
                                          : json()},
      {"weight_per_area", {{"normal", r.weight_normal}, {"tangential", r.weight_tangential}}},
      {"balance", balance}};
  // The instantaneous ratio at set times after the tilt (timeseries.csv's
  // v_xb, v_xs, ratio of the sample nearest each; null once the run had ended).
  json after_tilt = json::array();
  for (const double t : ratio_sample_times) {
    const double want = r.tilt_time + t;
    const TimeseriesRow* best = nullptr;
    for (const TimeseriesRow& row : e.timeseries())
      if (std::isfinite(row.ratio) && (!best || std::abs(row.time - want) < std::abs(best->time - want))) best = &row;
    const bool found = best && std::abs(best->time - want) <= e.sampled_every();
    after_tilt.push_back({{"after_tilt_s", t},
                          {"time_s", found ? json(best->time) : json()},
                          {"v_xb", found ? json(best->v_xb) : json()},
                          {"v_xs", found ? json(best->v_xs) : json()},
                          {"ratio", found ? json(best->ratio) : json()}});
  }
  json j = {{"format_version", summary_format_version},
            {"dim", Dim},
            {"inputs", inputs},
            {"phi", number_or_null(options.base.has_roughness, options.base.phi)},
            {"Ra", number_or_null(options.base.has_roughness, options.base.ra)},
            {"Rp", number_or_null(options.base.has_roughness, options.base.rp)},
            {"critical", options.base.has_roughness
                             ? json{{"model", to_string(options.base.critical.kind)},
                                    {"delta", options.base.critical.delta}}
                             : json()},
            {"Ra_convention", options.base.has_roughness ? json(to_string(options.base.convention)) : json()},
            {"Ra_substrate", options.base.has_roughness ? json(to_string(options.base.substrate)) : json()},
            {"predicted_class", options.base.has_roughness ? json(options.base.predicted_class) : json()},
            {"Rp_non_slip", options.base.has_roughness ? json(options.base.rp_non_slip) : json()},
            {"base", options.base.has_roughness ? json{{"d", options.base.d},
                                                       {"Hb_over_d", options.base.hb_over_d},
                                                       {"eta", options.base.eta},
                                                       {"open_fraction", options.base.open_fraction}}
                                                : json()},
            {"n_flow", r.n_flow},
            {"n_base", r.n_base},
            {"settled", r.settled},
            {"settle_time", r.settle_time},
            {"tilt_time", r.tilt_time},
            {"flow_state", to_string(r.state)},
            {"steady", steady},
            {"steady_time", number_or_null(steady, r.steady_time)},
            {"measure_window", steady ? json::array({r.measure_start, r.measure_end}) : json()},
            {"profile_averaged", r.profile_averaged},
            {"v_xb", number_or_null(steady, m.v_xb)},
            {"v_xs", number_or_null(steady, m.v_xs)},
            {"ratio", number_or_null(steady && m.v_xs != 0.0, m.ratio)},
            {"v_xb_error", number_or_null(steady && std::isfinite(r.v_xb_error), r.v_xb_error)},
            {"v_xs_error", number_or_null(steady && std::isfinite(r.v_xs_error), r.v_xs_error)},
            {"ratio_error", number_or_null(steady && std::isfinite(r.ratio_error), r.ratio_error)},
            {"v_xb_layer", number_or_null(steady, m.v_xb_layer)},
            {"ratio_layer", number_or_null(steady && m.v_xs != 0.0, m.ratio_layer)},
            {"v_xb_layer_error", number_or_null(steady && std::isfinite(r.v_xb_layer_error), r.v_xb_layer_error)},
            {"ratio_layer_error", number_or_null(steady && std::isfinite(r.ratio_layer_error), r.ratio_layer_error)},
            {"v_xb_definitions",
             {{"v_xb", "u_x of the coarse-grained profile at d_p/2 above the base top (used by ratio, the "
                       "classes and every comparison)"},
              {"v_xb_layer", "phi-weighted mean u_x over 0 < y <= d_p above the base top: the flow material "
                             "whose centres lie within d_p of it"}}},
            {"sampled_every", e.sampled_every()},
            {"snapshot_spacing", e.snapshot_spacing() > 0.0 ? json(e.snapshot_spacing()) : json()},
            {"flow_height", number_or_null(steady, m.height)},
            {"flow_height_dp", number_or_null(steady, m.height / c.dp)},
            {"phi_bulk", number_or_null(steady, m.phi_bulk)},
            {"flow_rate", number_or_null(steady, r.flow_rate)},
            {"flow_rate_unit", Dim == 3 ? "kg/(m s)" : "kg/s (sphere masses, per 2D strip)"},
            {"non_slip_measured", steady ? json(m.ratio < non_slip_ratio) : json()},
            {"bagnold",
             steady ? json{{"A", m.bagnold.a},
                           {"u_b", m.bagnold.u_b},
                           {"r2", m.bagnold.r2},
                           {"points", m.bagnold.n_points},
                           {"applicable", m.ratio < non_slip_ratio}}
                    : json()},
            // An arrested flow's velocities are zero to round-off: their ratio means nothing.
            {"last_state",
             {{"v_xb", m.v_xb},
              {"v_xs", m.v_xs},
              {"ratio", r.state == FlowState::arrested ? json() : json(m.ratio)},
              {"v_xb_layer", m.v_xb_layer},
              {"ratio_layer", r.state == FlowState::arrested ? json() : json(m.ratio_layer)},
              {"flow_height", m.height},
              {"flow_rate", r.flow_rate}}},
            {"ratio_after_tilt", after_tilt},
            {"restitution_measured",
             {{"speeds_m_s", std::vector<double>(std::begin(restitution_speeds), std::end(restitution_speeds))},
              {"flow_flow", finite_or_null_all(r.restitution_flow)},
              {"flow_base", finite_or_null_all(r.restitution_base)},
              {"how", "single head-on impacts at the run's dt, no gravity; flow-base: a flow particle on a fixed "
                      "base particle of the base's mean diameter"}}},
            {"rheology", rheology},
            {"energy_drift_in_window", number_or_null(steady, r.energy_drift)},
            {"order_parameter", {{"name", order_parameter_name(Dim)}, {"mean", r.order_mean}}},
            {"n_trapped", r.n_trapped},
            {"simulated_time", e.simulation().time()},
            {"steps", r.steps},
            {"run_time", r.wall_seconds},
            {"particle_steps_per_second", r.particle_steps_per_second},
            {"warnings", r.warnings},
            {"files", files}};
  j["engine"] = options.engine;
  if (options.replay) {
    const ReplaySource& s = *options.replay;
    j["analyzed"] = {{"dumps", s.dumps},         {"frames", s.frames},         {"format", s.format},
                     {"first_time", s.first_time}, {"last_time", s.last_time}, {"vertical", s.vertical}};
  } else {
    j["analyzed"] = nullptr;
  }
  return j.dump(2);
}

namespace {

/** Removes what a run wrote in `dir` (chute_output_files). */
void clear_chute_outputs(const std::string& dir) {
  std::error_code ec;
  for (const std::string& f : chute_output_files) fs::remove_all(fs::path(dir) / f, ec);
}

/// The end of the warning that says why an attempt was given up (--retry-dt).
constexpr std::string_view retry_tag = " (--retry-dt)";

template <int Dim>
ChuteResult run_chute_once(ChuteExperiment<Dim>& e, const ChuteOutputOptions& o) {
  using clock = std::chrono::steady_clock;
  std::error_code ec;
  if (e.simulation().n_steps() == 0) {  // a new run: nothing of an earlier one may stay beside it
    bool earlier = false;
    for (const std::string& f : chute_output_files) earlier = earlier || fs::exists(fs::path(o.dir) / f, ec);
    if (earlier) {
      clear_chute_outputs(o.dir);
      e.add_warning(o.dir + " held the outputs of an earlier run: removed");
    }
  }
  fs::create_directories(fs::path(o.dir) / "snapshots", ec);
  if (ec) throw IoError(o.dir + ": cannot create the output directory: " + ec.message());
  // The base, beside the results (also for a restart of a checkpoint written
  // before base.csv existed).
  if (!fs::exists(fs::path(o.dir) / "base.csv", ec)) write_run_base(e.base(), o.base, o.dir);
  // Temporary files of a run killed while writing (one run holds the folder).
  for (const fs::path& sub : {fs::path(o.dir), fs::path(o.dir) / "snapshots"})
    for (const auto& entry : fs::directory_iterator(sub, ec))
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(entry.path(), ec);
  auto snapshot = [&]() {
    std::ostringstream name;
    name << "snapshots/chute_" << std::setw(6) << std::setfill('0') << e.snapshots().size() << ".vtp";
    const bool tilted = e.phase() != ChutePhase::settle;
    const double tilt = tilted ? e.result().tilt_time : std::numeric_limits<double>::quiet_NaN();
    write_particles_vtp(e.simulation(), join(o.dir, name.str()), SnapshotInfo{e.simulation().time() - tilt});
    e.snapshots().emplace_back(e.simulation().time(), name.str());
    write_pvd(join(o.dir, "chute.pvd"), e.snapshots(), tilt);
  };
  if (e.snapshots().empty() && e.config().snapshot_interval > 0.0) snapshot();
  auto t_last = clock::now(), t_report = t_last;
  const double wall_at_start = e.result().wall_seconds;
  const double time_at_start = e.simulation().time();
  auto line = [&](bool final) {
    if (!o.progress) return;
    const double simulated = e.simulation().time() - time_at_start;
    const double spent = e.result().wall_seconds - wall_at_start;
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "t = " << e.simulation().time() << " s, "
      << to_string(e.phase());
    if (e.phase() == ChutePhase::flow)
      s << " (dE/E = " << std::setprecision(3) << e.verdict().energy_change
        << ", dQ/Q = " << e.verdict().flow_change << ")";
    // At the speed so far (wall seconds per simulated second).
    if (!final && simulated > 0.0 && spent > 0.0)
      s << ", ETA <= " << std::setprecision(0) << spent / simulated * e.time_left() << " s";
    o.progress(s.str());
  };
  while (!e.done()) {
    e.advance();
    const auto now = clock::now();
    e.add_wall_seconds(std::chrono::duration<double>(now - t_last).count());
    t_last = now;
    if (e.snapshot_due()) snapshot();
    if (e.checkpoint_due() && !e.done()) {
      write_timeseries(join(o.dir, "timeseries.csv"), e.timeseries(), Dim);
      write_checkpoint(checkpoint_path(o.dir), Dim, e.save());
    }
    if (std::chrono::duration<double>(now - t_report).count() >= 1.0) {
      line(false);
      t_report = now;
    }
    if (const int sig = o.stop_signal ? o.stop_signal() : 0; sig != 0 && !e.done()) {
      write_timeseries(join(o.dir, "timeseries.csv"), e.timeseries(), Dim);
      write_checkpoint(checkpoint_path(o.dir), Dim, e.save());
      std::ostringstream msg;
      msg << "stopped by signal " << sig << " at t = " << e.simulation().time() << " s (" << to_string(e.phase())
          << "); the checkpoint is written: continue with --restart " << o.dir;
      throw RunInterrupted(sig, msg.str());
    }
  }
  line(true);
  if (e.config().snapshot_interval > 0.0 &&
      (e.snapshots().empty() || e.snapshots().back().first != e.simulation().time()))
    snapshot();
  write_checkpoint(checkpoint_path(o.dir), Dim, e.save());
  return write_chute_results(e, o, chute_output_files);
}

}  // namespace

template <int Dim>
ChuteResult write_chute_results(const ChuteExperiment<Dim>& e, const ChuteOutputOptions& o,
                                const std::vector<std::string>& files) {
  const double dp = e.config().dp;
  ChuteResult r = e.result();
  write_timeseries(join(o.dir, "timeseries.csv"), e.timeseries(), Dim);
  write_profile(join(o.dir, "profile.csv"), r.profile, dp, Dim);
  if (o.plots) {
    const std::string w = make_plots(o.dir, r, dp, e.config().g);
    if (!w.empty()) r.warnings.push_back(w);
  }
  // The files the folder holds of those the command writes (no plots
  // with --no-plots, no voids of a 2D base).
  std::vector<std::string> present;
  std::error_code ec;
  for (const std::string& f : files)
    if (f == "summary.json" || fs::exists(fs::path(o.dir) / f, ec)) present.push_back(f);
  write_atomically(join(o.dir, "summary.json"),
                   [&](std::ostream& out) { out << chute_summary_json(e, r, o, present) << "\n"; });
  return r;
}

template <int Dim>
ChuteResult run_chute(ChuteExperiment<Dim>& e, const ChuteOutputOptions& o) {
  for (;;) {
    try {
      return run_chute_once(e, o);
    } catch (const BlowUpError& blow_up) {
      if (e.config().dt_retries <= 0) throw;
      // A fresh run over the same base at half the time step: the run so far
      // is discarded (its outputs removed), the reason kept in the warnings.
      ChuteConfig c = e.config();
      c.dt /= 2.0;
      c.dt_retries -= 1;
      std::vector<std::string> retries;  // why each attempt so far was given up
      for (const auto& w : e.result().warnings)
        if (w.ends_with(retry_tag)) retries.push_back(w);  // kept in checkpoints too
      std::ostringstream note;
      note << "the run at dt = " << e.config().dt << " s blew up (" << blow_up.what()
           << "); rerun from the start at dt = " << c.dt << " s" << retry_tag;
      retries.push_back(note.str());
      clear_chute_outputs(o.dir);
      const double wall = e.result().wall_seconds;
      e = ChuteExperiment<Dim>(c, e.base());
      for (const auto& w : retries) e.add_warning(w);
      e.add_wall_seconds(wall);
    }
  }
}

template ChuteResult run_chute<2>(ChuteExperiment<2>&, const ChuteOutputOptions&);
template ChuteResult run_chute<3>(ChuteExperiment<3>&, const ChuteOutputOptions&);
template std::string chute_summary_json<2>(const ChuteExperiment<2>&, const ChuteResult&,
                                           const ChuteOutputOptions&, const std::vector<std::string>&);
template std::string chute_summary_json<3>(const ChuteExperiment<3>&, const ChuteResult&,
                                           const ChuteOutputOptions&, const std::vector<std::string>&);
template ChuteResult write_chute_results<2>(const ChuteExperiment<2>&, const ChuteOutputOptions&,
                                            const std::vector<std::string>&);
template ChuteResult write_chute_results<3>(const ChuteExperiment<3>&, const ChuteOutputOptions&,
                                            const std::vector<std::string>&);

}  // namespace dem
