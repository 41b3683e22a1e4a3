/** @file
 * @brief `analyze`: the chute measurements of a run made elsewhere (LAMMPS
 *  or LIGGGHTS dumps, this program's VTK series, MercuryDPM frames): its
 *  snapshots fed to the chute experiment's own record, steady-state search,
 *  measurement window and profiles (ChuteExperiment::replay), written as
 *  `chute` writes them.
 */
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "apps/base_file_options.hpp"
#include "apps/cli_parse.hpp"
#include "apps/resolve_base.hpp"
#include "apps/run.hpp"
#include "core/bases/base_checks.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_file.hpp"
#include "core/io/chute_output.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/snapshot_series.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

std::vector<int> parse_types(const std::string& text, const char* option) {
  std::vector<std::string_view> fields;
  split_fields(text, ',', fields);
  std::vector<int> out;
  for (const auto f : fields) {
    long long t = 0;
    if (!parse_integer(f, t)) throw InputError(std::string(option) + ": '" + std::string(f) + "' is not an integer");
    out.push_back(static_cast<int>(t));
  }
  return out;
}

/// The flow particles of a snapshot in the base's frame.
template <int Dim>
typename ChuteExperiment<Dim>::Snapshot flow_snapshot(const ParticleTable& t, double time, const FileFrame& frame,
                                                     const std::set<int>& flow_types) {
  typename ChuteExperiment<Dim>::Snapshot s;
  s.time = time;
  if (t.velocity.empty())
    throw InputError(t.path + ": no velocities (a dump needs the columns vx vy vz; a VTK file a 'velocity' array)");
  if (!flow_types.empty() && t.type.empty()) throw InputError("--flow-types: " + t.path + " has no type column");
  if (flow_types.empty() && t.fixed.empty() && !t.type.empty()) {
    const std::set<int> present(t.type.begin(), t.type.end());
    if (present.size() > 1)
      throw InputError(t.path + ": particles of several types and no 'fixed' column: say which are the flow with "
                                "--flow-types (the base comes from --base)");
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t.fixed.empty() && t.fixed[i]) continue;
    if (!flow_types.empty() && !flow_types.count(t.type[i])) continue;
    s.x.push_back(frame.position<Dim>(t.position[i]));
    s.v.push_back(frame.vector<Dim>(t.velocity[i]));
    s.d.push_back(t.diameter[i] * frame.scale);
    if (!t.omega.empty()) {
      const auto& w = t.omega[i];
      if constexpr (Dim == 2) s.w.push_back(w[3 - frame.vertical - frame.streamwise]);
      else s.w.push_back(typename DimTraits<3>::Omega(w[frame.streamwise], w[frame.vertical], w[frame.spanwise]));
    }
  }
  return s;
}

}  // namespace

template <int Dim>
int analyze_command(const std::string& program, const std::vector<std::string>& args) {
  ChuteConfig c;
  std::string dumps, base_path, out_dir, flow_types_text;
  double tilt_time = 0.0;
  po::options_description opts(program + " analyze: the chute measurements (steady state, v_xb/v_xs, profiles) "
                                         "of a run made elsewhere, from its snapshots (README, 'analyze')");
  auto add = opts.add_options();
  add("help,h", "this help");
  add("dump", po::value(&dumps), "the snapshots: a glob ('DIR/dump.*', quoted), one dump of several frames, "
                                 "or a .pvd collection of VTK files (chute.pvd)");
  add("base", po::value(&base_path), "the run's base (any base-file format; the reading options apply to it and "
                                     "to the snapshots, which must share its axes and units)");
  add("flow-types", po::value(&flow_types_text), "types of the flow particles in the snapshots, e.g. 1 (default: "
                                                 "those not 'fixed', or all when the snapshots hold one type)");
  add("tilt-time", po::value(&tilt_time), "the time of the tilt, s (default: the first snapshot's); earlier "
                                          "snapshots are skipped");
  add("window", po::value<std::string>(), "T0,T1: average the snapshots from T0 to T1 (simulated s) instead of "
                                          "searching for a steady state");
  add("dt", po::value(&c.dt)->default_value(c.dt), "the run's time step, s: a dump frame's time is its timestep "
                                                   "times dt unless it has ITEM: TIME");
  add("theta", po::value(&c.theta_deg)->default_value(Dim == 3 ? 30.0 : 25.0), "the run's inclination, degrees");
  add("g", po::value(&c.g)->default_value(c.g), "gravity, m/s^2");
  add("mu-flow", po::value(&c.mu_flow)->default_value(c.mu_flow), "the run's flow-flow friction (reported only)");
  add("e-flow", po::value(&c.e_flow)->default_value(c.e_flow), "the run's flow-flow restitution (reported only)");
  add("mu-base", po::value(&c.mu_base)->default_value(c.mu_base), "the run's flow-base friction (reported only)");
  add("e-base", po::value(&c.e_base)->default_value(c.e_base), "the run's flow-base restitution (reported only)");
  add("steady-window", po::value(&c.steady_window)->default_value(c.steady_window), "steady-state window, in sqrt(d_p/g)");
  add("steady-tolerance", po::value(&c.steady_tolerance)->default_value(c.steady_tolerance),
      "relative change of kinetic energy and flow rate allowed over the window");
  add("measure-window", po::value(&c.measure_window)->default_value(c.measure_window),
      "averaging window once steady, in sqrt(d_p/g)");
  add("kernel-width", po::value(&c.kernel_width)->default_value(c.kernel_width), "coarse-graining width, in d_p");
  add("profile-spacing", po::value(&c.profile_spacing)->default_value(c.profile_spacing), "profile grid spacing, in d_p");
  add("out", po::value(&out_dir), "output directory (required)");
  add("quiet", "no progress line");
  add("no-plots", "do not run gnuplot");
  po::options_description reading("reading the base and the snapshots");
  add_base_file_options(reading);
  opts.add(reading);
  po::variables_map vm;
  if (!parse_options(opts, args, vm, base_file_help())) return 0;
  if (dumps.empty()) throw InputError("--dump is required (the snapshots of the run)");
  if (base_path.empty()) throw InputError("--base is required (the run's base)");
  if (out_dir.empty()) throw InputError("--out DIR is required");
  if (!(c.theta_deg > 0.0 && c.theta_deg < 90.0))
    throw InputError("--theta must lie in (0, 90) degrees, got " + std::to_string(c.theta_deg));
  if (!(c.dt > 0.0)) throw InputError("--dt must be positive");
  std::set<int> flow_types;
  if (vm.count("flow-types"))
    for (int t : parse_types(flow_types_text, "--flow-types")) flow_types.insert(t);

  // The base, and how its file maps to this project's frame.
  const BaseReadOptions reading_options = base_read_options(vm);
  BaseFile<Dim> file = read_base_file<Dim>(base_path, reading_options);
  if (!file.has_box) throw InputError(base_path + ": no periodic box in the base file (a data file or dump has one)");
  std::vector<std::string> warnings = file.source.warnings;
  Base<Dim> base = file.base;
  const double d = base.particles.empty() ? 0.0 : check_base(base, true, warnings);

  // The snapshots after the tilt.
  std::vector<SnapshotRef> refs = list_snapshots(dumps, c.dt);
  if (!vm.count("tilt-time")) tilt_time = refs.front().time;
  std::erase_if(refs, [&](const SnapshotRef& r) { return r.time < tilt_time * (1.0 - 1e-12) - 1e-15; });
  if (refs.size() < 2)
    throw InputError("--dump '" + dumps + "': " + std::to_string(refs.size()) + " snapshot(s) at or after the tilt (t = " +
                     std::to_string(tilt_time) + " s): a steady state needs a series");
  c.max_time = refs.back().time - tilt_time;

  // d_p from the flow particles of the first snapshot.
  std::optional<typename ChuteExperiment<Dim>::Snapshot> first;
  for_each_snapshot({refs.front()}, [&](ParticleTable& t, double time) {
    first = flow_snapshot<Dim>(t, time, file.frame, flow_types);
  });
  if (first->x.empty()) throw InputError(refs.front().path + ": no flow particle in the first snapshot");
  double sum = 0.0, lo = first->d.front(), hi = lo;
  for (double x : first->d) sum += x, lo = std::min(lo, x), hi = std::max(hi, x);
  c.dp = sum / static_cast<double>(first->d.size());
  if (hi - lo > 1e-6 * c.dp) {
    std::ostringstream msg;
    msg << "the flow particles are polydisperse (" << lo << " to " << hi << " m): d_p is their mean, " << c.dp << " m";
    warnings.push_back(msg.str());
  }
  c.validate();

  ChuteOutputOptions options;
  options.dir = out_dir;
  options.plots = !vm.count("no-plots");
  options.base = summarize_base(base, base.particles.empty() ? c.dp : d, base.particles.empty() ? 1.0 : c.dp / d, warnings);
  ReplaySource source;
  source.dumps = dumps;
  source.format = to_string(refs.front().format);
  source.first_time = refs.front().time;
  source.last_time = refs.back().time;
  source.vertical = file.source.vertical + " (" + file.source.vertical_reason + ")";
  ChuteExperiment<Dim> e = ChuteExperiment<Dim>::replay(c, base, tilt_time);
  if (vm.count("window")) {
    std::vector<std::string_view> f;
    const std::string text = vm["window"].as<std::string>();
    split_fields(text, ',', f);
    double t0 = 0.0, t1 = 0.0;
    if (f.size() != 2 || !parse_double(f[0], t0) || !parse_double(f[1], t1))
      throw InputError("--window: expected T0,T1 (simulated seconds), got '" + text + "'");
    e.set_replay_window(t0, t1);
  }
  for (const auto& w : warnings) e.add_warning(w);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw IoError(out_dir + ": cannot create the output directory: " + ec.message());
  for (const std::string& f : chute_output_files) {
    if (std::filesystem::exists(std::filesystem::path(out_dir) / f)) {
      for (const std::string& g : chute_output_files) std::filesystem::remove_all(std::filesystem::path(out_dir) / g, ec);
      e.add_warning(out_dir + " held the outputs of an earlier run: removed");
      break;
    }
  }
  std::cout << "base: " << base.origin << ", " << base.n_particles() << " particles, Phi = " << options.base.phi
            << ", R_a = " << options.base.ra << ", predicted " << options.base.predicted_class << "\nsnapshots: "
            << refs.size() << " from t = " << refs.front().time << " to " << refs.back().time << " s, "
            << first->x.size() << " flow particles of d_p = " << c.dp << " m\n";
  const bool progress = !vm.count("quiet") && isatty(fileno(stderr));
  std::size_t k = 0;
  for_each_snapshot(refs, [&](ParticleTable& t, double time) {
    if (e.done()) return;
    e.observe(flow_snapshot<Dim>(t, time, file.frame, flow_types));
    ++k;
    source.frames = k;
    if (progress)
      std::cerr << "\r\033[Ksnapshot " << k << " of " << refs.size() << ", t = " << time << " s, " << to_string(e.phase())
                << std::flush;
  });
  if (progress) std::cerr << "\n";
  e.finish_replay();
  options.replay = source;
  const ChuteResult r = write_chute_results(e, options, analyze_output_files);
  for (const auto& w : r.warnings) std::cerr << program << " analyze: warning: " << w << "\n";
  std::cout << "flow: " << to_string(r.state);
  if (r.state == FlowState::steady)
    std::cout << " after " << r.steady_time << " s; v_xb = " << r.measures.v_xb << " m/s, v_xs = " << r.measures.v_xs
              << " m/s, v_xb/v_xs = " << r.measures.ratio << " +- " << r.ratio_error << ", flow height "
              << r.measures.height / c.dp << " d_p";
  std::cout << "\n" << k << " snapshots analysed, every " << e.sampled_every() << " s\noutputs in " << out_dir
            << " (summary.json, profile.csv, timeseries.csv, plots *.svg)\n";
  return 0;
}

template int analyze_command<2>(const std::string&, const std::vector<std::string>&);
template int analyze_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
