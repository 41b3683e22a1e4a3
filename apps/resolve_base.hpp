#pragma once
/** @file
 * @brief How chute turns its options into a base (`--base FILE`,
 *  `--base-type T`, or the built-in example, then fitted to the chute box),
 *  and the generator options that `base` and the Python module's
 *  generate_base share. `roughness` reads its `--base` file through the
 *  same reader (core/io/base_file.hpp) but keeps the base's own box, with
 *  `--box-x`/`--box-z` in metres, since it has no chute box.
 */
#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/bases/generate.hpp"
#include "core/chute/chute_output.hpp"
#include "options/base_request_options.hpp"

namespace dem::apps {

/** @brief Declares the base options (`--base` with the reading options of
 *  apps/base_file_options.hpp, `--base-type` with the generator options,
 *  `--base-seed`, `--length`, `--width`). */
template <int Dim>
void add_base_options(boost::program_options::options_description& opts);

/** @brief The preset file of Table I's Set `set` for dimension `dim`
 *  (`data/presets/2d|3d/setN.cfg`). @throws InputError naming the
 *  dimension that has the set, or that Table I has none such. */
std::string preset_path(int dim, int set);

/** @brief The file of `--protocol NAME` (data/protocols/NAME.cfg: a named
 *  set of options, docs/paper-discrepancies.md). @throws InputError naming
 *  the protocols there are; IoError without the folder. */
std::string protocol_path(const std::string& name);

/** @brief The base of a run, as its options name it: `--base FILE` (any
 *  format of core/io/base_file.hpp, read with the reading options; how it
 *  was read and its warnings are appended to `warnings`), `--base-type T` (generated, core/bases/generate.hpp,
 *  with `d = d_p / Phi` and the box `--length x --width` d_p, default
 *  30 x 10), or, without either, the built-in example
 *  (example_base<Dim>()). A file without a `# box` line gives a box of
 *  zero lengths (fit_base_to_box() then needs `--length`).
 *  @param[in] dp flow-particle diameter, m; @param[in] phi Phi (0: 1)
 *  @throws InputError, IoError naming the file. */
template <int Dim>
Base<Dim> resolve_base(const boost::program_options::variables_map& vm, std::vector<std::string>& warnings,
                       double dp = 0.005, double phi = 0.0);

/** @brief `--length L` (`--width W` in 3D), in flow-particle diameters
 *  `dp`, as the lengths of dem::fit_base_to_box (core/bases/base_checks.hpp),
 *  which fits the base to that box. @throws InputError naming the option. */
template <int Dim>
void fit_base_to_box(Base<Dim>& base, const boost::program_options::variables_map& vm, double dp,
                     std::vector<std::string>& warnings);


extern template void add_base_options<2>(boost::program_options::options_description&);
extern template void add_base_options<3>(boost::program_options::options_description&);
extern template Base<2> resolve_base<2>(const boost::program_options::variables_map&,
                                        std::vector<std::string>&, double, double);
extern template Base<3> resolve_base<3>(const boost::program_options::variables_map&,
                                        std::vector<std::string>&, double, double);
extern template void fit_base_to_box<2>(Base<2>&, const boost::program_options::variables_map&,
                                        double, std::vector<std::string>&);
extern template void fit_base_to_box<3>(Base<3>&, const boost::program_options::variables_map&,
                                        double, std::vector<std::string>&);

}  // namespace dem::apps
