#pragma once
/** @file
 * @brief What every command does the same way: its warnings on stderr, the
 *  `--vtk FILE.vtp` option, `--threads`, an output file's extension.
 */
#include <iostream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/engine/threads.hpp"

namespace dem::apps {

/** @brief `WHO: warning: TEXT` on stderr (WHO: "dem3d chute", ...). */
inline void print_warning(const std::string& who, const std::string& text) {
  if (!text.empty()) std::cerr << who << ": warning: " << text << "\n";
}
inline void print_warnings(const std::string& who, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) print_warning(who, w);
}

/** @brief The help of `--vtk` (roughness, base). */
inline const char* vtk_option_help(int dim) {
  return dim == 3 ? "write the particles to FILE.vtp and the voids to FILE_voids.vtp (ParaView)"
                  : "write the particles to FILE.vtp (ParaView)";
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
