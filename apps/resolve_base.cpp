#include "apps/resolve_base.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "apps/base_file_options.hpp"
#include "apps/cli_parse.hpp"
#include "core/io/base_file.hpp"
#include "core/roughness/roughness.hpp"
#include "core/common/data_directory.hpp"
#include "core/roughness/slip_class.hpp"

namespace po = boost::program_options;

namespace dem::apps {

template <int Dim>
void add_generator_options(po::options_description& opts) {
  const BaseRequest r;
  auto add = opts.add_options();
  add("hb", with_default<double>(r.hb), "poured: base thickness H_b/d, wall at y = -H_b");
  add("pour-mu", with_default<double>(r.pour.mu), "poured: friction of the pour's contacts (0: a frictionless pour)");
  add("pour-e", with_default<double>(r.pour.e), "poured: restitution of the pour's contacts, (0, 1] (1: elastic)");
  add("trim", po::value<std::string>()->default_value(trim_name(r.pour.trim)),
      "poured: remove the particles whose top (top) or whose centre (centre) lies above y = 0");
  if constexpr (Dim == 3) {
    add("eta", with_default<double>(r.eta),
        "layer: packing density eta; two-layer: eta_s of the upper layer");
    add("orientation", po::value<std::string>()->default_value("streamwise"),
        "hex, optimal, arcs, staggered: streamwise (Fig. 2g) | spanwise (Fig. 2h)");
    add("mc-sweeps", po::value<long>()->default_value(r.mc_sweeps),
        "layer: hard-disc Monte Carlo sweeps that randomise the layer");
  }
  add("eps", with_default<double>(r.eps),
      Dim == 3 ? "hex, arcs: spacing eps (L_ij = (1 + eps) d)"
               : "line, arcs: spacing eps (L_ij = (1 + eps) d); triangles: apex spacing (1 + eps) b; drum: "
                 "chord between neighbouring beads (1 + eps) d");
  add("delta", with_default<double>(r.delta),
      Dim == 2 ? "staggered: thickness delta*d (1..1.866, up to close packing); arcs: height delta*d (0..1]; "
                 "triangles: tooth height delta*b (b = d, the tooth width)"
               : "staggered: thickness delta*d (1..1.816, up to close packing); arcs: height delta*d (0..1], "
                 "hemispheres at 0.5");
  add("layers", po::value<int>()->default_value(r.layers),
      Dim == 3 ? "hex, optimal: 1 on the flat plane, 2 resting on a dense layer"
               : "line, optimal: 1 on the flat plane, 2 resting on a dense line");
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

void read_request_options(const po::variables_map& vm, BaseRequest& r) {
  if (vm.count("seed") && vm.count("base-seed") && !vm["base-seed"].defaulted())
    throw InputError("give --base-seed or its old name --seed, not both");
  read_generator_options(vm, r);
}

void read_generator_options(const po::variables_map& vm, BaseRequest& r) {
  r.hb = vm["hb"].as<double>();
  r.pour.mu = vm["pour-mu"].as<double>();
  r.pour.e = vm["pour-e"].as<double>();
  const std::string trim = vm["trim"].as<std::string>();
  if (trim == "top") r.pour.trim = Trim::top;
  else if (trim == "centre") r.pour.trim = Trim::centre;
  else throw InputError("--trim: expected 'top' or 'centre', got '" + trim + "'");
  if (vm.count("eta")) r.eta = vm["eta"].as<double>();
  if (vm.count("mc-sweeps")) r.mc_sweeps = vm["mc-sweeps"].as<long>();
  r.eps = vm["eps"].as<double>();
  if (vm.count("delta")) r.delta = vm["delta"].as<double>();
  r.layers = vm["layers"].as<int>();
  if (vm.count("orientation")) {
    const std::string o = vm["orientation"].as<std::string>();
    if (o == "streamwise") r.orientation = HexOrientation::streamwise;
    else if (o == "spanwise") r.orientation = HexOrientation::spanwise;
    else throw InputError("--orientation: expected 'streamwise' or 'spanwise', got '" + o + "'");
  }
}

template <int Dim>
void add_base_options(po::options_description& opts) {
  auto add = opts.add_options();
  add("base", po::value<std::string>(),
      "base file, in any format of 'roughness --help' (default: the built-in example)");
  static const std::string type_help = "generate the base: " + base_type_names(Dim) + " (options as '" +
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
    read_generator_options(vm, r);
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

template <int Dim>
BaseSummary summarize_base(const Base<Dim>& base, double d, double phi, std::vector<std::string>& warnings) {
  const RoughnessOptions ro = roughness_options_for(base, phi);
  const RoughnessReport<Dim> rr = compute_roughness(base, d, ro, load_slip_thresholds());
  warnings.insert(warnings.end(), rr.warnings.begin(), rr.warnings.end());
  return {true,
          ro.phi,
          rr.ra,
          rr.rp,
          to_string(rr.slip_class),
          rr.rp_non_slip,
          ro.critical,
          ro.convention,
          ro.substrate,
          d,
          base.thickness() / d,
          rr.per_particle_layer(&LayerRoughness::eta),
          rr.per_particle_layer(&LayerRoughness::open_fraction)};
}

template BaseSummary summarize_base<2>(const Base<2>&, double, double, std::vector<std::string>&);
template BaseSummary summarize_base<3>(const Base<3>&, double, double, std::vector<std::string>&);
template void add_base_options<2>(po::options_description&);
template void add_base_options<3>(po::options_description&);
template void add_generator_options<2>(po::options_description&);
template void add_request_options<2>(po::options_description&, BaseRequest&);
template void add_request_options<3>(po::options_description&, BaseRequest&);
template void add_generator_options<3>(po::options_description&);
template Base<2> resolve_base<2>(const po::variables_map&, std::vector<std::string>&, double, double);
template Base<3> resolve_base<3>(const po::variables_map&, std::vector<std::string>&, double, double);
template void fit_base_to_box<2>(Base<2>&, const po::variables_map&, double, std::vector<std::string>&);
template void fit_base_to_box<3>(Base<3>&, const po::variables_map&, double, std::vector<std::string>&);

}  // namespace dem::apps
