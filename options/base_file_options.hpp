#pragma once
/** @file
 * @brief The options that say how a base file is read (`--format`,
 *  `--vertical`, `--streamwise`, `--types`, `--fixed-only`, `--below`,
 *  `--frame`, `--columns`, `--length-unit`, `--scale`), declared once for
 *  every command that reads a base (`roughness --input`, `chute --base`).
 */
#include <boost/program_options.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "core/io/base_file.hpp"

namespace dem::options {

/** @brief Declares the reading options (docs/base-files.md). */
void add_base_file_options(boost::program_options::options_description& opts);

/** @brief A comma-separated list of integers (`--types 1,3`).
 *  @throws InputError naming `option` for a field that is not one. */
std::vector<int> parse_int_list(const std::string& text, const std::string& option);

/** @brief The reading options given in `vm`. @throws InputError naming the
 *  option for a bad value. */
BaseReadOptions base_read_options(const boost::program_options::variables_map& vm);

/** @brief The reading options given in `vm` as `key = value` lines (for
 *  `chute --print-config`). */
void print_base_file_options(std::ostream& out, const boost::program_options::variables_map& vm);

/** @brief The formats and the axis rule, for the end of `--help`. */
std::string base_file_help();

}  // namespace dem::options
