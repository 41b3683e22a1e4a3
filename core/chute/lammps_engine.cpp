#include "core/chute/lammps_engine.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "core/chute/analyze.hpp"
#include "core/common/errors.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/io/lammps_case.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace fs = std::filesystem;

namespace dem {

namespace {

std::string last_lines(const std::string& path, std::size_t n) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  std::string l;
  while (std::getline(in, l)) {
    lines.push_back(l);
    if (lines.size() > n) lines.pop_front();
  }
  std::string out;
  for (const auto& x : lines) out += "\n    " + x;
  return out;
}

}  // namespace

std::string lammps_command(const LammpsRun& run) {
  std::string cmd = run.command;
  if (cmd.empty())
    cmd = run.ranks > 1 ? std::string("mpirun ") + (::geteuid() == 0 ? "--allow-run-as-root " : "") +
                              "--oversubscribe -np {N} lmp"
                        : "lmp";
  for (std::size_t at; (at = cmd.find("{N}")) != std::string::npos;) cmd.replace(at, 3, std::to_string(run.ranks));
  return cmd;
}

template <int Dim>
void run_on_lammps(ChuteExperiment<Dim>& e, const LammpsRun& run, ChuteOutputOptions output,
                   const std::string& program, bool progress) {
  const ChuteConfig& c = e.config();
  if (c.rolling_flow > 0.0 || c.rolling_base > 0.0)
    throw InputError("--rolling-friction: LAMMPS's pair granular has no constant directional torque model "
                     "(its rolling sds is a spring-dashpot-slider); run it on this engine (--engine dem)");
  // More ranks than cores: each rank then waits for a core (slower, not wrong): said.
  if (const unsigned cores = std::thread::hardware_concurrency(); cores > 0 && run.ranks > static_cast<int>(cores)) {
    const std::string w = "--ranks " + std::to_string(run.ranks) + " on " + std::to_string(cores) +
                          " cores: the ranks share them, and LAMMPS runs slower than on " + std::to_string(cores);
    std::cerr << program << ": warning: " << w << "\n";
    e.add_warning(w);
  }
  // Settling here: the state at the tilt is what LAMMPS starts from.
  while (e.phase() == ChutePhase::settle) {
    e.advance();
    if (const int sig = output.stop_signal ? output.stop_signal() : 0; sig != 0)
      throw RunInterrupted(sig, "stopped by signal " + std::to_string(sig) +
                                    " while settling for LAMMPS: run the same command again");
  }
  const Simulation<Dim>& sim = e.simulation();
  const fs::path dir = fs::path(output.dir) / "lammps";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir / "dumps", ec);
  if (ec) throw IoError(dir.string() + ": cannot create the folder: " + ec.message());
  write_lammps_state(sim, (dir / "case.data").string(), Material{}.density, false, c.dp, 20.0 * c.dp);
  LammpsDeck deck;
  deck.dim = Dim;
  deck.data_file = "case.data";
  deck.law = c.law;
  deck.flow_flow = {c.e_flow, c.mu_flow};
  deck.flow_base = {c.e_base, c.mu_base};
  if (law_takes_stiffness(c.law))
    for (PairProperties* p : {&deck.flow_flow, &deck.flow_base}) {
      p->stiffness = c.linear_stiffness();
      p->tangential_stiffness_ratio = c.tangential_stiffness_ratio;
    }
  deck.damping = run.damping;
  deck.base_turns = c.base_spin == BaseSpin::free;
  deck.g = c.g;
  deck.theta_deg = c.theta_for(Dim);
  deck.dt = c.dt;
  deck.d_flow = c.dp;
  deck.skin = sim.neighbor_list().skin();  // the skin this engine ran with, whichever rule set it
  deck.d_min = sim.d_min();
  deck.wall_y = e.result().base_bottom;
  deck.first_step = sim.n_steps();
  deck.steps = std::max(1L, std::lround(c.max_time / c.dt));
  const double dump_s = run.dump_interval > 0.0 ? run.dump_interval : (Dim == 3 ? 0.05 : 0.02);
  deck.dump_every = std::max(1L, std::lround(dump_s / c.dt));
  deck.thermo_every = std::max(1L, std::lround(0.01 / c.dt));
  write_lammps_deck(deck, (dir / "in.chute").string());
  const std::string cmd = lammps_command(run);
  std::cout << "LAMMPS case: " << (dir / "in.chute").string() << " (" << sim.particles().size()
            << " particles, from t = " << sim.time() << " s, the tilt, for " << c.max_time << " s)\ncommand: cd "
            << dir.string() << " && " << cmd << " -in in.chute -log log.lammps\n";
  if (run.dry_run) return;

  // Run it in a process group of its own (stopped as a whole by a signal to
  // chute, by a stall, or when chute dies), following its thermo output:
  // step time atoms ke.
  const std::string shell = "cd '" + dir.string() + "' && exec " + cmd + " -in in.chute -log log.lammps 2>&1";
  int fds[2];
  if (::pipe(fds) != 0) throw IoError("cannot start '" + cmd + "': no pipe");
  const pid_t pid = ::fork();
  if (pid < 0) throw IoError("cannot start '" + cmd + "': fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl("/bin/sh", "sh", "-c", shell.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::close(fds[1]);
  std::FILE* pipe = ::fdopen(fds[0], "r");
  if (!pipe) throw IoError("cannot read what '" + cmd + "' prints");
  const auto t0 = std::chrono::steady_clock::now();
  auto t_report = t0, t_line = t0;
  std::vector<double> gaps;  // wall seconds between thermo lines
  char buf[4096];
  std::vector<std::string_view> f;
  std::deque<std::string> tail;  // what LAMMPS printed last
  bool error = false, finished = false;
  const double t_tilt = sim.time(), t_end = t_tilt + c.max_time;
  auto stop_lammps = [&] {
    ::kill(-pid, SIGTERM);
    for (int k = 0; k < 50 && ::waitpid(pid, nullptr, WNOHANG) == 0; ++k) ::usleep(100000);
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    std::fclose(pipe);
  };
  auto printed_last = [&] {
    std::string printed;
    for (const auto& l : tail) printed += "\n    " + l;
    return printed;
  };
  for (;;) {
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, 1000);
    const auto now = std::chrono::steady_clock::now();
    if (const int sig = output.stop_signal ? output.stop_signal() : 0; sig != 0) {
      stop_lammps();
      throw RunInterrupted(sig, "stopped by signal " + std::to_string(sig) + " during the LAMMPS phase: LAMMPS is "
                                "stopped; run the same command again (LAMMPS starts again from the settled state)");
    }
    if (ready == 0) {
      // A stall: no thermo line for twenty times the usual interval (at least a minute; --lammps-stall before the first).
      double usual = 0.0;
      if (!gaps.empty()) {
        std::vector<double> g = gaps;
        std::nth_element(g.begin(), g.begin() + g.size() / 2, g.end());
        usual = g[g.size() / 2];
      }
      const double limit = gaps.empty() ? run.stall_seconds : std::max(60.0, 20.0 * usual);
      const double silent = std::chrono::duration<double>(now - t_line).count();
      if (silent > limit) {
        stop_lammps();
        std::ostringstream m;
        m << std::setprecision(3) << "LAMMPS printed no thermo line for " << silent << " s (" << (gaps.empty() ? "none yet" : "20 times its usual interval")
          << "): stopped as stalled ('" << cmd << "'); what it printed last:" << printed_last();
        throw SimulationError(m.str());
      }
      continue;
    }
    if (ready < 0 || !std::fgets(buf, sizeof buf, pipe)) break;  // the end of its output
    // LAMMPS ends its thermo lines with a space before the newline: both off.
    std::string_view line(buf);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
    line = trim(line);
    error |= line.rfind("ERROR", 0) == 0;
    finished |= line.rfind("Total wall time", 0) == 0;
    tail.emplace_back(line);
    if (tail.size() > 12) tail.pop_front();
    split_fields(line, ' ', f);
    double step = 0.0, time = 0.0;
    if (f.size() == 4 && parse_double(f[0], step) && parse_double(f[1], time)) {
      gaps.push_back(std::chrono::duration<double>(now - t_line).count());
      t_line = now;
      if (progress && std::chrono::duration<double>(now - t_report).count() >= 1.0) {
        const double done = (time - t_tilt) / (t_end - t_tilt), spent = std::chrono::duration<double>(now - t0).count();
        std::ostringstream line;
        line << std::fixed << std::setprecision(3) << "LAMMPS: t = " << time << " s of " << t_end << " s";
        if (done > 0.0) line << ", ETA " << std::setprecision(0) << spent * (1.0 - done) / done << " s";
        std::cerr << "\r\033[K" << line.str() << std::flush;
        t_report = now;
      }
    }
  }
  std::fclose(pipe);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (progress) std::cerr << "\n";
  const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string log = (dir / "log.lammps").string();
  if (rc == 127)
    throw SimulationError("LAMMPS was not found ('" + cmd + "'): install Debian's lammps (and openmpi-bin), or give "
                          "--lammps-command");
  const bool dumped = !fs::is_empty(dir / "dumps", ec);
  if (rc != 0 || error || !finished || !dumped) {
    const std::string printed = printed_last();
    const std::string logged = fs::exists(log) ? last_lines(log, 12) : "";
    throw SimulationError("LAMMPS failed (exit " + std::to_string(rc) + (error ? ", an ERROR" : "") +
                          (finished ? "" : ", the run did not finish") + (dumped ? "" : ", no dumps") + ", '" + cmd +
                          "'); " +
                          (logged.empty() ? "what it printed last:" + printed : "the last lines of " + log + ":" + logged));
  }

  // Its dumps, analysed as this engine's samples would be.
  AnalyzeJob<Dim> job;
  job.config = c;
  Base<Dim> base = e.base();
  const double top = e.result().base_top;
  for (auto& p : base.particles) p.centre[1] -= top;  // the chute frame, as in the data file
  if (base.wall) *base.wall -= top;
  if (!base.wall) base.wall = e.result().base_bottom;
  job.base = std::move(base);
  job.snapshots = list_snapshots((dir / "dumps" / "dump.*.gz").string(), c.dt);
  job.flow_types = {1};
  job.tilt_time = t_tilt;
  output.engine = "lammps: " + cmd;
  job.output = output;
  job.files = analyze_output_files;
  job.files.push_back("lammps/");
  job.dumps = (dir / "dumps" / "dump.*.gz").string();
  job.contacts = (dir / deck.contacts_pattern).string();
  if (deck.wall_y) job.wall_contacts = (dir / deck.wall_contacts_pattern).string();
  job.basal_force = (dir / deck.basal_file).string();
  job.vertical = "y (this project's frame)";
  job.warnings = e.result().warnings;
  job.progress = progress;
  job.lock_output = false;  // chute holds it
  job.program = program;
  analyze_snapshots(std::move(job));
}

template void run_on_lammps<2>(ChuteExperiment<2>&, const LammpsRun&, ChuteOutputOptions, const std::string&, bool);
template void run_on_lammps<3>(ChuteExperiment<3>&, const LammpsRun&, ChuteOutputOptions, const std::string&, bool);

}  // namespace dem
