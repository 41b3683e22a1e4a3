// A C++ project using the installed library: R_a of the built-in example base.
#include <cstdio>
#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/roughness/roughness.hpp"
int main() {
  dem::Base<3> base = dem::example_base<3>();
  std::vector<std::string> warnings;
  const double d = dem::check_base(base, false, warnings);
  const auto report = dem::compute_roughness(base, d, dem::roughness_options_for(base, 1.0), dem::load_slip_thresholds());
  std::printf("%.15g %s\n", report.ra, report.thresholds.source.c_str());
}
