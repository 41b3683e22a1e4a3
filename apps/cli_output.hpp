#pragma once
/** @file
 * @brief What every command does the same way: its warnings on stderr, the
 *  `--vtk FILE.vtp` option, `--threads`, an output file's extension.
 */
#include <iostream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/warnings.hpp"
#include "core/engine/threads.hpp"
#include "core/io/base_picture.hpp"

namespace dem::apps {


/** @brief The help of `--vtk` (roughness, base). */
inline const char* vtk_option_help(int dim) {
  return dim == 3 ? "write the particles to FILE.vtp and the voids to FILE_voids.vtp (ParaView)"
                  : "write the particles to FILE.vtp (ParaView)";
}

/** @brief The help of `--png` (roughness, base). */
inline const char* png_option_help(int dim) {
  return dim == 3 ? "draw the base into FILE.png: the top layer's voids coloured by R_aij under the particles "
                    "(top view, as the paper's Fig. 8, 10; gnuplot, offscreen)"
                  : "draw the base into FILE.png: the discs and the top layer's gaps coloured by R_aij (side view; "
                    "gnuplot, offscreen)";
}

/** @brief Draws the base into `path` (write_base_png).
 *  @throws IoError when the picture could not be made (an asked-for output). */
template <class Base, class Report>
void draw_base_png(const Base& base, const Report& report, const std::string& path) {
  if (const std::string why = write_base_png(base, report, path); !why.empty())
    throw IoError("--png " + path + ": " + why);
}

/** @brief `path`, when it ends in `ext`; checked before any work is done.
 *  @throws InputError naming `--option`. */
inline const std::string& require_extension(const std::string& path, const std::string& ext, const char* option) {
  if (!path.ends_with(ext))
    throw InputError(std::string("--") + option + ": the file name must end in " + ext + ", got '" + path + "'");
  return path;
}

/** @brief `--threads N`: N >= 1, placed by set_threads.
 *  @return the placement (for a summary). @throws InputError. */
inline std::string use_threads(int threads) {
  if (threads < 1) throw InputError("--threads must be at least 1");
  return set_threads(threads);
}

}  // namespace dem::apps
