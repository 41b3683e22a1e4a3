#include "options/base_request_options.hpp"

#include <string>

#include "core/common/errors.hpp"
#include "options/parse.hpp"

namespace po = boost::program_options;

namespace dem::options {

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

template void add_generator_options<2>(po::options_description&);
template void add_request_options<2>(po::options_description&, BaseRequest&);
template void add_request_options<3>(po::options_description&, BaseRequest&);
template void add_generator_options<3>(po::options_description&);

}  // namespace dem::options
