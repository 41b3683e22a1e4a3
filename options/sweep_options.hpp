#pragma once
/** @file
 * @brief The options of `sweep` (its own; the others go on to every chute
 *  run), one row each (OptionRow).
 */
#include <boost/program_options.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/chute/sweep_runner.hpp"
#include "options/option_table.hpp"

namespace dem::options {

/** @brief What the sweep's own options set (their defaults). */
struct SweepOptions {
  int set = 0;                    ///< unset unless given (required)
  std::vector<std::string> vary;  ///< NAME=V1,V2,...
  std::string seeds = "1";
  int jobs = 0;                   ///< unset unless given: the cores
  std::string out_dir;
  std::vector<std::string> only;
  bool list = false, collect = false;
  std::string emit;               ///< empty: run here
  int slurm_array_max = SlurmSettings{}.array_max;
  std::string slurm_time = SlurmSettings{}.time;
  int slurm_cpus = 0;             ///< unset unless given: the cases' --threads
  std::string slurm_mem = SlurmSettings{}.mem, slurm_partition, slurm_account;

  /// The Slurm settings of --emit slurm (`vm`: whether --slurm-cpus was given).
  SlurmSettings slurm(const boost::program_options::variables_map& vm) const;
};

/** @brief The rows of the sweep's options, in the order of `--help`. */
std::span<const OptionRow<SweepOptions>> sweep_option_rows();

}  // namespace dem::options
