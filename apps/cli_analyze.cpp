/** @file
 * @brief `analyze`: the chute measurements of a run made elsewhere (LAMMPS
 *  or LIGGGHTS dumps, this program's VTK series, MercuryDPM frames): its
 *  snapshots fed to the chute experiment's own record, steady-state search,
 *  measurement window and profiles (ChuteExperiment::replay), written as
 *  `chute` writes them.
 */
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/chute/analyze.hpp"
#include "options/base_file_options.hpp"
#include "apps/config_options.hpp"
#include "options/parse.hpp"
#include "apps/run.hpp"
#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"
#include "core/io/base_file.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/snapshot_series.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

/// Every option of `analyze`, bound to the values it sets.
template <int Dim>
struct AnalyzeCli {
  ChuteConfig c;
  std::string dumps, base_path, out_dir, flow_types_text;
  po::options_description opts, reading{"reading the base and the snapshots"};

  explicit AnalyzeCli(const std::string& program)
      : opts(program + " analyze: the chute measurements (steady state, v_xb/v_xs, profiles) of a run made "
                       "elsewhere, from its snapshots (docs/chute.md, 'analyze')") {
    auto add = opts.add_options();
    add("help,h", "this help");
    add("dump", po::value(&dumps), "the snapshots: a glob ('DIR/dump.*', quoted), one dump of several frames, "
                                   "or a .pvd collection of VTK files (chute.pvd)");
    add("base", po::value(&base_path), "the run's base (any base-file format, with the reading options; the "
                                       "snapshots must share its axes, origin and units, the base's selection "
                                       "options do not apply to them)");
    add("flow-types", po::value(&flow_types_text), "types of the flow particles in the snapshots, e.g. 1 (default: "
                                                   "those not 'fixed', or all when the snapshots hold one type)");
    add("contacts", po::value<std::string>(),
        "the run's pair contact forces beside the dumps, one file a dump, '*' its timestep (the columns of this "
        "project's LAMMPS deck: docs/chute.md, 'analyze'): the contact stress, mu and the basal traction");
    add("wall-contacts", po::value<std::string>(), "with --contacts: the flat wall's contact forces, '*' the timestep");
    add("basal-force", po::value<std::string>(),
        "the run's force on the base at every step, averaged over intervals (the file of this project's LAMMPS "
        "deck's 'fix basal ... ave/time': docs/chute.md, 'analyze'): the basal traction from it, not the dumps' contacts");
    add("tilt-time", po::value<double>(), "the time of the tilt, s (default: the first snapshot's); earlier "
                                          "snapshots are skipped");
    add("window", po::value<std::string>(), "T0,T1: average the snapshots from T0 to T1 (simulated s) instead of "
                                            "searching for a steady state");
    c.theta_deg = c.theta_for(Dim);
    add_chute_config_options(
        opts, c,
        {"dt", "theta", "g", "mu-flow", "e-flow", "mu-base", "e-base", "steady-window", "steady-tolerance",
         "measure-window", "kernel-width", "profile-spacing"},
        {{"dt", "the run's time step, s: a dump frame's time is its timestep times dt unless it has ITEM: TIME"},
         {"theta", "the run's inclination, degrees"},
         {"mu-flow", "the run's flow-flow friction (reported only)"},
         {"e-flow", "the run's flow-flow restitution (reported only)"},
         {"mu-base", "the run's flow-base friction (reported only)"},
         {"e-base", "the run's flow-base restitution (reported only)"}});
    auto more = opts.add_options();
    more("out", po::value(&out_dir), "output directory (required)");
    more("quiet", "no progress line");
    more("no-plots", "do not run gnuplot");
    add_base_file_options(reading);
    opts.add(reading);
  }
};

/// The job's snapshots (their times from --dt where they carry none, warned at the default step) and window.
template <int Dim>
void snapshots_of(const po::variables_map& vm, const AnalyzeCli<Dim>& cli, AnalyzeJob<Dim>& job) {
  job.snapshots = list_snapshots(cli.dumps, cli.c.dt);
  if (std::any_of(job.snapshots.begin(), job.snapshots.end(), [](const SnapshotRef& r) { return r.time_from_dt; }) &&
      vm["dt"].defaulted())  // a run's times from its step count: with the default step the paper's, maybe not the run's
    job.warnings.push_back("the dumps carry no ITEM: TIME: their times are the timestep times --dt = " +
                           number_text(cli.c.dt) +
                           " s (the default, the paper's step: give the run's own with --dt, or dumps with time)");
  if (vm.count("tilt-time")) job.tilt_time = vm["tilt-time"].as<double>();
  if (vm.count("window")) {
    std::vector<std::string_view> f;
    const std::string text = vm["window"].as<std::string>();
    split_fields(text, ',', f);
    double t0 = 0.0, t1 = 0.0;
    if (f.size() != 2 || !parse_double(f[0], t0) || !parse_double(f[1], t1))
      throw InputError("--window: expected T0,T1 (simulated seconds), got '" + text + "'");
    job.window = std::make_pair(t0, t1);
  }
  if (vm.count("wall-contacts") && !vm.count("contacts")) throw InputError("--wall-contacts needs --contacts");
  if (vm.count("contacts")) job.contacts = vm["contacts"].as<std::string>();
  if (vm.count("wall-contacts")) job.wall_contacts = vm["wall-contacts"].as<std::string>();
  if (vm.count("basal-force")) job.basal_force = vm["basal-force"].as<std::string>();
}

}  // namespace

template <int Dim>
int analyze_command(const std::string& program, const std::vector<std::string>& args) {
  AnalyzeCli<Dim> cli(program);
  const ChuteConfig& c = cli.c;
  po::variables_map vm;
  if (!parse_options(cli.opts, args, vm, base_file_help())) return 0;
  if (cli.dumps.empty()) throw InputError("--dump is required (the snapshots of the run)");
  if (cli.base_path.empty()) throw InputError("--base is required (the run's base)");
  if (cli.out_dir.empty()) throw InputError("--out DIR is required");
  if (!(c.theta_deg > 0.0 && c.theta_deg < 90.0))
    throw InputError("--theta must lie in (0, 90) degrees, got " + std::to_string(c.theta_deg));
  if (!(c.dt > 0.0)) throw InputError("--dt must be positive");
  AnalyzeJob<Dim> job;
  if (vm.count("flow-types"))
    for (int t : parse_int_list(cli.flow_types_text, "--flow-types")) job.flow_types.insert(t);
  // The base, and how its file maps to this project's frame.
  BaseFile<Dim> file = read_base_file<Dim>(cli.base_path, base_read_options(vm));
  if (!file.has_box)
    throw InputError(cli.base_path + ": no periodic box in the base file (a data file or dump has one)");
  job.config = c;
  job.base = std::move(file.base);
  job.frame = file.frame;
  job.warnings = file.source.warnings;
  snapshots_of(vm, cli, job);
  job.output.dir = cli.out_dir;
  job.output.plots = !vm.count("no-plots");
  job.dumps = cli.dumps;
  job.vertical = file.source.vertical + " (" + file.source.vertical_reason + ")";
  job.progress = !vm.count("quiet") && isatty(fileno(stderr));
  job.program = program + " analyze";
  analyze_snapshots(std::move(job));
  return 0;
}

template int analyze_command<2>(const std::string&, const std::vector<std::string>&);
template int analyze_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
