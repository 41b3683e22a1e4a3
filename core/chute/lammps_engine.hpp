#pragma once
/** @file
 * @brief `chute --engine lammps`: the chute case settled by this engine,
 *  handed to LAMMPS (serial or MPI, or any command, e.g. `srun lmp`) for
 *  the run after the tilt, its dumps analysed into the usual outputs.
 */
#include <string>

#include "core/chute/chute_experiment.hpp"
#include "core/chute/chute_output.hpp"
#include "core/io/lammps_case.hpp"

namespace dem {

/** @brief How LAMMPS is run. */
struct LammpsRun {
  int ranks = 1;
  /// The command; `{N}` is replaced by the ranks. Empty: `lmp`, or `mpirun
  /// -np {N} lmp` for several ranks.
  std::string command;
  bool dry_run = false;        ///< only write the data file and deck
  LammpsDamping damping = LammpsDamping::tsuji;  ///< how the deck writes the normal damping
  double dump_interval = 0.0;  ///< s between dumps (0: the default of the dimension)
  /// Wall seconds without a thermo line before the first after which LAMMPS
  /// is stopped as stalled; after the first, 20 times the usual interval
  /// between them (at least a minute).
  double stall_seconds = 600.0;
};

/** @brief The command that runs the deck. */
std::string lammps_command(const LammpsRun& run);

/** @brief Settles `e` with this engine, writes `DIR/lammps/case.data` and
 *  `in.chute`, runs LAMMPS there (progress from its thermo output), and
 *  analyses its dumps into `DIR` (summary.json with `engine: lammps`).
 *  @throws SimulationError with the last lines of LAMMPS's log when it
 *  fails (nothing analysed is written then); IoError. */
template <int Dim>
void run_on_lammps(ChuteExperiment<Dim>& e, const LammpsRun& run, ChuteOutputOptions output,
                   const std::string& program, bool progress);

extern template void run_on_lammps<2>(ChuteExperiment<2>&, const LammpsRun&, ChuteOutputOptions,
                                      const std::string&, bool);
extern template void run_on_lammps<3>(ChuteExperiment<3>&, const LammpsRun&, ChuteOutputOptions,
                                      const std::string&, bool);

}  // namespace dem
