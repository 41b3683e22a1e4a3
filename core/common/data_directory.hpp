#pragma once
/** @file
 * @brief Where the data files are (slip thresholds, base presets): the one
 *  rule every program, the library and the Python module follow.
 *
 * In order: `$DEM_DATA_DIR` when set; the directory given to
 * set_data_directory (the Python module gives its installed one); the
 * installed data next to the running program (`<bindir>/../share/
 * base_roughness_dem`, found from `/proc/self/exe`, used when it holds
 * `slip_thresholds.json`); last, the source tree's `data/` the build was
 * configured from (a program run from its build tree).
 */
#include <string>

namespace dem {

/** @brief The data directory by the rule above. */
std::string data_directory();

/** @brief How data_directory() was chosen, for messages: "$DEM_DATA_DIR",
 *  "set by the caller", "installed beside the program", "the source tree". */
std::string data_directory_reason();

/** @brief Makes `path` the data directory unless `$DEM_DATA_DIR` is set
 *  (empty: back to the rule). For a library loaded from elsewhere than the
 *  programs, the Python module: it knows its own installed location. */
void set_data_directory(const std::string& path);

}  // namespace dem
