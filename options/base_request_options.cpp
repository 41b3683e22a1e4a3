#include "options/base_request_options.hpp"

#include <cmath>
#include <ostream>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/bases/base_parameters.hpp"

#include "core/common/errors.hpp"
#include "options/option_table.hpp"
#include "options/parse.hpp"

namespace po = boost::program_options;

namespace dem::options {

namespace {

/// Declares the rows' options, with the defaults of a default request.
void add_rows(po::options_description& opts, std::span<const BaseParameter> rows, int dim) {
  BaseRequest r;  // the defaults
  auto add = opts.add_options();
  for (const BaseParameter& p : rows) {
    const std::string text = p.default_text ? p.default_text : parameter_text(p, r);
    std::visit(
        [&](auto get) {
          using T = std::remove_reference_t<decltype(get(std::declval<BaseRequest&>()))>;
          if constexpr (std::is_enum_v<T>) add(p.option, po::value<std::string>()->default_value(text), p.help(dim));
          else if (p.default_text) add(p.option, po::value<T>()->default_value(get(r), text), p.help(dim));
          else add(p.option, with_default<T>(get(r)), p.help(dim));
        },
        p.ref);
  }
}

/// The rows' values in `vm` into `r`.
void read_rows(const po::variables_map& vm, std::span<const BaseParameter> rows, BaseRequest& r) {
  for (const BaseParameter& p : rows)
    std::visit(
        [&](auto get) {
          auto& v = get(r);
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_enum_v<T>) set_choice(p, r, vm[p.option].as<std::string>());
          else v = vm[p.option].as<T>();
        },
        p.ref);
}

}  // namespace

template <int Dim>
void add_generator_options(po::options_description& opts) {
  add_rows(opts, base_parameters<Dim>(), Dim);
}

template <int Dim>
void add_request_options(po::options_description& opts) {
  add_rows(opts, base_request_parameters<Dim>(), Dim);
  add_generator_options<Dim>(opts);
  opts.add_options()("seed", po::value<unsigned>(), "another name of --base-seed, the same option");
}

template <int Dim>
void read_request_options(const po::variables_map& vm, BaseRequest& r) {
  if (vm.count("seed") && given(vm, "base-seed"))
    throw InputError("give --base-seed or its other name --seed, not both");
  read_rows(vm, base_request_parameters<Dim>(), r);
  if (vm.count("seed")) r.seed = vm["seed"].as<unsigned>();
  read_generator_options<Dim>(vm, r);
}

template <int Dim>
void read_generator_options(const po::variables_map& vm, BaseRequest& r) {
  read_rows(vm, base_parameters<Dim>(), r);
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
template void add_request_options<2>(po::options_description&);
template void add_request_options<3>(po::options_description&);
template void read_generator_options<2>(const po::variables_map&, BaseRequest&);
template void read_generator_options<3>(const po::variables_map&, BaseRequest&);
template void read_request_options<2>(const po::variables_map&, BaseRequest&);
template void read_request_options<3>(const po::variables_map&, BaseRequest&);
template void print_generator_options<2>(std::ostream&, const po::variables_map&);
template void print_generator_options<3>(std::ostream&, const po::variables_map&);

}  // namespace dem::options
