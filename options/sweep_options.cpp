#include "options/sweep_options.hpp"

#include <array>

namespace dem::options {

namespace {

constexpr const char* emits[] = {"commands", "slurm"};
bool on_slurm(const SweepOptions& o) { return o.emit == "slurm"; }
constexpr const char* for_slurm = "--emit slurm";
bool run_here(const SweepOptions& o) { return o.emit.empty(); }
constexpr const char* for_run_here = "a sweep run here, not with --emit (the emitted commands run one case each)";

using O = SweepOptions;
const std::array<OptionRow<O>, 15> rows{{
    {"set", &O::set, "the Table I set (data/presets: its parameter list, '#@' lines)", false, at_least(1.0)},
    {"vary", &O::vary, "NAME=V1,V2,...: vary a chute option (replaces the set's axis of that name; repeatable)"},
    {"seeds", &O::seeds, "seeds of every case (insertion and base)"},
    {"jobs", &O::jobs, "cases at once (default: the number of cores)", false, at_least(1.0), {}, run_here,
     for_run_here},
    {"out", &O::out_dir, "sweep directory: cases/NAME/, results.csv, figures", false},
    {"only", &O::only, "run only the cases whose name contains this (repeatable: any of them)"},
    {"list", &O::list, "print the cases and exit"},
    {"collect", &O::collect, "run nothing: write results.csv and the figures from the cases already in --out", true,
     any_number, {}, run_here, "a sweep's own folder, not with --emit (collect after the emitted commands ran)"},
    {"emit", &O::emit,
     "commands|slurm: run nothing, write --out/cases.txt (one resumable command a case; run them anywhere, "
     "e.g. xargs -P 4 -I{} sh -c {} < cases.txt) and, for slurm, --out/sweep.sbatch (a job array over them); "
     "then the same sweep with --collect",
     false, any_number, emits},
    {"slurm-array-max", &O::slurm_array_max, "slurm: array tasks at once (--array=1-N%M)", true, at_least(1.0), {},
     on_slurm, for_slurm},
    {"slurm-time", &O::slurm_time, "slurm: time limit of a case", true, any_number, {}, on_slurm, for_slurm},
    {"slurm-cpus", &O::slurm_cpus, "slurm: cpus per case (default: the cases' --threads, else 1)", false,
     at_least(1.0), {}, on_slurm, for_slurm},
    {"slurm-mem", &O::slurm_mem, "slurm: memory of a case", true, any_number, {}, on_slurm, for_slurm},
    {"slurm-partition", &O::slurm_partition, "slurm: the partition", false, any_number, {}, on_slurm, for_slurm},
    {"slurm-account", &O::slurm_account, "slurm: the account", false, any_number, {}, on_slurm, for_slurm},
}};

}  // namespace

std::span<const OptionRow<SweepOptions>> sweep_option_rows() { return rows; }

SlurmSettings SweepOptions::slurm(const boost::program_options::variables_map& vm) const {
  SlurmSettings s;
  if (given(vm, "slurm-cpus")) s.cpus = slurm_cpus;
  s.array_max = slurm_array_max;
  s.time = slurm_time;
  s.mem = slurm_mem;
  s.partition = slurm_partition;
  s.account = slurm_account;
  return s;
}

}  // namespace dem::options
