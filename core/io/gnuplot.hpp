#pragma once
/** @file
 * @brief Plots with gnuplot (Debian's gnuplot-nox): writes a script into a
 *  directory, runs it there, and moves each output into place atomically.
 */
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace dem {

/** @brief Writes `script` (by `write`) into `dir` and runs gnuplot on it in
 *  `dir`. The script must write each file of `outputs` as `NAME.tmp`; those
 *  are renamed to `NAME` when gnuplot succeeds, and, when it fails part way,
 *  each SVG it finished (the figures before the failing one). An earlier
 *  run's `outputs` are removed first; no `.tmp` is left.
 *  @return "" on success, else a warning (gnuplot missing or failed): plots
 *  are an extra, never a reason to fail a run. @throws IoError when the
 *  script cannot be written. */
std::string run_gnuplot(const std::string& dir, const std::string& script,
                        const std::function<void(std::ostream&)>& write,
                        const std::vector<std::string>& outputs);

}  // namespace dem
