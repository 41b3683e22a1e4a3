#pragma once
/** @file
 * @brief A series of particle snapshots of one run, made by this program or
 *  another (LAMMPS and LIGGGHTS dumps, one or many frames a file; VTK files
 *  listed by a ParaView `.pvd` collection, as `chute` writes; MercuryDPM
 *  `.data` frames), in time order: what `analyze` reads.
 */
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/io/base_file.hpp"
#include "core/io/particle_files/particle_table.hpp"

namespace dem {

/** @brief One snapshot: a frame of a file, and its time. */
struct SnapshotRef {
  std::string path;
  std::size_t frame = 0;   ///< frame within the file
  double time = 0.0;       ///< s
  ParticleFormat format = ParticleFormat::automatic;
  /// The time is the frame's timestep times the `dt` given (a dump without `ITEM: TIME`).
  bool time_from_dt = false;
};

/** @brief The snapshots named by `pattern`: a glob (`DIR/dump.*`), one
 *  file of one or more frames, or a `.pvd` collection; sorted by time. A
 *  dump frame's time is its `ITEM: TIME` where the dump has it, else its
 *  timestep times `dt`.
 *  @throws InputError naming the pattern when it matches nothing, a file of
 *  no snapshot format, VTK files without a `.pvd` to time them, or two
 *  snapshots at the same time. */
std::vector<SnapshotRef> list_snapshots(const std::string& pattern, double dt);

/** @brief The files of `pattern` (one '*', which each file name fills with
 *  its timestep: `DIR/contacts.*.gz`) by their timestep; empty when none
 *  matches. @throws InputError for a pattern without exactly one '*' in its
 *  file name, or a match whose '*' is not a timestep. */
std::map<long long, std::string> files_by_timestep(const std::string& pattern);

/** @brief Reads every snapshot of `refs` in order, calling `visit` with its
 *  particles (file frame) and time; each file is opened once.
 *  @throws InputError `path:line:` for bad content. */
void for_each_snapshot(const std::vector<SnapshotRef>& refs,
                       const std::function<void(ParticleTable&, double)>& visit);

}  // namespace dem
