/** @file
 * @brief `bounds`: the Fig. 9 table of the bounds of R_a against Phi.
 */
#include <boost/program_options.hpp>
#include <iostream>

#include "options/parse.hpp"
#include "apps/run.hpp"
#include "core/common/errors.hpp"
#include "core/io/roughness_report.hpp"

namespace po = boost::program_options;

namespace dem::apps {

template <int Dim>
int bounds_command(const std::string& program, const std::vector<std::string>& args) {
  double phi_min = 0.1, phi_max = 3.0, phi_step = 0.1;
  std::string convention = "geometric";
  po::options_description opts(program + " bounds: bounds of R_a against Phi (paper Fig. 9)");
  opts.add_options()("help,h", "this help")(
      "phi-min", with_default(&phi_min), "smallest size ratio Phi = d_p/d")(
      "phi-max", with_default(&phi_max), "largest Phi")(
      "phi-step", with_default(&phi_step), "step of Phi")(
      "json", "one JSON object instead of a table");
  if constexpr (Dim == 3)
    opts.add_options()("convention", with_default(&convention),
                       "geometric|printed (3D most stable void, see docs/definitions.md)");
  po::variables_map vm;
  if (!parse_options(opts, args, vm)) return 0;
  if (!(phi_min > 0.0)) throw InputError("--phi-min must be positive");
  if (!(phi_max >= phi_min)) throw InputError("--phi-max must not be below --phi-min");
  if (!(phi_step > 0.0)) throw InputError("--phi-step must be positive");
  if ((phi_max - phi_min) / phi_step > 1e6) throw InputError("--phi-step: more than 10^6 rows");
  write_bounds<Dim>(std::cout, phi_min, phi_max, phi_step, parse_convention(convention),
                    vm.count("json") > 0);
  return 0;
}

template int bounds_command<2>(const std::string&, const std::vector<std::string>&);
template int bounds_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
