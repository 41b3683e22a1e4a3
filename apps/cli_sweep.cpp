/** @file
 * @brief `sweep`: a Table I set's parameter list (and several seeds) as
 *  `chute` runs, several at once, resumable, collected into results.csv and
 *  the paper's figures.
 *
 * Each case is this program run as `chute` in its own process and directory
 * (`DIR/cases/NAME`), so cases run in parallel on the cores, a failed case
 * does not stop the others, and a sweep killed at any moment resumes: a
 * case with a summary is done, one with only a checkpoint is restarted.
 */
#include <signal.h>
#include <sys/wait.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <limits>
#include <sstream>
#include <thread>

#include "apps/cli_output.hpp"
#include "options/parse.hpp"
#include "apps/resolve_base.hpp"
#include "apps/run.hpp"
#include "core/chute/sweep_plan.hpp"
#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/output_folder.hpp"
#include "core/io/output_lock.hpp"
#include "core/chute/sweep_results.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace dem::apps {

namespace {

std::vector<unsigned> parse_seeds(const std::string& text) {
  std::vector<unsigned> seeds;
  std::stringstream in(text);
  for (std::string s; std::getline(in, s, ',');) {
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // std::stoul reads "-1" as 2^64 - 1: a sign is refused, as a seed past 32 bits is.
    if (s.empty() || used != s.size() || s.find_first_of("+-") != std::string::npos ||
        v > std::numeric_limits<unsigned>::max())
      throw InputError("--seeds: '" + s + "' is not a seed (non-negative integers below 2^32, e.g. 1,2,3)");
    seeds.push_back(static_cast<unsigned>(v));
  }
  return seeds;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) {
    if (!s.empty()) s += ' ';
    s += a;
  }
  return s;
}

/** Starts `exe args...` with stdout and stderr into `log`; returns its pid.
 *  The case stays in the sweep's process group (a terminal's Ctrl-C, or
 *  `kill -- -PGID`, stops them all), and is sent SIGTERM when the sweep dies
 *  in any way, SIGKILL included: it writes its checkpoint and ends, never
 *  left running beside the resumed sweep. */
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw IoError("sweep: cannot start a process");
  if (pid == 0) {
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(143);  // the sweep already gone
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) _exit(1);
    dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

/// The signal that asked the sweep to stop, 0 while none.
volatile std::sig_atomic_t sweep_stop = 0;
extern "C" void on_sweep_signal(int sig) { sweep_stop = sig; }

/// A shell word, quoted when it needs it.
std::string quoted(const std::string& w) {
  if (!w.empty() && w.find_first_of(" \t'\"$`\\*?[]{}()<>|&;#~!") == std::string::npos) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Of the options passed through to the cases, those a restart accepts (it
/// takes the others from the checkpoint): --no-plots and --threads.
std::vector<std::string> restart_options(const std::vector<std::string>& passthrough) {
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < passthrough.size(); ++k) {
    const std::string& a = passthrough[k];
    if (a == "--no-plots" || a.starts_with("--threads=")) kept.push_back(a);
    else if (a == "--threads" && k + 1 < passthrough.size()) kept.insert(kept.end(), {a, passthrough[k + 1]});
  }
  return kept;
}

/// The cases' --threads (either form; 1 when not given): the CPUs a task needs.
int case_threads(const std::vector<std::string>& passthrough) {
  int threads = 1;
  for (std::size_t k = 0; k < passthrough.size(); ++k) {
    const std::string& a = passthrough[k];
    if (a.starts_with("--threads=")) threads = std::atoi(a.c_str() + std::strlen("--threads="));
    else if (a == "--threads" && k + 1 < passthrough.size()) threads = std::atoi(passthrough[k + 1].c_str());
  }
  return std::max(1, threads);
}

/** `sweep --emit`: the cases as commands for elsewhere (a cluster, a pool of
 *  machines), each resumable: done when it has a summary, restarted from its
 *  checkpoint when it has one, else run. */
int emit_sweep(const std::string& program, int set, const std::vector<SweepCase>& cases,
               const std::vector<std::string>& passthrough, const std::string& out_dir,
               const po::variables_map& vm) {
  const std::string mode = vm["emit"].as<std::string>();
  if (mode != "commands" && mode != "slurm") throw InputError("--emit: expected commands or slurm, got '" + mode + "'");
  std::error_code ec;
  claim_output_folder(out_dir, "sweep", program);
  const fs::path root = fs::canonical(out_dir);
  const std::string exe = fs::canonical("/proc/self/exe").string();
  std::ostringstream lines;
  for (const auto& c : cases) {
    const fs::path dir = root / "cases" / c.name;
    std::vector<std::string> argv{program, "chute", "--set", std::to_string(set)};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const std::string case_command = joined(argv);  // the case, without the options passed through
    argv.insert(argv.end(), passthrough.begin(), passthrough.end());
    const std::string command = joined(argv);
    const fs::path args_file = dir / "command.txt";
    if (fs::exists(args_file)) {
      std::ifstream in(args_file);
      std::string before;
      std::getline(in, before);
      // --collect reads a case run with any options passed through (the
      // summary records them); running it again takes the same ones.
      const bool same_case = before == case_command || before.starts_with(case_command + " ");
      if (before != command && !(vm.count("collect") && same_case))
        throw InputError(out_dir + " holds another sweep: case " + c.name + " was run as '" + before + "', now '" +
                         command + "'; use another --out");
    }
    fs::create_directories(dir);
    std::ofstream(args_file) << command << "\n";
    auto word = [](std::string& line, const std::string& w) {
      line += ' ';
      line += quoted(w);
    };
    std::string run = quoted(exe);
    word(run, "chute");
    word(run, "--set");
    word(run, std::to_string(set));
    for (const auto& a : c.args) word(run, a);
    for (const auto& a : passthrough) word(run, a);
    std::string restart = quoted(exe);
    word(restart, "chute");
    word(restart, "--restart");
    word(restart, dir.string());
    for (const auto& a : restart_options(passthrough)) word(restart, a);
    const std::string d = quoted(dir.string());
    const bool quiet = std::find(passthrough.begin(), passthrough.end(), "--quiet") != passthrough.end();
    const std::string q = quiet ? "" : " --quiet";
    lines << "if [ -s " << d << "/summary.json ]; then :; elif [ -s " << d << "/checkpoint.bin ]; then " << restart
          << (std::ranges::count(restart_options(passthrough), std::string("--quiet")) ? "" : " --quiet") << " > " << d
          << "/log.txt 2>&1; else " << run << " --out " << d << q << " > " << d << "/log.txt 2>&1; fi\n";
  }
  const std::string cases_file = (root / "cases.txt").string();
  if (fs::exists(cases_file)) {  // another sweep's list is not replaced (the same one is: written again)
    std::ifstream in(cases_file);
    std::stringstream before;
    before << in.rdbuf();
    if (before.str() != lines.str())
      throw InputError(cases_file + " lists another sweep's cases (or this one's with other cases): use another "
                       "--out, or remove it to replace it");
  }
  write_atomically(cases_file, [&](std::ostream& out) { out << lines.str(); });
  std::cout << program << " sweep: " << cases.size() << " cases written to " << cases_file
            << " (one resumable command a line: e.g. xargs -P 4 -I{} sh -c {} < " << cases_file << ")\n";
  if (mode == "slurm") {
    int cpus = case_threads(passthrough);
    if (vm.count("slurm-cpus")) cpus = vm["slurm-cpus"].as<int>();
    if (cpus < 1) throw InputError("--slurm-cpus must be at least 1");
    const int at_once = vm["slurm-array-max"].as<int>();
    if (at_once < 1) throw InputError("--slurm-array-max must be at least 1");
    const std::string sbatch = (root / "sweep.sbatch").string();
    write_atomically(sbatch, [&](std::ostream& out) {
      out << "#!/bin/bash\n# The cases of " << cases_file << " as a Slurm job array (written by " << program
          << " sweep --emit slurm).\n#   sbatch " << sbatch << "\n# Then: the same sweep command with --collect.\n"
          << "#SBATCH --job-name=dem-sweep-set" << set << "\n#SBATCH --array=1-" << cases.size() << "%" << at_once
          << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << cpus << "\n#SBATCH --time="
          << vm["slurm-time"].as<std::string>() << "\n#SBATCH --mem=" << vm["slurm-mem"].as<std::string>()
          << "\n#SBATCH --output=" << (root / "slurm-%A_%a.out").string() << "\n";
      if (vm.count("slurm-partition")) out << "#SBATCH --partition=" << vm["slurm-partition"].as<std::string>() << "\n";
      if (vm.count("slurm-account")) out << "#SBATCH --account=" << vm["slurm-account"].as<std::string>() << "\n";
      out << "set -eu\nexport OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << cpus << "}\n"
          << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << quoted(cases_file) << ")\n"
          << "[ -n \"$line\" ] || { echo \"no case ${SLURM_ARRAY_TASK_ID} in " << cases_file << "\" >&2; exit 2; }\n"
          << "sh -c \"$line\"\n";
    });
    std::cout << "Slurm job array: " << sbatch << " (sbatch it; " << cases.size() << " tasks, " << at_once
              << " at once)\n";
  }
  std::cout << "then: " << program << " sweep --set " << set << " ... --out " << out_dir
            << " --collect (results.csv and the figures)\n";
  return 0;
}

}  // namespace

template <int Dim>
int sweep_command(const std::string& program, const std::vector<std::string>& args) {
  int set = 0, jobs = 0;
  std::string out_dir, seeds_text = "1";
  std::vector<std::string> vary;
  po::options_description opts(
      program + " sweep: a Table I set's parameter list as chute runs, several at once, resumable; "
                "results.csv and figures. Options it does not know go to every chute run.");
  auto add = opts.add_options();
  add("help,h", "this help");
  add("set", po::value(&set), "the Table I set (data/presets: its parameter list, '#@' lines)");
  add("vary", po::value(&vary)->composing(),
      "NAME=V1,V2,...: vary a chute option (replaces the set's axis of that name; repeatable)");
  add("seeds", with_default(&seeds_text), "seeds of every case (insertion and base)");
  add("jobs", po::value(&jobs), "cases at once (default: the number of cores)");
  add("out", po::value(&out_dir), "sweep directory: cases/NAME/, results.csv, figures");
  add("only", po::value<std::vector<std::string>>()->composing(),
      "run only the cases whose name contains this (repeatable: any of them)");
  add("list", "print the cases and exit");
  add("collect", "run nothing: write results.csv and the figures from the cases already in --out");
  add("emit", po::value<std::string>(),
      "commands|slurm: run nothing, write --out/cases.txt (one resumable command a case; run them anywhere, "
      "e.g. xargs -P 4 -I{} sh -c {} < cases.txt) and, for slurm, --out/sweep.sbatch (a job array over them); "
      "then the same sweep with --collect");
  add("slurm-array-max", po::value<int>()->default_value(16), "slurm: array tasks at once (--array=1-N%M)");
  add("slurm-time", po::value<std::string>()->default_value("24:00:00"), "slurm: time limit of a case");
  add("slurm-cpus", po::value<int>(), "slurm: cpus per case (default: the cases' --threads, else 1)");
  add("slurm-mem", po::value<std::string>()->default_value("4G"), "slurm: memory of a case");
  add("slurm-partition", po::value<std::string>(), "slurm: the partition");
  add("slurm-account", po::value<std::string>(), "slurm: the account");
  po::variables_map vm;
  const auto parsed = parse_options(opts, args, vm, "", {}, true);
  if (!parsed) return 0;
  const std::vector<std::string> passthrough = po::collect_unrecognized(parsed->options, po::include_positional);
  for (const char* own : {"--out", "--restart", "--set", "--seed", "--base-seed", "--config"})
    for (const auto& a : passthrough)
      if (a == own || a.rfind(std::string(own) + "=", 0) == 0)
        throw InputError(std::string(own) + " is set by the sweep for each case; remove it");
  if (!vm.count("set")) throw InputError("--set N is required (the Table I set to sweep)");
  // What goes on to every case must be chute's: checked before anything
  // is written (a typo would fail every case, and the folder would then
  // hold a sweep of other options).
  try {
    check_chute_options<Dim>(program, passthrough);
  } catch (const po::error& e) {
    bool risky = false;
    for (const auto& a : passthrough) risky = risky || a.find('%') != std::string::npos;
    throw InputError("an option passed on to chute: " + option_error_text(e, risky) + " (see '" + program +
                     " chute --help' and '" + program + " sweep --help')");
  }
  const std::string preset = preset_path(Dim, set);
  std::vector<SweepAxis> axes;
  for (const auto& v : vary) axes.push_back(parse_sweep_axis(v));
  std::vector<SweepCase> cases = plan_sweep(read_sweep_definition(preset), axes, parse_seeds(seeds_text));
  if (vm.count("only")) {
    const auto only = vm["only"].as<std::vector<std::string>>();
    std::erase_if(cases, [&](const SweepCase& c) {
      return std::none_of(only.begin(), only.end(),
                          [&](const std::string& o) { return c.name.find(o) != std::string::npos; });
    });
    if (cases.empty()) throw InputError("--only: no case of set " + std::to_string(set) + " matches");
  }
  if (vm.count("list")) {
    for (const auto& c : cases) std::cout << c.name << ": chute --set " << set << ' ' << joined(c.args) << "\n";
    std::cout << cases.size() << " cases\n";
    return 0;
  }
  if (out_dir.empty()) throw InputError("--out DIR is required");
  if (!vm.count("jobs")) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (jobs < 1) throw InputError("--jobs must be at least 1");

  if (vm.count("collect")) {
    if (!fs::exists(out_dir)) throw InputError("--collect: " + out_dir + " does not exist");
  }
  if (vm.count("emit")) return emit_sweep(program, set, cases, passthrough, out_dir, vm);
  std::optional<OutputLock> lock;  // one sweep at a time in a folder (its cases have their own locks)
  if (!vm.count("collect")) {
    claim_output_folder(out_dir, "sweep", program);
    lock.emplace(out_dir);
    if (!lock->warning().empty()) std::cerr << program << " sweep: warning: " << lock->warning() << "\n";
  }
  // The command of each case, and what is already there (resume).
  struct Job {
    const SweepCase* c;
    std::string dir;
    std::vector<std::string> argv;
  };
  std::vector<Job> pending;
  std::size_t done_before = 0;
  for (const auto& c : cases) {
    const std::string dir = (fs::path(out_dir) / "cases" / c.name).string();
    std::vector<std::string> argv{program, "chute", "--set", std::to_string(set)};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const std::string case_command = joined(argv);  // the case, without the options passed through
    argv.insert(argv.end(), passthrough.begin(), passthrough.end());
    const std::string command = joined(argv);
    const fs::path args_file = fs::path(dir) / "command.txt";
    if (fs::exists(args_file)) {
      std::ifstream in(args_file);
      std::string before;
      std::getline(in, before);
      // --collect reads a case run with any options passed through (the
      // summary records them); running it again takes the same ones.
      const bool same_case = before == case_command || before.starts_with(case_command + " ");
      if (before != command && !(vm.count("collect") && same_case))
        throw InputError(out_dir + " holds another sweep: case " + c.name + " was run as '" + before +
                         "', now '" + command + "'; use another --out");
      // Done when its summary reads whole (a cut or foreign one: the case runs again, from its checkpoint if any).
      if (fs::exists(fs::path(dir) / "summary.json") && read_sweep_row(dir, c, Dim).finished) {
        ++done_before;
        continue;
      }
    }
    if (vm.count("collect")) continue;
    std::vector<std::string> run_argv = argv;
    if (fs::exists(fs::path(dir) / "checkpoint.bin")) {
      // A restart takes its settings from the checkpoint; of the options
      // passed through, only those that a restart accepts go with it.
      run_argv = {program, "chute", "--restart", dir};
      for (const auto& a : restart_options(passthrough)) run_argv.push_back(a);
    } else {
      run_argv.insert(run_argv.end(), {"--out", dir});
    }
    // Cases run quietly (their output goes to log.txt): once, whether or not it was passed through.
    if (std::find(run_argv.begin(), run_argv.end(), "--quiet") == run_argv.end()) run_argv.push_back("--quiet");
    pending.push_back({&c, dir, run_argv});
    fs::create_directories(dir);
    std::ofstream(args_file) << command << "\n";
  }
  std::cout << program << " sweep: set " << set << ", " << cases.size() << " cases (" << done_before
            << " done before, " << pending.size() << " to run), ";
  if (vm.count("collect")) std::cout << "collecting only";
  else std::cout << jobs << " at once";
  std::cout << ", in " << out_dir << std::endl;

  // Run them, `jobs` at a time. SIGINT/SIGTERM stop the sweep with its
  // cases: each is sent SIGTERM, writes its checkpoint and ends; a rerun of
  // the same command resumes them.
  {
    struct sigaction sa {};
    sa.sa_handler = on_sweep_signal;
    sigemptyset(&sa.sa_mask);  // no SA_RESTART: wait() returns on the signal
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  }
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::map<pid_t, const Job*> running;
  std::size_t next = 0, finished = 0, failed = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const Job& j = pending[next++];
      running[spawn(j.argv, (fs::path(j.dir) / "log.txt").string())] = &j;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (sweep_stop != 0) {
      for (const auto& [child, job] : running) kill(child, SIGTERM);
      while (wait(&status) > 0 || errno == EINTR) {
      }
      std::cerr << program << " sweep: stopped by signal " << sweep_stop << " with " << running.size()
                << " case(s) running (stopped with their checkpoints); rerun the same command to resume\n";
      return 128 + sweep_stop;
    }
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& j = *it->second;
    running.erase(it);
    ++finished;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    failed += ok ? 0 : 1;
    const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
    const double eta = elapsed / finished * (pending.size() - finished);
    const SweepRow row = read_sweep_row(j.dir, *j.c, Dim);
    std::cout << "[" << finished << "/" << pending.size() << "] " << j.c->name << ": ";
    if (!ok) std::cout << "FAILED (exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ", see "
                       << (fs::path(j.dir) / "log.txt").string() << ")";
    else std::cout << row.flow_state << (std::isfinite(row.ratio) ? ", v_xb/v_xs = " + std::to_string(row.ratio) : "");
    std::cout << "; " << static_cast<long>(elapsed) << " s, ETA " << static_cast<long>(eta) << " s" << std::endl;
  }

  std::vector<SweepRow> rows;
  for (const auto& c : cases) rows.push_back(read_sweep_row((fs::path(out_dir) / "cases" / c.name).string(), c, Dim));
  write_sweep_results((fs::path(out_dir) / "results.csv").string(), rows);
  const std::string warning = write_sweep_figures(out_dir, rows, load_slip_thresholds(), Dim);
  print_warning(program + " sweep", warning);
  std::cout << "results: " << (fs::path(out_dir) / "results.csv").string() << "; figures: " << out_dir
            << "/*.svg\n";
  if (failed > 0) {
    std::cerr << program << " sweep: error: " << failed << " of " << pending.size()
              << " cases failed (their log.txt says why); rerun the same command to retry them\n";
    return 1;
  }
  return 0;
}

template int sweep_command<2>(const std::string&, const std::vector<std::string>&);
template int sweep_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
