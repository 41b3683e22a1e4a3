#pragma once
/** @file
 * @brief ParticleTable: the particles of a foreign or own particle file, as
 *  the file gives them (its axes, its units), before they become a base in
 *  this project's frame (core/io/base_file.hpp).
 *
 * Every reader of core/io/particle_files/ fills one; the columns a file does
 * not have stay empty. Coordinates always have three components (a file with
 * x and y only has z = 0, `n_coords = 2`).
 */
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/roughness/convention.hpp"

namespace dem {

/** @brief One axis of the simulation box as a particle file states it. */
struct AxisBounds {
  bool known = false;          ///< the file gives lo and hi
  double lo = 0.0, hi = 0.0;   ///< file units
  /// Whether the file says the axis is periodic (a LAMMPS dump's `pp`);
  /// `periodic_known = false` when the format does not record it.
  bool periodic = true;
  bool periodic_known = false;
};

/** @brief The particles of one frame of a particle file, in the file's frame. */
struct ParticleTable {
  std::string path;    ///< the file, for messages
  std::string format;  ///< the reader's format name (`lammps-dump`, ...)
  int n_coords = 3;    ///< coordinates the file has: 2 (x, y) or 3
  std::vector<std::array<double, 3>> position;  ///< file units
  std::vector<double> diameter;                 ///< file units
  std::vector<std::array<double, 3>> velocity;  ///< empty unless the file has it
  std::vector<std::array<double, 3>> omega;     ///< angular velocity; empty unless the file has it
  std::vector<long long> id;                    ///< empty unless the file has it
  std::vector<int> type;                        ///< empty unless the file has it
  std::vector<int> fixed;                       ///< 0/1; empty unless the file has it
  std::vector<int> label;                       ///< layer labels (this project's CSV)
  /// The line of each particle in the file (1-based), for messages; empty
  /// for formats read through a library (VTK).
  std::vector<std::size_t> line;
  std::array<AxisBounds, 3> box;
  /// Periodic lengths of the lateral axes, in the file's order, where the
  /// file gives lengths only (this project's CSV `# box L W`).
  std::vector<double> lateral_lengths;
  std::optional<double> wall;                ///< `# wall`: flat plane, along the vertical axis
  std::size_t wall_line = 0;                 ///< the line of `# wall`
  /// The columns were assumed (a plain-text file without a header): x y z r.
  bool assumed_columns = false;
  std::optional<CriticalModel> critical;     ///< `# critical`
  /// The file is in this project's frame (y up, x stream-wise): its own CSV,
  /// and the `.vtp` and `.data` files it writes.
  bool project_frame = false;
  std::optional<long long> timestep;         ///< the frame read (dumps)
  std::optional<double> time;                ///< the frame's time (MercuryDPM)
  std::size_t n_frames = 1;                  ///< frames in the file
  std::optional<double> unit_scale;          ///< metres per file unit, where the file says (LAMMPS `units`)
  std::vector<std::string> notes;            ///< what the reader assumed, for the report

  std::size_t size() const { return position.size(); }
};

}  // namespace dem
