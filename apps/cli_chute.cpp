/** @file
 * @brief `chute`: a chute flow over a base, to a steady state and a
 *  measured slip ratio v_xb/v_xs.
 */
#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "options/base_file_options.hpp"
#include "apps/cli_output.hpp"
#include "options/engine_options.hpp"
#include "options/parse.hpp"
#include "apps/config_options.hpp"
#include "core/chute/lammps_engine.hpp"
#include "core/engine/threads.hpp"
#include "apps/resolve_base.hpp"
#include "apps/run.hpp"
#include "core/bases/base_checks.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/common/allocation.hpp"
#include "core/common/errors.hpp"
#include "core/io/checkpoint.hpp"
#include "core/chute/chute_output.hpp"
#include "core/chute/run_size.hpp"
#include "core/io/output_folder.hpp"
#include "core/io/output_lock.hpp"
#include "core/roughness/roughness.hpp"
#include "core/roughness/slip_class.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

/// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none.
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

/// SIGINT and SIGTERM end the run after the current sample, with a checkpoint.
void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

/// Every option that is part of the configuration (command line or --config
/// file): the base's, --phi, and ChuteConfig's table (chute_config_fields).
template <int Dim>
void add_config_options(po::options_description& opts, ChuteConfig& c, double& phi) {
  auto add = opts.add_options();
  add("phi", po::value(&phi), "size ratio Phi = d_p/d (sets d_p from the base's d; else --dp)");
  c.theta_deg = c.theta_for(Dim);  // --help shows the dimension's default
  add_chute_config_options(opts, c);
}

/// The effective configuration as a --config file: the base's options as
/// given, then every field of the table that belongs to this run.
template <int Dim>
void print_config(std::ostream& out, const po::variables_map& vm, const ChuteConfig& c) {
  out << "# dem" << Dim << "d chute: effective configuration (usable as --config FILE)\n";
  if (vm.count("base")) out << "base = " << vm["base"].as<std::string>() << "\n";
  print_base_file_options(out, vm);
  if (vm.count("length")) out << "length = " << vm["length"].as<double>() << "\n";
  if (vm.count("width")) out << "width = " << vm["width"].as<double>() << "\n";
  out.precision(12);
  if (vm.count("phi")) out << "phi = " << vm["phi"].as<double>() << "\n";
  if (vm.count("base-type")) {
    // The generator's parameters (every one, defaults included).
    out << "base-type = " << vm["base-type"].as<std::string>() << "\nbase-seed = "
        << vm["base-seed"].as<unsigned>() << "\n";
    options::print_generator_options<Dim>(out, vm);
  }
  print_chute_config(out, c);
}

/// Every option of `chute`, bound to the values it sets: described once,
/// for chute_command and for the check of the options a sweep passes on.
template <int Dim>
struct ChuteCli {
  ChuteConfig c;
  double phi = 0.0;
  int threads = 1;
  options::EngineOptions engine;
  std::string out_dir, restart_dir, config_file;
  po::options_description config_opts{"configuration (command line or --config file)"};
  po::options_description run_opts;

  explicit ChuteCli(const std::string& program)
      : run_opts(program + " chute: a chute flow over a base to a steady state, "
                           "and its slip ratio v_xb/v_xs (docs/chute.md)") {
    add_base_options<Dim>(config_opts);
    add_config_options<Dim>(config_opts, c, phi);
    auto add = run_opts.add_options();
    add("help,h", "this help");
    add("out", po::value(&out_dir), "output directory (required unless --print-config)");
    add("config", po::value(&config_file), "read options from this file (key = value lines)");
    add("print-config", "print the full effective configuration and exit");
    add("restart", po::value(&restart_dir), "continue the run whose checkpoint is in DIR (writes there unless --out)");
    add("threads", with_default(&threads), "OpenMP threads (restart bitwise at the same count)");
    add("set", po::value<int>(), "preset of the paper's Table I set N (data/presets/); options given win");
    add("protocol", po::value<std::string>(),
        "default | paper: a named set of options (data/protocols/NAME.cfg; options given win): paper, the base "
        "particles free to turn (--base-spin free), under which the 3D flows show the paper's findings "
        "(docs/paper-discrepancies.md)");
    add("quiet", "no progress line");
    add("no-plots", "do not run gnuplot");
    add("max-particles", with_default<double>(2e7),
        "refuse a run of more particles than this (about 600 B each; raise it for a large machine)");
    add("max-steps", with_default<double>(1e10), "refuse a run of more time steps than this");
    options::add_engine_options(run_opts, engine);
    run_opts.add(config_opts);
  }
};

}  // namespace

template <int Dim>
void check_chute_options(const std::string& program, const std::vector<std::string>& args) {
  ChuteCli<Dim> o(program);
  po::variables_map vm;
  store_command_line(o.run_opts, args, vm);
}

namespace {

/// What each run of chute_command prints at its end.
void report_run(const ChuteResult& r, const ChuteConfig& c, const ChuteOutputOptions& options, bool progress,
                const std::string& who) {
  if (progress) std::cerr << "\n";
  print_warnings(who, r.warnings);
  std::cout << "flow: " << to_string(r.state);
  if (r.state == FlowState::steady)
    std::cout << " after " << r.steady_time << " s; v_xb = " << r.measures.v_xb << " m/s, v_xs = " << r.measures.v_xs
              << " m/s, v_xb/v_xs = " << r.measures.ratio << ", flow height " << r.measures.height / c.dp << " d_p";
  std::cout << "\nrun time " << r.wall_seconds << " s, " << r.particle_steps_per_second
            << " particle-steps/s\noutputs in " << options.dir << " (summary.json, profile.csv, timeseries.csv"
            << (c.snapshot_interval > 0.0 ? ", chute.pvd for ParaView" : "") << (options.plots ? ", plots *.svg" : "")
            << ")\n";
}

/** A new run's options that the table does not check, checked before a base
 *  is generated (a pour takes up to a minute); the defaults that depend on
 *  another option. */
template <int Dim>
void complete_new_run_options(const po::variables_map& vm, ChuteCli<Dim>& cli) {
  ChuteConfig& c = cli.c;
  if (!vm.count("rolling-friction-base")) c.rolling_base = c.rolling_flow;
  // The range is the table's (ChuteConfig::validate); 0 there is "unset", not an angle a user gives.
  if (vm.count("theta") && c.theta_deg == 0.0) throw InputError("--theta must lie in (0, 90) degrees, got 0");
  if (vm.count("phi") && !(cli.phi > 0.0 && std::isfinite(cli.phi)))
    throw InputError("--phi must be positive, got " + std::to_string(cli.phi));
  if (!vm.count("print-config") && cli.out_dir.empty()) throw InputError("--out DIR is required");
}

/// What a new run prints before it starts: its base, its flow, the warnings so far.
template <int Dim>
void announce_run(const std::string& program, const ChuteExperiment<Dim>& e, const BaseSummary& base,
                  const std::vector<std::string>& warnings) {
  std::cout << "base: " << e.base().origin << ", " << e.base().n_particles() << " particles, Phi = " << base.phi
            << ", R_a = " << base.ra << ", R_p = " << base.rp << ", predicted " << base.predicted_class
            << "\nflow: " << e.result().n_flow << " particles of d_p = " << e.config().dp
            << " m, theta = " << e.config().theta_deg << " deg\n";
  print_warnings(program + " chute", warnings);
}

/** `--restart DIR`: the run continues with the settings saved in its
 *  checkpoint (any other setting given would be ignored, so it is refused),
 *  into DIR or --out. */
template <int Dim>
void restart_run(const std::string& program, const ChuteCli<Dim>& cli, const po::variables_map& vm,
                 ChuteOutputOptions options, bool progress) {
  for (const auto& [name, value] : vm)
    if (!value.defaulted() && name != "restart" && name != "out" && name != "threads" && name != "quiet" &&
        name != "no-plots")
      throw InputError("--" + name + " cannot be given with --restart: the run continues with the settings saved in " +
                       checkpoint_path(cli.restart_dir) + " (only --out, --threads, --quiet and --no-plots may be)");
  options.dir = cli.out_dir.empty() ? cli.restart_dir : cli.out_dir;
  claim_output_folder(options.dir, "chute", program);
  const OutputLock lock(options.dir);
  std::uint32_t version = 0;
  const std::string payload = read_checkpoint(checkpoint_path(cli.restart_dir), Dim, &version);
  ChuteExperiment<Dim> e = ChuteExperiment<Dim>::load(payload, version);
  // The roughness of the saved base, for the summary, and the base's
  // warnings again (trapping voids, ...), as the first run printed them.
  std::vector<std::string> warnings;
  Base<Dim> base = e.base();
  const double d = base.particles.empty() ? e.config().dp : check_base(base, true, warnings);
  options.base = summarize_base(base, d, e.config().dp / d, warnings);
  print_warnings(program + " chute", warnings);
  if (options.dir != cli.restart_dir) copy_restart_outputs(cli.restart_dir, options.dir);
  print_warning(program + " chute", lock.warning());
  report_run(run_chute(e, options), e.config(), options, progress, program + " chute");
}

/** The base of a new run, its d, then d_p (from --phi) and the box in d_p:
 *  a generated base (--base-type) is made for d_p and Phi, in the box of
 *  --length/--width; a file or the example gives d, and d_p = Phi d.
 *  @return d, the base particles' diameter. */
template <int Dim>
double run_base(const po::variables_map& vm, ChuteCli<Dim>& cli, Base<Dim>& base, std::vector<std::string>& warnings) {
  ChuteConfig& c = cli.c;
  const bool generated = vm.count("base-type") > 0, by_phi = vm.count("phi") > 0;
  base = resolve_base<Dim>(vm, warnings, c.dp, by_phi ? cli.phi : 0.0);
  std::vector<std::string> repeated;  // check_base below reports them once
  double d = base.particles.empty() ? c.dp / (by_phi ? cli.phi : 1.0) : base_diameter(base, true, repeated);
  if (by_phi && !generated) c.dp = cli.phi * d;
  if (!generated) fit_base_to_box<Dim>(base, vm, c.dp, warnings);
  if (!base.particles.empty()) d = check_base(base, true, warnings);
  return d;
}

/// --config FILE, then --protocol's and --set's files: a preset is a config
/// file stored last, so that what the command line or --config gave wins
/// (Boost keeps the first value stored).
template <int Dim>
void store_config_files(po::variables_map& vm, const po::options_description& config_opts) {
  if (vm.count("config")) store_config_file(vm["config"].as<std::string>(), config_opts, vm);
  if (vm.count("protocol")) store_config_file(protocol_path(vm["protocol"].as<std::string>()), config_opts, vm);
  if (vm.count("set")) store_config_file(preset_path(Dim, vm["set"].as<int>()), config_opts, vm);
}

}  // namespace

template <int Dim>
int chute_command(const std::string& program, const std::vector<std::string>& args) {
  ChuteCli<Dim> cli(program);
  ChuteConfig& c = cli.c;
  po::variables_map vm;
  if (!parse_options(cli.run_opts, args, vm, "", [&] { store_config_files<Dim>(vm, cli.config_opts); })) return 0;
  ChuteOutputOptions options;
  options.threads = cli.threads;
  options.thread_placement = use_threads(cli.threads);
  options.plots = !vm.count("no-plots");
  const bool progress = !vm.count("quiet") && isatty(fileno(stderr));
  if (progress) options.progress = [](const std::string& line) { std::cerr << "\r\033[K" << line << std::flush; };
  catch_stop_signals();
  options.stop_signal = [] { return static_cast<int>(stop_signal); };
  if (vm.count("restart")) {
    restart_run<Dim>(program, cli, vm, options, progress);
    return 0;
  }

  complete_new_run_options(vm, cli);
  std::vector<std::string> warnings;
  Base<Dim> base;
  // A generated base does not change d_p: not poured for --print-config.
  const double d = vm.count("base-type") && vm.count("print-config") ? 0.0 : run_base<Dim>(vm, cli, base, warnings);
  c.validate();
  if (vm.count("print-config")) {
    print_config<Dim>(std::cout, vm, c);
    return 0;
  }
  options.base = summarize_base(base, d, c.dp / d, warnings);
  const LammpsRun lammps = options::lammps_run(vm, cli.engine, c);
  const RunSize size = chute_run_size(c, base);
  check_run_size(size, vm["max-particles"].as<double>(), vm["max-steps"].as<double>());
  if (!vm.count("quiet"))
    std::cerr << program << " chute: " << size.text() << ": at most about " << run_time_bound(size, cli.threads)
              << " here\n";
  ChuteExperiment<Dim> e(c, base);  // validates everything before anything is written
  options.dir = cli.out_dir;
  claim_output_folder(cli.out_dir, "chute", program);
  const OutputLock lock(cli.out_dir);
  // Said here, not kept in the summary: a run resumed after a kill ends as the unbroken run.
  print_warning(program + " chute", lock.warning());
  announce_run(program, e, options.base, warnings);
  if (cli.engine.on_lammps()) {
    for (const auto& w : warnings) e.add_warning(w);
    run_on_lammps(e, lammps, options, program + " chute", progress);
    return 0;
  }
  report_run(allocating("the run's particles, neighbour lists and contacts",
                        static_cast<double>(e.result().n_flow + base.n_particles()), RunSize::bytes_per_particle,
                        Dim == 3 ? "--height, --length, --width, --phi" : "--height, --length, --phi",
                        [&] { return run_chute(e, options); }),
             c, options, progress, program + " chute");
  return 0;
}

template void check_chute_options<2>(const std::string&, const std::vector<std::string>&);
template void check_chute_options<3>(const std::string&, const std::vector<std::string>&);
template int chute_command<2>(const std::string&, const std::vector<std::string>&);
template int chute_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
