/** @file
 * @brief `base`: generates a base of Table I (or designs one for a target
 *  R_a), reports its geometry and roughness, writes it as CSV and VTK.
 */
#include <boost/program_options.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "apps/cli_output.hpp"
#include "apps/cli_parse.hpp"
#include "apps/resolve_base.hpp"
#include "apps/run.hpp"
#include "core/bases/design.hpp"
#include "core/bases/generate.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/base_file.hpp"
#include "core/io/particle_files/lammps_data.hpp"
#include "core/io/base_report.hpp"
#include "core/io/base_vtk.hpp"
#include "core/roughness/slip_class.hpp"
#include "dim2/drum.hpp"
#include "dim2/triangular_asperities.hpp"

namespace po = boost::program_options;

namespace dem::apps {

namespace {

/** `dem2d base --type triangles|drum`: the bases of section IV.D that are
 *  not a periodic line of discs; their R_a is printed, nothing is written. */
int report_profile_base(const BaseRequest& r, const po::variables_map& vm,
                        const SlipThresholds& thresholds) {
  for (const char* option : {"out", "vtk", "png"})
    if (vm.count(option))
      throw InputError(std::string("--") + option + ": a base of " +
                       (r.type == BaseType::triangles ? "triangular asperities is a profile, not particles"
                                                      : "beads on a drum wall is not a periodic flat base") +
                       ": neither the engine nor 'roughness' takes it, so there is no file to write");
  if (r.type == BaseType::drum && !vm.count("drum-radius"))
    throw InputError("--type drum needs --drum-radius (m)");
  if (r.type != BaseType::drum && vm.count("drum-radius"))
    throw InputError("--drum-radius applies to --type drum only");
  if (!(r.phi > 0.0) || !std::isfinite(r.phi)) throw InputError("--phi must be positive");
  nlohmann::ordered_json j;
  std::ostringstream text;
  text << std::setprecision(4);
  const double d = r.base_diameter();
  double ra = 0.0;
  j["dim"] = 2;
  j["type"] = base_type_name(r.type);
  j["phi"] = r.phi;
  j["d"] = d;
  if (r.type == BaseType::triangles) {
    const dim2::AsperityRoughness a = dim2::triangular_asperity_roughness({r.phi, r.delta, r.eps});
    ra = a.ra;
    j["method"] = "triangular asperities (Fig. 17b): isosceles teeth of width b = d and height delta b, apex "
                  "spacing (1 + eps) b, on the flat plane; lengths in b (docs/definitions.md)";
    j["delta"] = r.delta;
    j["eps"] = r.eps;
    j["flank_angle_deg"] = a.flank_angle_deg;
    j["L_m"] = a.l_m;
    j["L_flank"] = a.l_flank;
    j["L_cr"] = a.l_cr;
    j["L_ij"] = a.l_ij;
    j["contact"] = a.apex_contact ? "apexes" : "flanks";
    j["critical_on"] = a.critical_on_apexes ? "apexes" : "flanks";
    j["Rai"] = a.r_ai;
    j["cap"] = a.cap;
    j["w"] = a.w;
    text << "base type     triangles (2D, section IV.D, Fig. 17b)\n"
         << "teeth         width b = d = " << d << " m, height " << r.delta << " b (flank angle "
         << a.flank_angle_deg << " deg), apex spacing L_ij = " << a.l_ij << " b\n"
         << "flow          Phi = d_p/b = " << r.phi << "\n"
         << "lengths       L_m = " << a.l_m << " b, L_flank = " << a.l_flank << " b (flank contact beyond), L_cr = "
         << a.l_cr << " b (reached on the " << (a.critical_on_apexes ? "apexes" : "flanks") << ")\n"
         << "void          the flow disc rests on the " << (a.apex_contact ? "apexes" : "flanks")
         << (a.l_ij > a.l_cr ? " and reaches the floor (L_ij > L_cr)" : "") << "; R_ai = " << a.r_ai
         << ", cap " << a.cap << ", w = " << a.w << "\n";
  } else {
    const dim2::DrumBeads beads = dim2::drum_ring(d, vm["drum-radius"].as<double>(), r.eps);
    const dim2::DrumRoughness dr = dim2::drum_roughness(beads, r.phi);
    ra = dr.ra;
    j["method"] = "beads in a drum (Fig. 17d): " + std::to_string(beads.angles.size()) +
                  " equally spaced beads touching the drum wall inside; voids as arcs along the circle of "
                  "their centres (docs/definitions.md)";
    j["drum_radius"] = beads.drum_radius;
    j["beads"] = beads.angles.size();
    j["eps_reached"] = dr.eps_reached;
    j["l_m"] = dr.l_m;
    j["l_cr"] = dr.l_cr;
    j["arc_mean"] = dr.arc_mean;
    j["Ra_layer"] = dr.ra_layer;
    j["Ra_std"] = dr.ra_std;
    j["w"] = dr.w;
    text << "base type     drum (2D, section IV.D, Fig. 17d)\n"
         << "beads         " << beads.angles.size() << " of d = " << d << " m on a drum of radius "
         << beads.drum_radius << " m (" << beads.drum_radius / d << " d), spacing eps = " << dr.eps_reached << "\n"
         << "flow          Phi = d_p/d = " << r.phi << "\n"
         << "arcs          l_m = " << dr.l_m / d << " d, l_cr = " << dr.l_cr / d << " d, mean void arc "
         << dr.arc_mean / d << " d (flat line: " << 1.0 + r.phi << " d, "
         << (r.phi >= 1.0 ? 2.0 * std::sqrt(r.phi) : 1.0 + r.phi) << " d)\n"
         << "layer         R_aj = " << dr.ra_layer << ", w = " << dr.w << " (over the smooth wall)\n";
  }
  const std::string slip = to_string(classify_ra(ra, thresholds));
  j["Ra"] = ra;
  j["class"] = slip;
  if (vm.count("json")) std::cout << j.dump(2) << "\n";
  else std::cout << text.str() << "\n  R_a = " << ra << "  ->  " << slip << "\n";
  return 0;
}

}  // namespace

template <int Dim>
int base_command(const std::string& program, const std::vector<std::string>& args) {
  BaseRequest r;
  std::string type, out_csv, out_vtk, out_png, thresholds_file, target;
  int threads = 0;
  po::options_description opts(program + " base: generate a base of the paper's Table I, "
                                         "report its H_b, eta and R_a, write it for the engine and ParaView");
  auto add = opts.add_options();
  add("help,h", "this help");
  static const std::string type_help = base_type_names(Dim) + " (docs/table1-bases.md)";
  add("type", po::value(&type), type_help.c_str());
  add_request_options<Dim>(opts, r);
  if constexpr (Dim == 2)
    add("drum-radius", po::value<double>(), "drum: radius of the drum wall, m (beads of diameter d touching it inside)");
  add("target-ra", po::value(&target),
      "design mode: a wanted R_a, or 'optimal' (the roughest base at this Phi); replaces --type");
  add("threads", po::value(&threads), "OpenMP threads (poured; default OMP_NUM_THREADS)");
  add("out", po::value(&out_csv),
      "write the base to FILE: .csv (this project's CSV), .data (LAMMPS data file, atom_style sphere, "
      "type 1, for read_data) or .vtp (VTK, as --vtk)");
  add("format", po::value<std::string>()->default_value("auto"),
      "format of --out: csv|lammps-data|vtk (auto: from the file name)");
  add("vtk", po::value(&out_vtk), vtk_option_help(Dim));
  add("png", po::value(&out_png), png_option_help(Dim));
  add("thresholds", po::value(&thresholds_file), "slip-class thresholds (JSON; default data/slip_thresholds.json)");
  add("json", "print one JSON object instead of the readable report");

  po::variables_map vm;
  if (!parse_options(opts, args, vm)) return 0;
  if (vm.count("target-ra") && vm.count("type"))
    throw InputError("give --type or --target-ra (the design mode chooses the type), not both");
  if (!vm.count("target-ra") && !vm.count("type"))
    throw InputError("give --type (" + base_type_names(Dim) + ") or --target-ra");
  read_request_options(vm, r);
  const ParticleFormat out_format =
      vm.count("out") ? output_format(out_csv, parse_particle_format(vm["format"].as<std::string>()), "--out")
                      : ParticleFormat::automatic;
  if (!vm.count("out") && !vm["format"].defaulted()) throw InputError("--format needs --out (the file it is the format of)");
  if (vm.count("vtk")) require_extension(out_vtk, ".vtp", "vtk");
  if (vm.count("png")) require_extension(out_png, ".png", "png");
  if (vm.count("threads")) use_threads(threads);
  const SlipThresholds thresholds = load_slip_thresholds(thresholds_file);

  GeneratedBase<Dim> g;
  RoughnessReport<Dim> report;
  std::string design_json;
  if (vm.count("target-ra")) {
    std::optional<double> wanted;
    if (target != "optimal") {
      std::size_t used = 0;
      try {
        wanted = std::stod(target, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != target.size())
        throw InputError("--target-ra: expected a number or 'optimal', got '" + target + "'");
    }
    Design<Dim> design = design_base<Dim>(r, wanted, thresholds);
    g = std::move(design.base);
    report = std::move(design.report);
    g.notes.insert(g.notes.begin(), "design: " + design.message);
    std::ostringstream j;
    j << "{\"design\": {\"target\": " << (wanted ? std::to_string(*wanted) : std::string("\"optimal\""))
      << ", \"reached\": " << (design.reached ? "true" : "false") << ", \"tolerance\": " << design.tolerance
      << ", \"largest\": " << design.largest << ", \"evaluations\": " << design.evaluations << "}}";
    design_json = j.str();
    if (!design.reached) print_warning(program + " base", design.message);
  } else {
    r.type = parse_base_type<Dim>(type);
    if (is_profile_base(r.type)) return report_profile_base(r, vm, thresholds);
    r.progress = terminal_progress(program + " base", false);
    g = generate_base<Dim>(r);
    done_line(r.progress);
  }
  const bool out_vtk_too = out_format == ParticleFormat::vtk;
  report = measure_base(g, thresholds, vm.count("vtk") > 0 || vm.count("png") > 0 || out_vtk_too);
  print_warnings(program + " base", report.warnings);
  if (out_format == ParticleFormat::csv) write_base_csv(g.base, out_csv);
  if (out_format == ParticleFormat::lammps_data) write_lammps_data(g.base, out_csv);
  if (out_format == ParticleFormat::vtk) write_base_vtk_files(g.base, report, out_csv);
  if (vm.count("vtk")) write_base_vtk_files(g.base, report, out_vtk);
  if (vm.count("png")) draw_base_png(g.base, report, out_png);
  if (vm.count("json")) std::cout << base_json(g, report, design_json) << "\n";
  else write_base_text(std::cout, g, report);
  return 0;
}

template int base_command<2>(const std::string&, const std::vector<std::string>&);
template int base_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
