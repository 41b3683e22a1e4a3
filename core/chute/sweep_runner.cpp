#include "core/chute/sweep_runner.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "core/chute/sweep_results.hpp"
#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/output_folder.hpp"
#include "core/io/output_lock.hpp"
#include "core/roughness/slip_class.hpp"

namespace fs = std::filesystem;

namespace dem {

namespace {

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) {
    if (!s.empty()) s += ' ';
    s += a;
  }
  return s;
}

/// A shell word, quoted when it needs it.
std::string quoted(const std::string& w) {
  if (!w.empty() && w.find_first_of(" \t'\"$`\\*?[]{}()<>|&;#~!") == std::string::npos) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The case's chute command: without (`with_passthrough` false) and with the options passed through.
std::vector<std::string> case_argv(const SweepRun& run, const SweepCase& c, bool with_passthrough) {
  std::vector<std::string> argv{run.program, "chute", "--set", std::to_string(run.set)};
  argv.insert(argv.end(), c.args.begin(), c.args.end());
  if (with_passthrough) argv.insert(argv.end(), run.passthrough.begin(), run.passthrough.end());
  return argv;
}

bool has(const std::vector<std::string>& argv, const std::string& word) {
  return std::find(argv.begin(), argv.end(), word) != argv.end();
}

/** The case's folder checked against this sweep (its command.txt); whether
 *  it is done (a summary that reads whole). @throws InputError: another
 *  sweep's case. */
bool check_case_folder(const SweepRun& run, const SweepCase& c, const fs::path& dir) {
  const std::string case_command = joined(case_argv(run, c, false)), command = joined(case_argv(run, c, true));
  const fs::path args_file = dir / "command.txt";
  if (!fs::exists(args_file)) return false;
  std::ifstream in(args_file);
  std::string before;
  std::getline(in, before);
  // --collect reads a case run with any options passed through (the
  // summary records them); running it again takes the same ones.
  const bool same_case = before == case_command || before.starts_with(case_command + " ");
  if (before != command && !(run.collect && same_case))
    throw InputError(run.out_dir + " holds another sweep: case " + c.name + " was run as '" + before + "', now '" +
                     command + "'; use another --out");
  return fs::exists(dir / "summary.json") && read_sweep_row(dir.string(), c, run.dim).finished;
}

void write_command_file(const SweepRun& run, const SweepCase& c, const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "command.txt") << joined(case_argv(run, c, true)) << "\n";
}

/// The signal that asked the pool to stop, 0 while none.
volatile std::sig_atomic_t pool_stop = 0;
extern "C" void on_pool_signal(int sig) { pool_stop = sig; }

/** Starts `exe argv...` with stdout and stderr into `log`; returns its pid.
 *  The child stays in this process group (a terminal's Ctrl-C, or `kill --
 *  -PGID`, stops them all) and is sent SIGTERM when the parent dies in any
 *  way, SIGKILL included: a case writes its checkpoint and ends, never
 *  left running beside a resumed sweep. */
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw IoError("sweep: cannot start a process");
  if (pid == 0) {
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || getppid() != parent) _exit(143);  // the parent already gone
    if (std::freopen(log.c_str(), "w", stdout) == nullptr) _exit(1);
    dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

std::vector<std::string> restart_options(const std::vector<std::string>& passthrough) {
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < passthrough.size(); ++k) {
    const std::string& a = passthrough[k];
    if (a == "--no-plots" || a.starts_with("--threads=")) kept.push_back(a);
    else if (a == "--threads" && k + 1 < passthrough.size()) kept.insert(kept.end(), {a, passthrough[k + 1]});
  }
  return kept;
}

int case_threads(const std::vector<std::string>& passthrough) {
  int threads = 1;
  for (std::size_t k = 0; k < passthrough.size(); ++k) {
    const std::string& a = passthrough[k];
    if (a.starts_with("--threads=")) threads = std::atoi(a.c_str() + std::strlen("--threads="));
    else if (a == "--threads" && k + 1 < passthrough.size()) threads = std::atoi(passthrough[k + 1].c_str());
  }
  return std::max(1, threads);
}

SweepTasks plan_sweep_tasks(const SweepRun& run) {
  SweepTasks tasks;
  for (const auto& c : run.cases) {
    const fs::path dir = fs::path(run.out_dir) / "cases" / c.name;
    if (check_case_folder(run, c, dir)) {
      ++tasks.done_before;
      continue;
    }
    if (run.collect) continue;
    std::vector<std::string> argv;
    if (fs::exists(dir / "checkpoint.bin")) {
      // A restart takes its settings from the checkpoint; of the options
      // passed through, only those that a restart accepts go with it.
      argv = {run.program, "chute", "--restart", dir.string()};
      for (const auto& a : restart_options(run.passthrough)) argv.push_back(a);
    } else {
      argv = case_argv(run, c, true);
      argv.insert(argv.end(), {"--out", dir.string()});
    }
    // Cases run quietly (their output goes to log.txt): once, whether or not it was passed through.
    if (!has(argv, "--quiet")) argv.push_back("--quiet");
    write_command_file(run, c, dir);
    tasks.pending.push_back({&c, dir.string(), std::move(argv)});
  }
  return tasks;
}

int run_processes(const std::string& executable, const std::vector<SweepTask>& tasks, int jobs,
                  const std::function<void(const TaskEnd&)>& on_end) {
  if (jobs < 1) throw InputError("--jobs must be at least 1");
  pool_stop = 0;
  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_pool_signal;
  sigemptyset(&sa.sa_mask);  // no SA_RESTART: wait() returns on the signal
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, finished = 0;
  int stopped_by = 0;
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && static_cast<int>(running.size()) < jobs && pool_stop == 0) {
      const SweepTask& t = tasks[next];
      running[spawn(executable, t.argv, (fs::path(t.dir) / "log.txt").string())] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = pool_stop != 0 ? -1 : wait(&status);
    if (pool_stop != 0) {
      stopped_by = pool_stop;
      for (const auto& [child, index] : running) kill(child, SIGTERM);
      while (wait(&status) > 0 || errno == EINTR) {
      }
      break;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    TaskEnd end;
    end.index = it->second;
    running.erase(it);
    end.finished = ++finished;
    end.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    end.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    end.elapsed_s = std::chrono::duration<double>(clock::now() - start).count();
    end.eta_s = end.elapsed_s / static_cast<double>(finished) * static_cast<double>(tasks.size() - finished);
    on_end(end);
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return stopped_by;
}

void emit_sweep(const SweepRun& run, const std::optional<SlurmSettings>& slurm, std::ostream& out) {
  if (run.collect && !fs::exists(run.out_dir)) throw InputError("--collect: " + run.out_dir + " does not exist");
  if (slurm && slurm->cpus.value_or(1) < 1) throw InputError("--slurm-cpus must be at least 1");
  if (slurm && slurm->array_max < 1) throw InputError("--slurm-array-max must be at least 1");
  claim_output_folder(run.out_dir, "sweep", run.program);
  const fs::path root = fs::canonical(run.out_dir);
  const std::string exe = fs::canonical(run.executable).string();
  const std::vector<std::string> restart_passed = restart_options(run.passthrough);
  std::ostringstream lines;
  for (const auto& c : run.cases) {
    const fs::path dir = root / "cases" / c.name;
    check_case_folder(run, c, dir);
    write_command_file(run, c, dir);
    auto line = [&](std::vector<std::string> argv, const std::vector<std::string>& tail) {
      argv.front() = exe;
      argv.insert(argv.end(), tail.begin(), tail.end());
      if (!has(argv, "--quiet")) argv.push_back("--quiet");
      std::string s;
      for (const auto& w : argv) {
        if (!s.empty()) s += ' ';
        s += quoted(w);
      }
      return s;
    };
    std::vector<std::string> restart{run.program, "chute", "--restart", dir.string()};
    restart.insert(restart.end(), restart_passed.begin(), restart_passed.end());
    const std::string d = quoted(dir.string());
    lines << "if [ -s " << d << "/summary.json ]; then :; elif [ -s " << d << "/checkpoint.bin ]; then "
          << line(restart, {}) << " > " << d << "/log.txt 2>&1; else "
          << line(case_argv(run, c, true), {"--out", dir.string()}) << " > " << d << "/log.txt 2>&1; fi\n";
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
  write_atomically(cases_file, [&](std::ostream& f) { f << lines.str(); });
  out << run.program << " sweep: " << run.cases.size() << " cases written to " << cases_file
      << " (one resumable command a line: e.g. xargs -P 4 -I{} sh -c {} < " << cases_file << ")\n";
  if (slurm) {
    const int cpus = slurm->cpus.value_or(case_threads(run.passthrough));
    const std::string sbatch = (root / "sweep.sbatch").string();
    write_atomically(sbatch, [&](std::ostream& f) {
      f << "#!/bin/bash\n# The cases of " << cases_file << " as a Slurm job array (written by " << run.program
        << " sweep --emit slurm).\n#   sbatch " << sbatch << "\n# Then: the same sweep command with --collect.\n"
        << "#SBATCH --job-name=dem-sweep-set" << run.set << "\n#SBATCH --array=1-" << run.cases.size() << "%"
        << slurm->array_max << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << cpus
        << "\n#SBATCH --time=" << slurm->time << "\n#SBATCH --mem=" << slurm->mem
        << "\n#SBATCH --output=" << (root / "slurm-%A_%a.out").string() << "\n";
      if (!slurm->partition.empty()) f << "#SBATCH --partition=" << slurm->partition << "\n";
      if (!slurm->account.empty()) f << "#SBATCH --account=" << slurm->account << "\n";
      f << "set -eu\nexport OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << cpus << "}\n"
        << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << quoted(cases_file) << ")\n"
        << "[ -n \"$line\" ] || { echo \"no case ${SLURM_ARRAY_TASK_ID} in " << cases_file << "\" >&2; exit 2; }\n"
        << "sh -c \"$line\"\n";
    });
    out << "Slurm job array: " << sbatch << " (sbatch it; " << run.cases.size() << " tasks, " << slurm->array_max
        << " at once)\n";
  }
  out << "then: " << run.program << " sweep --set " << run.set << " ... --out " << run.out_dir
      << " --collect (results.csv and the figures)\n";
}

int run_sweep(const SweepRun& run, int jobs, std::ostream& out, std::ostream& err) {
  if (jobs < 1) throw InputError("--jobs must be at least 1");
  if (run.collect && !fs::exists(run.out_dir)) throw InputError("--collect: " + run.out_dir + " does not exist");
  std::optional<OutputLock> lock;  // one sweep at a time in a folder (its cases have their own locks)
  if (!run.collect) {
    claim_output_folder(run.out_dir, "sweep", run.program);
    lock.emplace(run.out_dir);
    if (!lock->warning().empty()) err << run.program << " sweep: warning: " << lock->warning() << "\n";
  }
  const SweepTasks tasks = plan_sweep_tasks(run);
  out << run.program << " sweep: set " << run.set << ", " << run.cases.size() << " cases (" << tasks.done_before
      << " done before, " << tasks.pending.size() << " to run), ";
  if (run.collect) out << "collecting only";
  else out << jobs << " at once";
  out << ", in " << run.out_dir << std::endl;

  std::size_t failed = 0;
  const int stopped_by = run_processes(run.executable, tasks.pending, jobs, [&](const TaskEnd& end) {
    const SweepTask& t = tasks.pending[end.index];
    failed += end.ok ? 0 : 1;
    const SweepRow row = read_sweep_row(t.dir, *t.c, run.dim);
    out << "[" << end.finished << "/" << tasks.pending.size() << "] " << t.c->name << ": ";
    if (!end.ok) out << "FAILED (exit " << end.exit_code << ", see " << (fs::path(t.dir) / "log.txt").string() << ")";
    else out << row.flow_state << (std::isfinite(row.ratio) ? ", v_xb/v_xs = " + std::to_string(row.ratio) : "");
    out << "; " << static_cast<long>(end.elapsed_s) << " s, ETA " << static_cast<long>(end.eta_s) << " s"
        << std::endl;
  });
  if (stopped_by != 0) {
    err << run.program << " sweep: stopped by signal " << stopped_by
        << " (the running cases stopped with their checkpoints); rerun the same command to resume\n";
    return 128 + stopped_by;
  }

  std::vector<SweepRow> rows;
  for (const auto& c : run.cases)
    rows.push_back(read_sweep_row((fs::path(run.out_dir) / "cases" / c.name).string(), c, run.dim));
  write_sweep_results((fs::path(run.out_dir) / "results.csv").string(), rows);
  const std::string warning = write_sweep_figures(run.out_dir, rows, load_slip_thresholds(), run.dim);
  if (!warning.empty()) err << run.program << " sweep: warning: " << warning << "\n";
  out << "results: " << (fs::path(run.out_dir) / "results.csv").string() << "; figures: " << run.out_dir
      << "/*.svg\n";
  if (failed > 0) {
    err << run.program << " sweep: error: " << failed << " of " << tasks.pending.size()
        << " cases failed (their log.txt says why); rerun the same command to retry them\n";
    return 1;
  }
  return 0;
}

}  // namespace dem
