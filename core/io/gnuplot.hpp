#pragma once
/** @file
 * @brief Plots with gnuplot (Debian's gnuplot-nox): writes a script into a
 *  directory, runs it there one figure at a time, and moves each output
 *  into place atomically.
 */
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace dem {

/** @brief One figure of a gnuplot script: the file it draws and the
 *  commands that draw it (after the script's preamble), which must write
 *  `OUTPUT.tmp` and close it (`set output`). */
struct GnuplotFigure {
  std::string output;
  std::function<void(std::ostream&)> write;
};

/** @brief Writes `script` (the preamble, then each figure) into `dir`, for
 *  the user to rerun, and draws each figure in `dir` by a gnuplot of its
 *  own (the preamble, then the figure), so that one figure failing (a plot
 *  with no points) leaves the others drawn. Each figure's `OUTPUT.tmp` is
 *  renamed to `OUTPUT` when its gnuplot succeeds. An earlier run's outputs
 *  are removed first; no `.tmp` is left.
 *  @return "" on success, else a warning (gnuplot missing, or the figures
 *  not drawn and the log that says why): plots are an extra, never a
 *  reason to fail a run. @throws IoError when the script cannot be written. */
std::string run_gnuplot(const std::string& dir, const std::string& script,
                        const std::function<void(std::ostream&)>& preamble,
                        const std::vector<GnuplotFigure>& figures);

}  // namespace dem
