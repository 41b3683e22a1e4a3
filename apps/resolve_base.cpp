#include "apps/resolve_base.hpp"

#include <cmath>
#include <sstream>

#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_csv.hpp"

namespace po = boost::program_options;

namespace dem::apps {

template <int Dim>
void add_base_options(po::options_description& opts) {
  auto add = opts.add_options();
  add("base", po::value<std::string>(),
      Dim == 2 ? "base file, CSV x,y,d[,layer] with '# box L' (default: the built-in example)"
               : "base file, CSV x,y,z,d[,layer] with '# box L W' (default: the built-in example)");
  add("length", po::value<double>(), "chute box length L along x, in d_p (default: the base's box)");
  if constexpr (Dim == 3)
    add("width", po::value<double>(), "chute box width W along z, in d_p (default: the base's box)");
}

template <int Dim>
Base<Dim> resolve_base(const po::variables_map& vm) {
  if (!vm.count("base")) return example_base<Dim>();
  BaseFile<Dim> file = read_base_csv<Dim>(vm["base"].as<std::string>());
  if (!file.has_box) file.base.box.length.setZero();
  return file.base;
}

template <int Dim>
void fit_base_to_box(Base<Dim>& base, const po::variables_map& vm, double dp,
                     std::vector<std::string>& warnings) {
  const bool has_box = base.box.length.minCoeff() > 0.0;
  const char* names[2] = {"length", "width"};
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    const char* option = names[k];
    if (!vm.count(option)) {
      if (!has_box)
        throw InputError(base.origin + ": no '# box' line: give --" + option + " (in d_p)");
      continue;
    }
    const double want = vm[option].as<double>() * dp;
    if (!(want > 0.0) || !std::isfinite(want))
      throw InputError(std::string("--") + option + " must be positive");
    if (!has_box) {
      base.box.length[k] = want;
      continue;
    }
    const double have = base.box.length[k];
    std::ostringstream msg;
    if (have > want * (1.0 + 1e-9)) {
      msg << "the base is wider than the box: its period along " << (k == 0 ? "x" : "z") << " is "
          << have << " m, --" << option << " asks for " << want << " m";
      throw InputError(msg.str());
    }
    const double copies = std::round(want / have);
    if (std::abs(copies * have - want) > 1e-9 * want) {
      msg << "--" << option << " " << want << " m is not a whole number of base periods (" << have
          << " m)";
      throw InputError(msg.str());
    }
    if (copies > 1.0) {
      const auto original = base.particles;
      const int axis = DimTraits<Dim>::lateral_axes[k];
      for (int c = 1; c < static_cast<int>(copies); ++c)
        for (auto p : original) {
          p.centre[axis] += c * have;
          base.particles.push_back(p);
        }
      base.box.length[k] = copies * have;
      msg << "the base is repeated " << copies << " times along " << (k == 0 ? "x" : "z");
      warnings.push_back(msg.str());
    }
  }
}

template void add_base_options<2>(po::options_description&);
template void add_base_options<3>(po::options_description&);
template Base<2> resolve_base<2>(const po::variables_map&);
template Base<3> resolve_base<3>(const po::variables_map&);
template void fit_base_to_box<2>(Base<2>&, const po::variables_map&, double, std::vector<std::string>&);
template void fit_base_to_box<3>(Base<3>&, const po::variables_map&, double, std::vector<std::string>&);

}  // namespace dem::apps
