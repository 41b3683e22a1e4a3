#pragma once
/** @file
 * @brief The part of `analyze` that `chute --engine lammps` shares: a
 *  series of snapshots fed to a replayed chute experiment and its outputs
 *  written as `chute` writes them.
 */
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/chute/chute_experiment.hpp"
#include "core/io/base_file.hpp"
#include "core/chute/chute_output.hpp"
#include "core/io/snapshot_series.hpp"

namespace dem {

/** @brief What to analyse and how. */
template <int Dim>
struct AnalyzeJob {
  ChuteConfig config;                ///< g, theta, windows; dp and max_time are set from the snapshots
  Base<Dim> base;                    ///< in the snapshots' frame after `frame`
  FileFrame frame;                   ///< file coordinates -> this project's frame
  std::vector<SnapshotRef> snapshots;
  std::set<int> flow_types;          ///< empty: the particles not fixed (all, for one type)
  std::optional<double> tilt_time;   ///< default: the first snapshot's time
  std::optional<std::pair<double, double>> window;  ///< --window
  ChuteOutputOptions output;         ///< dir, plots, engine (base and replay are filled in)
  std::vector<std::string> warnings;
  std::vector<std::string> files = analyze_output_files;  ///< the summary's list of written files
  std::string dumps;                 ///< the pattern, for the summary
  /// The contact forces beside the snapshots (lammps_contacts.hpp), by the
  /// dumps' timesteps: the pairs and the wall's; empty: none (the stress is
  /// then the kinetic part alone).
  std::string contacts, wall_contacts;
  /// The force on the base at every step, averaged over intervals (the
  /// deck's `fix ave/time`, lammps_contacts.hpp); empty: none. With it the
  /// basal traction is its average over the rheology's window, not the
  /// snapshots' contacts'.
  std::string basal_force;
  std::string vertical;              ///< the files' vertical and why, for the summary
  bool progress = false;
  bool lock_output = true;           ///< false: the caller holds the folder's OutputLock
  std::string program;               ///< for messages
};

/** @brief Runs the job; prints the result as `chute` does.
 *  @throws InputError for snapshots that are not one run. */
template <int Dim>
ChuteResult analyze_snapshots(AnalyzeJob<Dim> job);

/** @brief The flow particles of a snapshot in the base's frame.
 *  @throws InputError without velocities, or for several types and no
 *  way to tell the flow (`flow_types`). */
template <int Dim>
typename ChuteExperiment<Dim>::Snapshot flow_snapshot(const ParticleTable& t, double time, const FileFrame& frame,
                                                     const std::set<int>& flow_types,
                                                     std::vector<std::size_t>* rows = nullptr);

/** @brief The contacts of a snapshot read from the deck's contact files
 *  (`pairs`, and `walls` when not empty), in the snapshot's flow indices
 *  (`rows`: the table row of each flow particle) and the base's frame: a
 *  contact with an atom that is not a flow particle is one with the base.
 *  @throws InputError for files of another timestep, ids the table lacks,
 *  or a frame in other units than SI (scale 1). */
template <int Dim>
std::vector<ContactSample<Dim>> snapshot_contacts(const ParticleTable& t, const std::vector<std::size_t>& rows,
                                                  const FileFrame& frame, const std::string& pairs,
                                                  const std::string& walls);

extern template ChuteResult analyze_snapshots<2>(AnalyzeJob<2>);
extern template ChuteResult analyze_snapshots<3>(AnalyzeJob<3>);

}  // namespace dem
