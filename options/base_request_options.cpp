#include "options/base_request_options.hpp"

#include <cmath>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/bases/base_parameters.hpp"

#include "core/common/errors.hpp"
#include "options/parse.hpp"

namespace po = boost::program_options;

namespace dem::options {

template <int Dim>
void add_generator_options(po::options_description& opts) {
  BaseRequest r;  // the defaults
  auto add = opts.add_options();
  for (const BaseParameter& p : base_parameters<Dim>()) {
    const std::string text = parameter_text(p, r);
    std::visit(
        [&](auto get) {
          using T = std::remove_reference_t<decltype(get(std::declval<BaseRequest&>()))>;
          if constexpr (std::is_enum_v<T>) add(p.option, po::value<std::string>()->default_value(text), p.help(Dim));
          else if constexpr (std::is_floating_point_v<T>)
            add(p.option,
                std::isnan(get(r)) ? po::value<double>()->default_value(get(r), "the type's own")  // unset
                                   : with_default<double>(get(r)),
                p.help(Dim));
          else add(p.option, po::value<T>()->default_value(get(r)), p.help(Dim));
        },
        p.ref);
  }
}

template <int Dim>
void add_request_options(po::options_description& opts, BaseRequest& r) {
  auto add = opts.add_options();
  add("phi", with_default(&r.phi), "size ratio Phi = d_p/d");
  add("d", po::value(&r.d), "base particle diameter d, m (default d_p/Phi with the paper's d_p = 5 mm)");
  add("box-x", po::value(&r.box_x), "box length L along x, m (default 30 d_p)");
  if constexpr (Dim == 3) add("box-z", po::value(&r.box_z), "box width W along z, m (default 10 d_p)");
  add_generator_options<Dim>(opts);
  if constexpr (Dim == 2)
    add("drum-radius", po::value(&r.drum_radius),
        "drum: radius of the drum wall, m (beads of diameter d touching it inside)");
  add("base-seed", with_default(&r.seed), "seed of a random base (poured, random types), as chute's --base-seed");
  add("seed", po::value(&r.seed), "old name of --base-seed, the same option");
}

template <int Dim>
void read_request_options(const po::variables_map& vm, BaseRequest& r) {
  if (vm.count("seed") && vm.count("base-seed") && !vm["base-seed"].defaulted())
    throw InputError("give --base-seed or its old name --seed, not both");
  read_generator_options<Dim>(vm, r);
}

template <int Dim>
void read_generator_options(const po::variables_map& vm, BaseRequest& r) {
  for (const BaseParameter& p : base_parameters<Dim>())
    std::visit(
        [&](auto get) {
          auto& v = get(r);
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_enum_v<T>) set_choice(p, r, vm[p.option].as<std::string>());
          else v = vm[p.option].as<T>();
        },
        p.ref);
}

template <int Dim>
void print_generator_options(std::ostream& out, const po::variables_map& vm) {
  for (const BaseParameter& p : base_parameters<Dim>())
    std::visit(
        [&](auto get) {
          using T = std::remove_reference_t<decltype(get(std::declval<BaseRequest&>()))>;
          if constexpr (std::is_enum_v<T>) {
            out << p.option << " = " << vm[p.option].as<std::string>() << "\n";
          } else {
            const T v = vm[p.option].as<T>();
            if constexpr (std::is_floating_point_v<T>)
              if (std::isnan(v)) return;  // unset: the type's own, as when read back
            out << p.option << " = " << v << "\n";
          }
        },
        p.ref);
}

template void add_generator_options<2>(po::options_description&);
template void add_generator_options<3>(po::options_description&);
template void add_request_options<2>(po::options_description&, BaseRequest&);
template void add_request_options<3>(po::options_description&, BaseRequest&);
template void read_generator_options<2>(const po::variables_map&, BaseRequest&);
template void read_generator_options<3>(const po::variables_map&, BaseRequest&);
template void read_request_options<2>(const po::variables_map&, BaseRequest&);
template void read_request_options<3>(const po::variables_map&, BaseRequest&);
template void print_generator_options<2>(std::ostream&, const po::variables_map&);
template void print_generator_options<3>(std::ostream&, const po::variables_map&);

}  // namespace dem::options
