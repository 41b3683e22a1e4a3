#pragma once
/** @file
 * @brief The cases of a parameter sweep: a Table I set's parameter list
 *  (the `#@` lines of its preset) times the axes asked for, times seeds.
 */
#include <string>
#include <utility>
#include <vector>

namespace dem {

/** @brief One varied option and its values (`hb` and 1.0, 1.2, ...). */
struct SweepAxis {
  std::string option;               ///< a `chute` option, without the dashes
  std::vector<std::string> values;  ///< as written
};

/** @brief One run of a sweep. */
struct SweepCase {
  std::string name;               ///< directory name, unique, e.g. "phi0.5_eps0.2_seed1"
  std::vector<std::string> args;  ///< options for `chute` (e.g. "--phi", "0.5", "--eps", "0.2", "--seed", "1")
  /// The varied parameters, (option, value), in the order of the axes.
  std::vector<std::pair<std::string, std::string>> parameters;
};

/** @brief The parameter list of a preset file: `#@ case = OPTIONS` lines
 *  (explicit cases) and `#@ axis NAME = V1 V2 ...` lines (a Cartesian
 *  product); no such line means one case. @throws IoError, InputError
 *  naming the file and line. */
struct SweepDefinition {
  std::vector<std::vector<std::string>> cases;  ///< explicit option lists
  std::vector<SweepAxis> axes;
};
SweepDefinition read_sweep_definition(const std::string& preset_path);

/** @brief Parses `NAME=V1,V2,...` (a `--vary` value). @throws InputError. */
SweepAxis parse_sweep_axis(const std::string& text);

/** @brief Parses `1,2,3` (a `--seeds` value): non-negative integers below
 *  2^32. @throws InputError naming the bad one. */
std::vector<unsigned> parse_sweep_seeds(const std::string& text);

/** @brief The cases: explicit cases x the axes (an extra axis replaces the
 *  definition's axis of the same option) x seeds, in a fixed order.
 *  @throws InputError for no seeds or an axis without values. */
std::vector<SweepCase> plan_sweep(const SweepDefinition& definition,
                                  const std::vector<SweepAxis>& extra_axes,
                                  const std::vector<unsigned>& seeds);

}  // namespace dem
