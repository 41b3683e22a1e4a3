#pragma once
/** @file
 * @brief Shared parsing step of the subcommands (Boost.Program_options).
 */
#include <boost/program_options.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace dem::apps {

/** @brief Parses `args` into `vm`; prints the options and returns false on
 *  `--help`. Unknown options and bad values throw boost's errors, which
 *  run<Dim> reports as bad input. */
inline bool parse_options(const boost::program_options::options_description& opts,
                          const std::vector<std::string>& args,
                          boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  po::store(po::command_line_parser(args).options(opts).run(), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace dem::apps
