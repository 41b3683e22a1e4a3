#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/chute/sweep_runner.hpp"
#include "core/common/errors.hpp"
#include "tests/temp_dir.hpp"

namespace dem {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Tasks that run `sh -c SCRIPT` in their own folders under `root`.
std::vector<SweepTask> shell_tasks(const fs::path& root, const std::vector<std::string>& scripts) {
  std::vector<SweepTask> tasks;
  for (std::size_t k = 0; k < scripts.size(); ++k) {
    const fs::path dir = root / ("task" + std::to_string(k));
    fs::create_directories(dir);
    tasks.push_back({nullptr, dir.string(), {"sh", "-c", scripts[k]}});
  }
  return tasks;
}

// Each task runs once, `jobs` at a time, its output in its log.txt, its
// exit status reported; the ETA counts the tasks left.
TEST(RunProcesses, EachTaskOnceAtMostJobsAtOnceStatusAndLog) {
  TempDir tmp;
  const fs::path marks = tmp.path() / "running";
  fs::create_directories(marks);
  std::vector<std::string> scripts;
  for (int k = 0; k < 5; ++k)
    scripts.push_back("touch " + marks.string() + "/" + std::to_string(k) + "; echo task " + std::to_string(k) +
                      " sees $(ls " + marks.string() + " | wc -l); sleep 0.2; rm " + marks.string() + "/" +
                      std::to_string(k) + "; exit " + std::to_string(k % 2 == 0 ? 0 : 3));
  const auto tasks = shell_tasks(tmp.path(), scripts);
  std::vector<TaskEnd> ends;
  const int stopped = run_processes("/bin/sh", tasks, 2, [&](const TaskEnd& e) { ends.push_back(e); });
  EXPECT_EQ(stopped, 0);
  ASSERT_EQ(ends.size(), 5u);
  std::vector<int> seen(5, 0);
  for (std::size_t n = 0; n < ends.size(); ++n) {
    const TaskEnd& e = ends[n];
    ++seen.at(e.index);
    EXPECT_EQ(e.finished, n + 1);
    EXPECT_EQ(e.ok, e.index % 2 == 0) << e.index;
    EXPECT_EQ(e.exit_code, e.index % 2 == 0 ? 0 : 3);
    EXPECT_GE(e.elapsed_s, 0.2);
    if (n + 1 == ends.size()) EXPECT_EQ(e.eta_s, 0.0);
    else EXPECT_GT(e.eta_s, 0.0);
  }
  EXPECT_EQ(seen, std::vector<int>(5, 1));
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const std::string log = read_all(fs::path(tasks[k].dir) / "log.txt");
    ASSERT_EQ(log.rfind("task " + std::to_string(k) + " sees ", 0), 0u) << log;
    EXPECT_LE(std::stoi(log.substr(log.rfind(' ') + 1)), 2) << "more than 2 tasks at once: " << log;
  }
  EXPECT_THROW(run_processes("/bin/sh", tasks, 0, [](const TaskEnd&) {}), InputError);
}

// A program that cannot be started is a failed task (exit 127), not a crash.
TEST(RunProcesses, AMissingProgramFailsItsTask) {
  TempDir tmp;
  const auto tasks = shell_tasks(tmp.path(), {"exit 0"});
  std::vector<TaskEnd> ends;
  run_processes((tmp.path() / "no-such-program").string(), tasks, 1, [&](const TaskEnd& e) { ends.push_back(e); });
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_FALSE(ends[0].ok);
  EXPECT_EQ(ends[0].exit_code, 127);
}

// SIGTERM to the pool stops it: the running tasks are sent SIGTERM and
// waited for, the pending ones never start, the signal is returned.
TEST(RunProcesses, ASignalStopsThePoolWithItsTasks) {
  TempDir tmp;
  const fs::path flag = tmp.path() / "term_seen";
  const auto tasks = shell_tasks(tmp.path(), {"trap 'touch " + flag.string() + "; exit 143' TERM; sleep 30 & wait",
                                              "sleep 0.3; kill -TERM $PPID; sleep 30", "echo never"});
  std::vector<TaskEnd> ends;
  const int stopped = run_processes("/bin/sh", tasks, 2, [&](const TaskEnd& e) { ends.push_back(e); });
  EXPECT_EQ(stopped, SIGTERM);
  EXPECT_TRUE(ends.empty());
  EXPECT_TRUE(fs::exists(flag)) << "the running task was not sent SIGTERM";
  EXPECT_FALSE(fs::exists(fs::path(tasks[2].dir) / "log.txt")) << "a pending task started";
}

SweepRun three_cases(const fs::path& out, std::vector<std::string> passthrough) {
  SweepRun run;
  run.program = "dem3d";
  run.executable = "/bin/true";
  run.dim = 3;
  run.set = 6;
  for (const char* hb : {"1.0", "1.4", "1.8"})
    run.cases.push_back({std::string("hb") + hb, {"--hb", hb, "--seed", "1"}, {{"hb", hb}}});
  run.passthrough = std::move(passthrough);
  run.out_dir = out.string();
  return run;
}

// A new case runs with --out and --quiet (once); one with a checkpoint is
// restarted with the options a restart takes; one with a whole summary is
// done; a folder of another sweep is refused, and --collect takes a case
// run with other options passed through.
TEST(PlanSweepTasks, ResumesFromWhatEachFolderHolds) {
  TempDir tmp;
  const fs::path out = tmp.path() / "sweep";
  SweepRun run = three_cases(out, {"--time", "6", "--quiet", "--threads", "2"});
  SweepTasks t = plan_sweep_tasks(run);
  ASSERT_EQ(t.pending.size(), 3u);
  EXPECT_EQ(t.done_before, 0u);
  const std::vector<std::string> first{"dem3d", "chute", "--set", "6", "--hb", "1.0", "--seed", "1", "--time", "6",
                                       "--quiet", "--threads", "2", "--out", (out / "cases" / "hb1.0").string()};
  EXPECT_EQ(t.pending[0].argv, first);
  EXPECT_EQ(read_all(out / "cases" / "hb1.0" / "command.txt"),
            "dem3d chute --set 6 --hb 1.0 --seed 1 --time 6 --quiet --threads 2\n");

  std::ofstream(out / "cases" / "hb1.4" / "checkpoint.bin") << "x";
  std::ofstream(out / "cases" / "hb1.8" / "summary.json") << R"({"dim": 3, "flow_state": "steady", "inputs": {}})";
  t = plan_sweep_tasks(run);
  EXPECT_EQ(t.done_before, 1u);
  ASSERT_EQ(t.pending.size(), 2u);
  const std::vector<std::string> restart{"dem3d", "chute", "--restart", (out / "cases" / "hb1.4").string(),
                                         "--threads", "2", "--quiet"};
  EXPECT_EQ(t.pending[1].argv, restart);

  SweepRun other = three_cases(out, {"--time", "8"});
  try {
    plan_sweep_tasks(other);
    ADD_FAILURE() << "another sweep's folder accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds another sweep: case hb1.0"), std::string::npos) << e.what();
  }
  SweepRun collect = three_cases(out, {});
  collect.collect = true;
  t = plan_sweep_tasks(collect);
  EXPECT_TRUE(t.pending.empty());
  EXPECT_EQ(t.done_before, 1u);
}

// --emit: one resumable command a case, and a job array over them; the
// list of another sweep is not replaced.
TEST(EmitSweep, ResumableCommandsAndAJobArray) {
  TempDir tmp;
  const fs::path out = tmp.path() / "sweep";
  SweepRun run = three_cases(out, {"--threads", "3"});
  std::ostringstream said;
  emit_sweep(run, SlurmSettings{}, said);
  const std::string lines = read_all(out / "cases.txt");
  std::istringstream in(lines);
  const std::string exe = fs::canonical(run.executable).string();
  int n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    const std::string dir = (fs::canonical(out) / "cases" / run.cases[n].name).string();
    EXPECT_EQ(line.rfind("if [ -s " + dir + "/summary.json ]; then :; elif [ -s " + dir + "/checkpoint.bin ]; then " + exe +
                             " chute --restart " + dir + " --threads 3 --quiet > ",
                         0),
              0u)
        << line;
    EXPECT_NE(line.find("else " + exe + " chute --set 6 --hb " + run.cases[n].parameters[0].second +
                        " --seed 1 --threads 3 --out " + dir + " --quiet > " + dir + "/log.txt 2>&1; fi"),
              std::string::npos)
        << line;
  }
  EXPECT_EQ(n, 3);
  const std::string sbatch = read_all(out / "sweep.sbatch");
  EXPECT_NE(sbatch.find("#SBATCH --array=1-3%16\n"), std::string::npos) << sbatch;
  EXPECT_NE(sbatch.find("#SBATCH --cpus-per-task=3\n"), std::string::npos) << sbatch;
  EXPECT_EQ(sbatch.find("--partition"), std::string::npos);
  EXPECT_NE(said.str().find("3 cases written to"), std::string::npos) << said.str();

  run.cases.pop_back();
  EXPECT_THROW(emit_sweep(run, std::nullopt, said), InputError);
  SlurmSettings bad;
  bad.cpus = 0;
  EXPECT_THROW(emit_sweep(three_cases(tmp.path() / "other", {}), bad, said), InputError);
  EXPECT_FALSE(fs::exists(tmp.path() / "other" / "cases.txt"));
}

}  // namespace
}  // namespace dem
