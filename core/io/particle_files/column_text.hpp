#pragma once
/** @file
 * @brief Column text files: this project's CSV (`csv`) and plain text with
 *  one particle a line (`xyzr`: Yade's `export.text`, `x y z r` files).
 */
#include <string>
#include <vector>

#include "core/io/particle_files/particle_table.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

/** @brief Reads this project's CSV: a header row naming the columns (x,y,z,d
 *  in 3D, x,y,d in 2D, any order; also radius/r, diameter, id, type, fixed,
 *  layer, vx, vy, vz), rows separated by commas, and the `# box`, `# wall`,
 *  `# critical` lines (core/io/base_csv.hpp). Unknown columns are refused.
 *  @param[in] dim 2 or 3: the columns a base of that dimension has
 *  @throws InputError `path:line: what`. */
ParticleTable read_csv_table(TextFile& file, int dim);

/** @brief Reads plain text, one particle a line, fields separated by blanks
 *  or commas, lines starting with `#` comments. The columns are, in order of
 *  precedence: `columns` (`--columns x,y,z,r`), the last `#` line before the
 *  data whose words are column names (`# x y z r`, Yade's `#format
 *  x_y_z_r`), else `x y z r` for four fields (`x y r` for three).
 *  @throws InputError `path:line: what`. */
ParticleTable read_xyzr_table(TextFile& file, const std::vector<std::string>& columns);

}  // namespace dem
