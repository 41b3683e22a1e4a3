#pragma once
/** @file
 * @brief Shared parsing step of the subcommands (Boost.Program_options).
 */
#include <boost/program_options.hpp>
#include <iostream>
#include <string>
#include <vector>

namespace dem::apps {

/** @brief Boost's command-line style without prefix guessing: `--seed`
 *  must not silently mean `--seeds`, nor `--e` `--e-base`. */
inline constexpr int exact_options_style =
    boost::program_options::command_line_style::default_style &
    ~boost::program_options::command_line_style::allow_guessing;

/** @brief Parses `args` into `vm`; prints the options and returns false on
 *  `--help`. Unknown options and bad values throw boost's errors, which
 *  run<Dim> reports as bad input. */
inline bool parse_options(const boost::program_options::options_description& opts,
                          const std::vector<std::string>& args,
                          boost::program_options::variables_map& vm,
                          const std::string& help_epilogue = "") {
  namespace po = boost::program_options;
  po::store(po::command_line_parser(args).options(opts).style(exact_options_style).run(), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n" << help_epilogue;
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace dem::apps
