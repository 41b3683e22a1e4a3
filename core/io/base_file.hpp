#pragma once
/** @file
 * @brief A base from any particle file (this project's CSV, plain text,
 *  LAMMPS data and dump files, VTK, MercuryDPM), in this project's frame:
 *  the choice of the particles that are the base (`--types`,
 *  `--fixed-only`, `--below`), of the axes (`--vertical`, `--streamwise`;
 *  detected when not given), of the units (`--scale`), the box and its
 *  periodicity from the file; and the writers (CSV, LAMMPS data, VTK).
 *
 * The internal frame is x stream-wise, y up, z span-wise: the file's
 * stream-wise axis becomes x, its vertical (with its sign) y, the remaining
 * axis z. A permutation may mirror the base, which leaves R_a and a flow
 * over it unchanged.
 */
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/io/particle_files/lammps_dump.hpp"
#include "core/io/particle_files/particle_format.hpp"
#include "core/io/particle_files/particle_table.hpp"

namespace dem {

/** @brief A file axis with a sense: `z`, `-z`. */
struct AxisChoice {
  int axis = 1;  ///< 0, 1, 2 for x, y, z
  int sign = 1;  ///< -1: the base's normal points down the axis
  /** @brief Parses `x|y|z|-x|-y|-z` (`allow_sign` false: no sign).
   *  @throws InputError naming `option`. */
  static AxisChoice parse(const std::string& text, const std::string& option, bool allow_sign);
  std::string name() const;
};

/** @brief How a base file is read (the options of the `Base files` table). */
struct BaseReadOptions {
  ParticleFormat format = ParticleFormat::automatic;
  std::optional<AxisChoice> vertical;   ///< `--vertical`
  std::optional<int> streamwise;        ///< `--streamwise`, a file axis
  std::vector<int> types;               ///< `--types`: keep these types only
  bool fixed_only = false;              ///< `--fixed-only`
  std::optional<double> below;          ///< `--below H`: centres below H (file units, along the vertical)
  FrameChoice frame;                    ///< `--frame` (dumps, MercuryDPM)
  std::vector<std::string> columns;     ///< `--columns` (plain text)
  std::optional<double> scale;          ///< metres per file unit (`--scale`, `--length-unit`)
  std::string scale_option = "--scale"; ///< how the scale was given, for messages
};

/** @brief Where a base came from and what was done to read it: the report's
 *  `source` object. */
struct BaseSource {
  std::string path;
  std::string format;
  std::string frame;            ///< "timestep 2000 (last of 3)", or empty
  std::size_t n_in_file = 0;    ///< particles in the frame read
  std::size_t n_taken = 0;      ///< of them, the base
  std::string selection;        ///< which were taken ("all", "types 1,3", ...)
  std::string vertical;         ///< the file axis that is up: "z", "-z"
  std::string vertical_reason;  ///< how it was chosen
  std::string streamwise, spanwise;  ///< the file axes that became x and z
  double scale = 1.0;           ///< metres per file unit
  std::vector<std::string> periodic;  ///< per lateral axis (x, z): "periodic", "bounded", ...
  std::vector<std::string> notes;
  std::vector<std::string> warnings;
};

/** @brief How a file's coordinates become this project's frame: the
 *  choice base_from_table made, to read further files of the same run
 *  (the snapshots of `analyze`) the same way. */
struct FileFrame {
  int streamwise = 0, vertical = 1, spanwise = 2;  ///< file axes of x, y, z
  int sign = 1;                                    ///< of the vertical
  std::array<double, 2> origin{0.0, 0.0};          ///< file coordinates of x = 0, z = 0
  double scale = 1.0;                              ///< metres per file unit

  /** @brief A position of the file in this project's frame (m). */
  template <int Dim>
  typename DimTraits<Dim>::Vec position(const std::array<double, 3>& p) const {
    typename DimTraits<Dim>::Vec x;
    x[0] = (p[streamwise] - origin[0]) * scale;
    x[1] = sign * p[vertical] * scale;
    if constexpr (Dim == 3) x[2] = (p[spanwise] - origin[1]) * scale;
    return x;
  }
  /** @brief A velocity (any vector) of the file in this project's frame:
   *  permuted, signed and scaled, not shifted. */
  template <int Dim>
  typename DimTraits<Dim>::Vec vector(const std::array<double, 3>& v) const {
    typename DimTraits<Dim>::Vec x;
    x[0] = v[streamwise] * scale;
    x[1] = sign * v[vertical] * scale;
    if constexpr (Dim == 3) x[2] = v[spanwise] * scale;
    return x;
  }
};

/** @brief A base read from a file, with whether the file gave the box. */
template <int Dim>
struct BaseFile {
  Base<Dim> base;
  bool has_box = false;
  BaseSource source;
  FileFrame frame;
};

/** @brief Reads the base in `path` (format from `options`, else detected
 *  from the content).
 *  @throws IoError when the file cannot be read; InputError `path:line:
 *  what` for bad content, a file that matches no format (naming the first
 *  line and the formats tried), an ambiguous vertical axis, a selection of
 *  no particle, a particle outside a periodic box by more than its length. */
template <int Dim>
BaseFile<Dim> read_base_file(const std::string& path, const BaseReadOptions& options = {});

/** @brief The particles of a table as a base of this project's frame (the
 *  second half of read_base_file, for tables read otherwise). */
template <int Dim>
BaseFile<Dim> base_from_table(ParticleTable table, const BaseReadOptions& options);

/** @brief The format a base is written in: `format` unless automatic, else
 *  from the extension (`.csv`, `.data`, `.vtp`). @throws InputError naming
 *  `option` for another extension or a format with no writer. */
ParticleFormat output_format(const std::string& path, ParticleFormat format, const std::string& option);

extern template BaseFile<2> read_base_file<2>(const std::string&, const BaseReadOptions&);
extern template BaseFile<3> read_base_file<3>(const std::string&, const BaseReadOptions&);
extern template BaseFile<2> base_from_table<2>(ParticleTable, const BaseReadOptions&);
extern template BaseFile<3> base_from_table<3>(ParticleTable, const BaseReadOptions&);

}  // namespace dem
