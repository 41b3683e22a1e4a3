/** @file
 * @brief `roughness`: R_a, R_p and the slip class of a base.
 */
#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "apps/cli_output.hpp"
#include "options/parse.hpp"
#include "apps/run.hpp"
#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "options/base_file_options.hpp"
#include "core/io/base_file.hpp"
#include "core/io/base_vtk.hpp"
#include "core/io/roughness_report.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

/// Every option of `roughness`, bound to the values it sets.
template <int Dim>
struct RoughnessCli {
  std::string input, convention = "geometric", critical = "standard", substrate = "flat", triangulation = "images",
                     thresholds_file;
  double phi = 0.0, dp = 0.0, delta = 1.0, tolerance = 0.5, box_x = 0.0, box_z = 0.0;
  po::options_description opts, reading{"reading the base file"};

  explicit RoughnessCli(const std::string& program)
      : opts(program + " roughness: roughness indicator R_a of a base (paper Eq. 1-11)") {
    auto add = opts.add_options();
    add("help,h", "this help");
    add("base", po::value(&input), "base file in any format below (default: the built-in example)");
    add("input", po::value(&input), "another name of --base, the same option");
    add("phi", po::value(&phi), "size ratio Phi = d_p/d of flow to base particles");
    add("dp", po::value(&dp), "flow-particle diameter d_p in m (instead of --phi)");
    add("box-x", po::value(&box_x), "periodic length L along x (stream-wise), m (else the file's box)");
    if constexpr (Dim == 3) {
      add("box-z", po::value(&box_z), "periodic width W along z (span-wise), m (else the file's box)");
      add("convention", with_default(&convention),
          "geometric|printed: reading of the 3D most stable void (docs/definitions.md)");
    }
    add("critical", po::value(&critical),
        Dim == 2 ? "critical void length: standard (Eq. 6) | arcs (Eq. 14) | staggered (Eq. 15); default: the base "
                   "file's '# critical' line, else standard"
                 : "critical void area: standard (Eq. 5) | arcs (spherical caps) | staggered (a staggered double "
                   "layer), docs/definitions.md; default: the base file's '# critical' line, else standard");
    add("delta", with_default(&delta), "height (arcs) or thickness (staggered) of the base over d");
    add("substrate", with_default(&substrate),
        "flat: the flat plane under the base (layer 1) | repeat: the lowest layer continues below");
    add("layer-tolerance", with_default(&tolerance),
        "layer rule: centroids within this many d above a layer's lowest join it");
    if constexpr (Dim == 3)
      add("triangulation", with_default(&triangulation),
          "images (plain Delaunay + periodic images) | periodic (CGAL periodic, square domains)");
    add("mean-diameter", "accept a polydisperse base, using the mean diameter as d");
    add("thresholds", po::value(&thresholds_file), "slip-class thresholds (JSON; default data/slip_thresholds.json)");
    add("json", "print one JSON object instead of the readable report");
    add("vtk", po::value<std::string>(), vtk_option_help(Dim));
    add("png", po::value<std::string>(), png_option_help(Dim));
    add_base_file_options(reading);
    opts.add(reading);
  }
};

/// The base evaluated: a file's (--base), else the built-in example; its box, its source.
template <int Dim>
struct EvaluatedBase {
  Base<Dim> base;
  bool has_box = false;
  std::optional<BaseSource> source;
  std::vector<std::string> warnings;
};

template <int Dim>
EvaluatedBase<Dim> read_evaluated_base(const po::variables_map& vm, const RoughnessCli<Dim>& cli) {
  EvaluatedBase<Dim> b;
  if (vm.count("base") && vm.count("input")) throw InputError("give --base or its other name --input, not both");
  if (vm.count("base") || vm.count("input")) {
    BaseFile<Dim> file = read_base_file<Dim>(cli.input, base_read_options(vm));
    b.base = std::move(file.base);
    b.has_box = file.has_box;
    b.source = std::move(file.source);
    b.warnings = b.source->warnings;
    return b;
  }
  for (const auto& [name, value] : vm)
    if (!value.defaulted() && cli.reading.find_nothrow(name, false))
      throw InputError("--" + name + " needs --base (it says how a base file is read)");
  b.base = example_base<Dim>();
  b.has_box = true;
  return b;
}

/// --box-x (and --box-z) over the file's box, which a base without one needs.
template <int Dim>
void set_box(const po::variables_map& vm, const RoughnessCli<Dim>& cli, EvaluatedBase<Dim>& b) {
  auto set_length = [&](const char* option, int k, double value) {
    if (!vm.count(option)) return;
    if (!(value > 0.0) || !std::isfinite(value))
      throw InputError(std::string("--") + option + " must be positive, got " + std::to_string(value));
    if (b.has_box && std::abs(b.base.box.length[k] - value) > 1e-12 * value) {
      std::ostringstream msg;
      msg << "--" << option << " " << value << " replaces the box length " << b.base.box.length[k] << " given by "
          << b.base.origin;
      b.warnings.push_back(msg.str());
    }
    b.base.box.length[k] = value;
  };
  const bool box_given = vm.count("box-x") && (Dim == 2 || vm.count("box-z"));
  if (!b.has_box && !box_given)
    throw InputError(b.base.origin + ": no periodic box: give --box-x" + std::string(Dim == 3 ? " and --box-z" : "") +
                     " or a '# box' line");
  set_length("box-x", 0, cli.box_x);
  if constexpr (Dim == 3) set_length("box-z", 1, cli.box_z);
}

/// The roughness options: the base file's critical-void model ('# critical') unless --critical names one.
template <int Dim>
RoughnessOptions roughness_options(const po::variables_map& vm, const RoughnessCli<Dim>& cli, const Base<Dim>& base,
                                   double d) {
  RoughnessOptions options = roughness_options_for(base, 1.0);
  if (vm.count("phi") && vm.count("dp")) throw InputError("give --phi or --dp, not both");
  if (vm.count("dp")) {
    if (!(cli.dp > 0.0)) throw InputError("--dp must be positive");
    options.phi = base.particles.empty() ? 1.0 : cli.dp / d;
  } else if (vm.count("phi")) {
    options.phi = cli.phi;
  } else if (vm.count("base") || vm.count("input")) {
    throw InputError("give the flow particles' size: --phi (d_p/d) or --dp (m)");
  }  // the built-in example is evaluated at Phi = 1, the ratio it is optimal for
  options.convention = parse_convention(cli.convention);
  if (vm.count("critical") || !base.critical) {
    options.critical.kind = parse_critical_kind(cli.critical);
    options.critical.delta = cli.delta;
  } else if (vm.count("delta") && !vm["delta"].defaulted()) {
    throw InputError("--delta without --critical: the base file gives its own critical model (" +
                     to_string(base.critical->kind) + ", delta = " + std::to_string(base.critical->delta) + ")");
  }
  options.substrate = parse_substrate(cli.substrate);
  options.layer_tolerance = cli.tolerance;
  options.keep_voids = vm.count("vtk") > 0 || vm.count("png") > 0;
  options.triangulation = parse_triangulation(cli.triangulation);
  return options;
}

}  // namespace

template <int Dim>
int roughness_command(const std::string& program, const std::vector<std::string>& args) {
  RoughnessCli<Dim> cli(program);
  po::variables_map vm;
  if (!parse_options(cli.opts, args, vm, base_file_help())) return 0;
  if (vm.count("vtk")) require_extension(vm["vtk"].as<std::string>(), ".vtp", "vtk");
  if (vm.count("png")) require_extension(vm["png"].as<std::string>(), ".png", "png");
  EvaluatedBase<Dim> b = read_evaluated_base(vm, cli);
  set_box(vm, cli, b);
  // The flat base (no particle, only the plane) has R_a = 0 for any flow.
  const double d = b.base.particles.empty() ? std::numeric_limits<double>::quiet_NaN()
                                            : check_base(b.base, vm.count("mean-diameter") > 0, b.warnings);
  const RoughnessOptions options = roughness_options(vm, cli, b.base, d);
  RoughnessReport<Dim> report = compute_roughness(b.base, d, options, load_slip_thresholds(cli.thresholds_file));
  report.warnings.insert(report.warnings.begin(), b.warnings.begin(), b.warnings.end());
  print_warnings(program + " roughness", report.warnings);
  if (vm.count("vtk")) write_base_vtk_files(b.base, report, vm["vtk"].as<std::string>());
  if (vm.count("png")) draw_base_png(b.base, report, vm["png"].as<std::string>());
  const BaseSource* src = b.source ? &*b.source : nullptr;
  if (vm.count("json")) std::cout << roughness_json(report, src) << "\n";
  else write_roughness_text(std::cout, report, src);
  return 0;
}

template int roughness_command<2>(const std::string&, const std::vector<std::string>&);
template int roughness_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
