/** @file
 * @brief `sweep`: a Table I set's parameter list (and several seeds) as
 *  `chute` runs, several at once, resumable, collected into results.csv and
 *  the paper's figures.
 *
 * The options parsed and checked here; the running, resuming and emitting
 * in core/chute/sweep_runner.hpp (each case this program run as `chute`).
 */
#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <optional>
#include <thread>

#include "apps/resolve_base.hpp"
#include "apps/run.hpp"
#include "core/chute/sweep_plan.hpp"
#include "core/chute/sweep_runner.hpp"
#include "core/common/errors.hpp"
#include "options/parse.hpp"
#include "options/sweep_options.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

using options::SweepOptions;

po::options_description sweep_options(const std::string& program, SweepOptions& o) {
  po::options_description opts(
      program + " sweep: a Table I set's parameter list as chute runs, several at once, resumable; "
                "results.csv and figures. Options it does not know go to every chute run.");
  opts.add_options()("help,h", "this help");
  options::add_option_rows(opts, options::sweep_option_rows(), o);
  return opts;
}

/** The options going on to every case, checked before anything is written
 *  (a typo would fail every case, and the folder would then hold a sweep
 *  of other options). */
template <int Dim>
void check_passthrough(const std::string& program, const std::vector<std::string>& passthrough) {
  for (const char* own : {"--out", "--restart", "--set", "--seed", "--base-seed", "--config"})
    for (const auto& a : passthrough)
      if (a == own || a.rfind(std::string(own) + "=", 0) == 0)
        throw InputError(std::string(own) + " is set by the sweep for each case; remove it");
  try {
    check_chute_options<Dim>(program, passthrough);
  } catch (const po::error& e) {
    bool risky = false;
    for (const auto& a : passthrough) risky = risky || a.find('%') != std::string::npos;
    throw InputError("an option passed on to chute: " + option_error_text(e, risky) + " (see '" + program +
                     " chute --help' and '" + program + " sweep --help')");
  }
}

/// The set's cases times the axes and seeds asked for, those of --only.
std::vector<SweepCase> sweep_cases(int dim, const SweepOptions& o) {
  std::vector<SweepAxis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_sweep_axis(v));
  std::vector<SweepCase> cases =
      plan_sweep(read_sweep_definition(preset_path(dim, o.set)), axes, parse_sweep_seeds(o.seeds));
  if (o.only.empty()) return cases;
  std::erase_if(cases, [&](const SweepCase& c) {
    return std::none_of(o.only.begin(), o.only.end(), [&](const auto& s) { return c.name.find(s) != std::string::npos; });
  });
  if (cases.empty()) throw InputError("--only: no case of set " + std::to_string(o.set) + " matches");
  return cases;
}

}  // namespace

template <int Dim>
int sweep_command(const std::string& program, const std::vector<std::string>& args) {
  SweepOptions o;
  const po::options_description opts = sweep_options(program, o);
  po::variables_map vm;
  const auto parsed = parse_options(opts, args, vm, "", {}, true);
  if (!parsed) return 0;
  const std::vector<std::string> passthrough = po::collect_unrecognized(parsed->options, po::include_positional);
  options::check_option_rows(vm, options::sweep_option_rows(), o);
  check_passthrough<Dim>(program, passthrough);
  if (!vm.count("set")) throw InputError("--set N is required (the Table I set to sweep)");
  const std::vector<SweepCase> cases = sweep_cases(Dim, o);
  if (o.list) {
    for (const auto& c : cases) {
      std::cout << c.name << ": chute --set " << o.set;
      for (const auto& a : c.args) std::cout << ' ' << a;
      std::cout << "\n";
    }
    std::cout << cases.size() << " cases\n";
    return 0;
  }
  if (o.out_dir.empty()) throw InputError("--out DIR is required");
  const SweepRun run{program, "/proc/self/exe", Dim, o.set, cases, passthrough, o.out_dir, o.collect};
  if (o.emit.empty()) {
    const int jobs = vm.count("jobs") ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return run_sweep(run, jobs, std::cout, std::cerr);
  }
  emit_sweep(run, o.emit == "slurm" ? std::optional(o.slurm(vm)) : std::nullopt, std::cout);
  return 0;
}

template int sweep_command<2>(const std::string&, const std::vector<std::string>&);
template int sweep_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
