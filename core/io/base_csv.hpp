#pragma once
/** @file
 * @brief Base files: CSV with a header row, columns `x,y,z,d[,layer]` (3D)
 *  or `x,y,d[,layer]` (2D) in any order, SI units, y vertical.
 *
 * Lines starting with `#` are comments; `# box L W` (3D) or `# box L` (2D)
 * gives the periodic box lengths, `# wall Y` the height of the flat plane
 * under the base (optional; a file with no particle must give it: the flat
 * base of Set 9), `# critical staggered|arcs|standard DELTA` the critical-void
 * model the base is built for (section IV.D; optional, default standard).
 * Blank lines are ignored.
 */
#include <string>

#include "core/geometry/base.hpp"
#include "core/io/base_file.hpp"

namespace dem {

/** @brief Reads a base file of this project's CSV (read_base_file with
 *  the format `csv`).
 *  @throws IoError when the file cannot be read; InputError naming the file,
 *  line and problem for a missing or extra column, a non-number, NaN or
 *  infinity, a non-positive diameter, a non-integer layer label, a bad box
 *  line, or no particle at all. */
template <int Dim>
BaseFile<Dim> read_base_csv(const std::string& path);

/** @brief Writes a base file (with its box line and layer labels when the
 *  base has them), atomically: to a temporary file renamed into place.
 *  @throws IoError. */
template <int Dim>
void write_base_csv(const Base<Dim>& base, const std::string& path);

extern template BaseFile<2> read_base_csv<2>(const std::string&);
extern template BaseFile<3> read_base_csv<3>(const std::string&);
extern template void write_base_csv<2>(const Base<2>&, const std::string&);
extern template void write_base_csv<3>(const Base<3>&, const std::string&);

}  // namespace dem
