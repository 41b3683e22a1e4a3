#pragma once
/** @file
 * @brief Shared parsing step of the subcommands (Boost.Program_options).
 */
#include <boost/program_options.hpp>
#include <typeinfo>

#include "core/common/errors.hpp"
#include <iostream>
#include <string>
#include <vector>

namespace dem::apps {

/** @brief Boost's command-line style without prefix guessing: `--seed`
 *  must not silently mean `--seeds`, nor `--e` `--e-base`. */
inline constexpr int exact_options_style =
    boost::program_options::command_line_style::default_style &
    ~boost::program_options::command_line_style::allow_guessing;

/** @brief Refuses a negative value given to an unsigned option (a seed, a
 *  count): Boost would wrap `--seed -1` to 2^64 - 1 without a word.
 *  @throws InputError naming the option and the value. */
inline void refuse_negative_unsigned(const boost::program_options::parsed_options& parsed,
                                     const boost::program_options::variables_map& vm) {
  for (const auto& o : parsed.options) {
    if (o.string_key.empty() || !vm.count(o.string_key)) continue;
    const auto& type = vm[o.string_key].value().type();
    const bool is_unsigned = type == typeid(unsigned) || type == typeid(unsigned long) ||
                             type == typeid(unsigned long long) || type == typeid(std::size_t);
    if (!is_unsigned) continue;
    for (const auto& v : o.value)
      if (!v.empty() && v.find('-') != std::string::npos)
        throw InputError("--" + o.string_key + ": '" + v + "' is negative; it must be a non-negative integer");
  }
}

/** @brief Parses `args` into `vm`; prints the options and returns false on
 *  `--help`. Unknown options and bad values throw boost's errors, which
 *  run<Dim> reports as bad input. */
inline bool parse_options(const boost::program_options::options_description& opts,
                          const std::vector<std::string>& args,
                          boost::program_options::variables_map& vm,
                          const std::string& help_epilogue = "") {
  namespace po = boost::program_options;
  const po::parsed_options parsed = po::command_line_parser(args).options(opts).style(exact_options_style).run();
  po::store(parsed, vm);
  refuse_negative_unsigned(parsed, vm);
  if (vm.count("help")) {
    std::cout << opts << "\n" << help_epilogue;
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace dem::apps
