#pragma once
/** @file
 * @brief The engine options of `chute` (`--engine`, `--ranks`, `--lammps-*`,
 *  `--dump-interval`, `--dry-run`), one row each (OptionRow), and the
 *  LammpsRun they make.
 */
#include <boost/program_options.hpp>
#include <span>
#include <string>

#include "core/chute/chute_config.hpp"
#include "core/chute/lammps_engine.hpp"
#include "options/option_table.hpp"

namespace dem::options {

/** @brief What the engine options set (their defaults). */
struct EngineOptions {
  std::string engine = "dem";
  int ranks = 1;
  std::string lammps_command;  ///< empty: lammps_command()'s default
  std::string lammps_damping = "tsuji";
  double dump_interval = 0.0;  ///< unset unless given: the dimension's default
  double lammps_stall = LammpsRun{}.stall_seconds;
  bool dry_run = false;
  bool on_lammps() const { return engine == "lammps"; }
};

/** @brief The rows of the engine options, in the order of `--help`. */
std::span<const OptionRow<EngineOptions>> engine_option_rows();

/** @brief Declares them, bound to `o`. */
void add_engine_options(boost::program_options::options_description& opts, EngineOptions& o);

/** @brief The rows' checks, then the LammpsRun of `o` for a run of `c`:
 *  `--damping paper-literal` writes LAMMPS's `mass_velocity` damping (no
 *  `--lammps-damping` then), and the restitutions of `c` must be reachable
 *  by `damping tsuji` (checked before settling).
 *  @throws InputError naming the option. */
LammpsRun lammps_run(const boost::program_options::variables_map& vm, const EngineOptions& o, const ChuteConfig& c);

}  // namespace dem::options
