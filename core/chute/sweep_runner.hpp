#pragma once
/** @file
 * @brief Running a sweep: each case as a `chute` run in its own process and
 *  folder (`OUT/cases/NAME`), several at once, resumable; or written out as
 *  resumable commands (and a Slurm job array) to run elsewhere.
 *
 * A case's folder says what it needs: a finished `summary.json`, nothing; a
 * checkpoint, a restart from it; else a run. Its `command.txt` holds the
 * command it was started with, so that a folder of another sweep is refused
 * rather than mixed into this one.
 */
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/chute/sweep_plan.hpp"

namespace dem {

/** @brief A sweep: the cases of a Table I set as `chute` runs. */
struct SweepRun {
  std::string program;                   ///< dem2d or dem3d, as the cases' command lines name it
  std::string executable;                ///< the program file each case runs (e.g. /proc/self/exe)
  int dim = 3;
  int set = 0;
  std::vector<SweepCase> cases;
  std::vector<std::string> passthrough;  ///< chute options given to every case
  std::string out_dir;
  bool collect = false;                  ///< run nothing: take the cases as they are
};

/** @brief A case to run: its folder and the arguments of its process. */
struct SweepTask {
  const SweepCase* c = nullptr;
  std::string dir;
  std::vector<std::string> argv;  ///< argv[0] the program's name
};

/** @brief What is left of a sweep: the cases to run and how many were done. */
struct SweepTasks {
  std::vector<SweepTask> pending;
  std::size_t done_before = 0;
};

/** @brief Of the options passed through, those a restart accepts (it takes
 *  the others from its checkpoint): `--no-plots` and `--threads`. */
std::vector<std::string> restart_options(const std::vector<std::string>& passthrough);
/** @brief The cases' `--threads` (either form; 1 when not given). */
int case_threads(const std::vector<std::string>& passthrough);

/** @brief Each case's folder checked and its `command.txt` written; the
 *  cases not done, as tasks (a restart where a checkpoint is, a run with
 *  `--out` else; `--quiet` once). Under `collect`, no task and nothing
 *  written. @throws InputError when a folder holds a case of another sweep
 *  (`collect` reads a case run with other options passed through). */
SweepTasks plan_sweep_tasks(const SweepRun& run);

/** @brief How a task ended, as run_processes() reports it. */
struct TaskEnd {
  std::size_t index = 0;     ///< into the tasks given
  bool ok = false;           ///< exit status 0
  int exit_code = -1;        ///< -1: ended by a signal
  std::size_t finished = 0;  ///< tasks ended so far, this one included
  double elapsed_s = 0.0;    ///< since the first started
  double eta_s = 0.0;        ///< the rest at the mean time a task has taken
};

/** @brief Runs `executable` with each task's argv, `jobs` at once, each with
 *  stdout and stderr into `DIR/log.txt`; `on_end` as each ends. A task
 *  stays in this process group and is sent SIGTERM if this process dies in
 *  any way. SIGINT and SIGTERM stop the pool: the running tasks are sent
 *  SIGTERM and waited for. @return 0, or the signal that stopped it. */
int run_processes(const std::string& executable, const std::vector<SweepTask>& tasks, int jobs,
                  const std::function<void(const TaskEnd&)>& on_end);

/** @brief `sweep --emit slurm`'s settings. */
struct SlurmSettings {
  std::optional<int> cpus;  ///< per case (at least 1); unset: the cases' --threads
  int array_max = 16;       ///< array tasks at once
  std::string time = "24:00:00", mem = "4G", partition, account;
};

/** @brief The cases as resumable shell commands, one a line, into
 *  `OUT/cases.txt` (each: nothing when its summary is there, a restart
 *  from its checkpoint, else the run), and with `slurm`, `OUT/sweep.sbatch`,
 *  a job array over them; what it wrote on `out`. @throws InputError when
 *  the folder holds another sweep's cases or list. */
void emit_sweep(const SweepRun& run, const std::optional<SlurmSettings>& slurm, std::ostream& out);

/** @brief The sweep run `jobs` at a time with its progress and ETA on
 *  `out`, then results.csv and the figures written from every case.
 *  @return 0; 1 when a case failed; 128 + the signal that stopped it. */
int run_sweep(const SweepRun& run, int jobs, std::ostream& out, std::ostream& err);

}  // namespace dem
