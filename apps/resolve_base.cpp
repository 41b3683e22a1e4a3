#include "apps/resolve_base.hpp"

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <sstream>

#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "options/base_file_options.hpp"
#include "options/base_request_options.hpp"
#include "options/parse.hpp"
#include "core/io/base_file.hpp"
#include "core/roughness/roughness.hpp"
#include "core/common/data_directory.hpp"
#include "core/roughness/slip_class.hpp"

namespace po = boost::program_options;

namespace dem::apps {

std::string protocol_path(const std::string& name) {
  const std::string dir = data_directory() + "/protocols/";
  if (!std::filesystem::is_directory(dir))
    throw IoError(dir + ": no protocols there (the data directory, from " + data_directory_reason() + ")");
  std::vector<std::string> known;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().extension() == ".cfg") known.push_back(f.path().stem().string());
  std::sort(known.begin(), known.end());
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError("--protocol: expected one of " + list + " (data/protocols), got '" + name + "'");
  }
  return dir + name + ".cfg";
}

std::string preset_path(int dim, int set) {
  const std::string dir = data_directory() + "/presets/";
  if (!std::filesystem::is_directory(dir))
    throw IoError(dir + ": no presets of Table I there (the data directory, from " + data_directory_reason() + ")");
  const std::string name = "/set" + std::to_string(set) + ".cfg";
  const std::string mine = dir + (dim == 2 ? "2d" : "3d") + name;
  if (std::filesystem::exists(mine)) return mine;
  if (std::filesystem::exists(dir + (dim == 2 ? "3d" : "2d") + name))
    throw InputError("--set " + std::to_string(set) + " is a " + (dim == 2 ? "3D" : "2D") +
                     " set of Table I: run it with " + (dim == 2 ? "dem3d" : "dem2d"));
  throw InputError("--set " + std::to_string(set) + ": Table I has no such " +
                   (dim == 2 ? "2D set (2D: 11)" : "3D set (3D: 1-10)"));
}

template <int Dim>
void add_base_options(po::options_description& opts) {
  auto add = opts.add_options();
  add("base", po::value<std::string>(),
      "base file, in any format of 'roughness --help' (default: the built-in example)");
  static const std::string type_help = "generate the base: " + base_type_names(Dim, true) + " (options as '" +
                                       (Dim == 2 ? "dem2d" : "dem3d") + " base')";
  add("base-type", po::value<std::string>(), type_help.c_str());
  add("base-seed", po::value<unsigned>()->default_value(1), "seed of a generated random base");
  add("length", po::value<double>(), "chute box length L along x, in d_p (default: the base's box)");
  if constexpr (Dim == 3)
    add("width", po::value<double>(), "chute box width W along z, in d_p (default: the base's box)");
  add_generator_options<Dim>(opts);
  add_base_file_options(opts);
}

template <int Dim>
Base<Dim> resolve_base(const po::variables_map& vm, std::vector<std::string>& warnings, double dp, double phi) {
  if (vm.count("base") && vm.count("base-type")) throw InputError("give --base or --base-type, not both");
  if (vm.count("base-type")) {
    BaseRequest r;
    r.type = parse_base_type<Dim>(vm["base-type"].as<std::string>());
    r.phi = phi > 0.0 ? phi : 1.0;
    r.d = dp / r.phi;
    r.box_x = (vm.count("length") ? vm["length"].as<double>() : 30.0) * dp;
    if (Dim == 3) r.box_z = (vm.count("width") ? vm["width"].as<double>() : 10.0) * dp;
    r.seed = vm["base-seed"].as<unsigned>();
    read_generator_options<Dim>(vm, r);
    // Sizes before generating: a base of more than 5e7 particles is a typo.
    const double cells = r.box_x / r.d * (Dim == 3 ? r.box_z / r.d : 1.0);
    if (!(cells <= 5e7)) {
      std::ostringstream msg;
      msg << "the generated base would hold up to about " << cells << " particles (the box of --length"
          << (Dim == 3 ? " x --width" : "") << " d_p at d = d_p/Phi): check the values";
      throw InputError(msg.str());
    }
    r.progress = terminal_progress("base", vm.count("quiet") > 0);
    Base<Dim> out = generate_base<Dim>(r).base;
    done_line(r.progress);
    return out;
  }
  if (!vm.count("base")) return example_base<Dim>();
  BaseFile<Dim> file = read_base_file<Dim>(vm["base"].as<std::string>(), base_read_options(vm));
  if (!file.has_box) file.base.box.length.setZero();
  const BaseSource& s = file.source;
  if (!s.vertical_reason.empty() && s.format != "csv")
    warnings.push_back(s.path + ": read as " + s.format + (s.frame.empty() ? "" : ", " + s.frame) + ", " +
                       std::to_string(s.n_taken) + " of " + std::to_string(s.n_in_file) + " particles (" +
                       s.selection + "), up = file " + s.vertical + " (" + s.vertical_reason + ")");
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
  return file.base;
}

template <int Dim>
void fit_base_to_box(Base<Dim>& base, const po::variables_map& vm, double dp,
                     std::vector<std::string>& warnings) {
  const char* names[2] = {"length", "width"};
  std::array<BoxLength, DimTraits<Dim>::n_lateral> want;
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    want[k].option = names[k];
    if (vm.count(names[k])) want[k].metres = vm[names[k]].as<double>() * dp;
  }
  dem::fit_base_to_box(base, want, warnings);
}

template void add_base_options<2>(po::options_description&);
template void add_base_options<3>(po::options_description&);
template Base<2> resolve_base<2>(const po::variables_map&, std::vector<std::string>&, double, double);
template Base<3> resolve_base<3>(const po::variables_map&, std::vector<std::string>&, double, double);
template void fit_base_to_box<2>(Base<2>&, const po::variables_map&, double, std::vector<std::string>&);
template void fit_base_to_box<3>(Base<3>&, const po::variables_map&, double, std::vector<std::string>&);

}  // namespace dem::apps
