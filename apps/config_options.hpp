#pragma once
/** @file
 * @brief ChuteConfig's table (chute_config_fields) as Boost options: the
 *  one place a configuration option is declared for `chute` and `analyze`.
 */
#include <boost/program_options.hpp>
#include <map>
#include <string>
#include <vector>

#include "core/chute/chute_config.hpp"

namespace dem::apps {

/** @brief Adds the options of ChuteConfig's fields to `opts`, bound to `c`
 *  and defaulting to its values (set `c.theta_deg` to the dimension's
 *  default first). `only`: those options, in the table's order (empty:
 *  every field); `help`: another text for an option whose meaning differs
 *  in the command (analyze: the run's values, reported only). */
void add_chute_config_options(boost::program_options::options_description& opts, ChuteConfig& c,
                              const std::vector<std::string>& only = {},
                              const std::map<std::string, std::string>& help = {});

/** @brief Prints `option = value` for each field that belongs to the run
 *  `c` (ChuteConfigField::applies_to), as a --config file reads them. */
void print_chute_config(std::ostream& out, const ChuteConfig& c);

}  // namespace dem::apps
