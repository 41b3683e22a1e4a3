#pragma once
/** @file
 * @brief The columns of a column-oriented particle file (CSV, plain text,
 *  LAMMPS dumps): what each field of a row means, read from the file's
 *  header (or `--columns`), and the row parser they all share.
 */
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/particle_files/particle_table.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

/** @brief What a column holds. `xs, ys, zs` are LAMMPS's scaled coordinates
 *  (fractions of the box). */
enum class Column { x, y, z, xs, ys, zs, diameter, radius, id, type, fixed, layer, vx, vy, vz, wx, wy, wz, ignored };

/** @brief Which names a file kind uses for its columns.
 *  - `csv`: this project's CSV; unknown names are refused (a typo must not
 *    pass silently): x y z d diameter r radius id type fixed layer vx vy vz;
 *  - `text`: a header of plain text (`# x y z r`, Yade's `#format x_y_z_r`,
 *    `--columns`): the same names, others ignored;
 *  - `dump`: LAMMPS/LIGGGHTS `ITEM: ATOMS` names: x/xu, xs/xsu (scaled),
 *    radius, diameter, id, type, vx..., omegax..., others ignored. */
enum class ColumnNames { csv, text, dump };

/** @brief The meaning of a column name, or nullopt when `names` refuses it. */
std::optional<Column> column_named(std::string_view name, ColumnNames names);

/** @brief The columns of a file's rows. */
struct ColumnLayout {
  std::vector<Column> field;       ///< per field of a row
  std::vector<std::string> name;   ///< the names as the file writes them

  /// Index of the field holding `c`, -1 if none.
  int index(Column c) const;
  bool has(Column c) const { return index(c) >= 0; }
};

/** @brief The layout of the header `names` (one per field).
 *  @param[in] n_coords_wanted 2 for a file of x, y only allowed, else 3
 *  @throws InputError `path:line:` for an unknown name (csv), a name given
 *  twice, a missing coordinate or a missing radius/diameter column. */
ColumnLayout make_layout(const std::vector<std::string_view>& names, ColumnNames kind,
                         const TextFile& file, std::size_t line, int n_coords_wanted);

/** @brief Parses one row (`fields`, as many as the layout has) into the end
 *  of `table`, which the first row sizes (columns present or not).
 *  @throws InputError `path:line: column 'c': ...` for a non-number, NaN or
 *  infinity, a non-positive radius/diameter, a bad integer. */
void append_row(const TextFile& file, const std::vector<std::string_view>& fields,
                const ColumnLayout& layout, ParticleTable& table);

/** @brief Prepares `table` for rows of `layout` (which optional columns it
 *  fills), reserving `n` rows. */
void start_table(const ColumnLayout& layout, std::size_t n, ParticleTable& table);

}  // namespace dem
