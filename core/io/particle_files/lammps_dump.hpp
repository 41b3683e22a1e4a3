#pragma once
/** @file
 * @brief LAMMPS and LIGGGHTS text dumps (`dump custom`; `dump atom` has no size column), plain
 *  or gzip-compressed: frames of `ITEM: TIMESTEP`, `ITEM: NUMBER OF ATOMS`,
 *  `ITEM: BOX BOUNDS` (with the boundary flags: `pp` periodic, `f`, `s`,
 *  `m` bounded) and `ITEM: ATOMS` with the column names.
 */
#include <optional>
#include <string>
#include <vector>

#include "core/io/particle_files/particle_table.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

/** @brief Which frame of a file of several: the first, the last, or the one
 *  of a timestep. */
struct FrameChoice {
  enum class Kind { first, last, timestep };
  Kind kind = Kind::last;
  long long timestep = 0;
  /** @brief Parses `first`, `last` or a timestep. @throws InputError naming `--frame`. */
  static FrameChoice parse(const std::string& text);
  std::string describe() const;
};

/** @brief One frame's header in a dump, where its atoms start. */
struct DumpFrame {
  long long timestep = 0;
  std::optional<double> time;    ///< `ITEM: TIME` (dump_modify time yes), s
  std::size_t n_atoms = 0;
  std::size_t box_offset = 0;    ///< byte offset of the `ITEM: BOX BOUNDS` line
  std::size_t box_line = 0;      ///< its line number
  std::size_t header_line = 0;   ///< line of `ITEM: ATOMS`
};

/** @brief The frames of a dump (headers only; atoms skipped).
 *  @throws InputError `path:line:` for a malformed header or a frame with
 *  fewer atom lines than its header says. */
std::vector<DumpFrame> scan_dump_frames(TextFile& file);

/** @brief Reads one frame of a dump: coordinates (scaled ones converted with
 *  the frame's box), radius or diameter, and id, type, vx, vy, vz when the
 *  dump has them. @throws InputError `path:line: what`. */
ParticleTable read_dump_frame(TextFile& file, const DumpFrame& frame, std::size_t n_frames);

/** @brief The frame `choice` of the dump (default the last).
 *  @throws InputError naming the timesteps there are when it has no such. */
ParticleTable read_lammps_dump(TextFile& file, const FrameChoice& choice);

}  // namespace dem
