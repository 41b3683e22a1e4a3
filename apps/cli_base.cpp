/** @file
 * @brief `base`: generates a base of Table I (or designs one for a target
 *  R_a), reports its geometry and roughness, writes it as CSV and VTK.
 */
#include <boost/program_options.hpp>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/cli_output.hpp"
#include "options/parse.hpp"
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
  const ProfileBaseReport report = profile_base_report(r, thresholds);
  if (vm.count("json")) std::cout << report.json << "\n";
  else std::cout << report.text;
  return 0;
}

/// Every option of `base`, bound to the values it sets.
template <int Dim>
struct BaseCli {
  BaseRequest r;
  std::string type, out_csv, out_vtk, out_png, thresholds_file, target;
  po::options_description opts;

  explicit BaseCli(const std::string& program)
      : opts(program + " base: generate a base of the paper's Table I, report its H_b, eta and R_a, write it for "
                       "the engine and ParaView") {
    auto add = opts.add_options();
    add("help,h", "this help");
    static const std::string type_help = base_type_names(Dim) + " (docs/table1-bases.md)";
    add("type", po::value(&type), type_help.c_str());
    add_request_options<Dim>(opts);
    add("target-ra", po::value(&target),
        "design mode: a wanted R_a, or 'optimal' (the roughest base at this Phi); replaces --type");
    add("out", po::value(&out_csv),
        "write the base to FILE: .csv (this project's CSV), .data (LAMMPS data file, atom_style sphere, "
        "type 1, for read_data) or .vtp (VTK, as --vtk)");
    add("format", po::value<std::string>()->default_value("auto"),
        "format of --out: csv|lammps-data|vtk (auto: from the file name)");
    add("vtk", po::value(&out_vtk), vtk_option_help(Dim));
    add("png", po::value(&out_png), png_option_help(Dim));
    add("thresholds", po::value(&thresholds_file), "slip-class thresholds (JSON; default data/slip_thresholds.json)");
    add("json", "print one JSON object instead of the readable report");
  }
};

/** `--target-ra`: the base the design mode finds (a warning when it falls
 *  short); its summary for the JSON report. */
template <int Dim>
std::string design_into(const std::string& program, const BaseCli<Dim>& cli, const SlipThresholds& thresholds,
                        GeneratedBase<Dim>& g) {
  std::optional<double> wanted;
  if (cli.target != "optimal") {
    std::size_t used = 0;
    try {
      wanted = std::stod(cli.target, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != cli.target.size())
      throw InputError("--target-ra: expected a number or 'optimal', got '" + cli.target + "'");
  }
  Design<Dim> design = design_base<Dim>(cli.r, wanted, thresholds);
  g = std::move(design.base);
  g.notes.insert(g.notes.begin(), "design: " + design.message);
  if (!design.reached) print_warning(program + " base", design.message);
  std::ostringstream j;
  j << "{\"design\": {\"target\": " << (wanted ? std::to_string(*wanted) : std::string("\"optimal\""))
    << ", \"reached\": " << (design.reached ? "true" : "false") << ", \"tolerance\": " << design.tolerance
    << ", \"largest\": " << design.largest << ", \"evaluations\": " << design.evaluations << "}}";
  return j.str();
}

}  // namespace

template <int Dim>
int base_command(const std::string& program, const std::vector<std::string>& args) {
  BaseCli<Dim> cli(program);
  BaseRequest& r = cli.r;
  po::variables_map vm;
  if (!parse_options(cli.opts, args, vm)) return 0;
  if (vm.count("target-ra") && vm.count("type"))
    throw InputError("give --type or --target-ra (the design mode chooses the type), not both");
  if (!vm.count("target-ra") && !vm.count("type"))
    throw InputError("give --type (" + base_type_names(Dim) + ") or --target-ra");
  read_request_options<Dim>(vm, r);
  const ParticleFormat out_format =
      vm.count("out") ? output_format(cli.out_csv, parse_particle_format(vm["format"].as<std::string>()), "--out")
                      : ParticleFormat::automatic;
  if (!vm.count("out") && !vm["format"].defaulted()) throw InputError("--format needs --out (the file it is the format of)");
  if (vm.count("vtk")) require_extension(cli.out_vtk, ".vtp", "vtk");
  if (vm.count("png")) require_extension(cli.out_png, ".png", "png");
  const SlipThresholds thresholds = load_slip_thresholds(cli.thresholds_file);
  GeneratedBase<Dim> g;
  std::string design_json;
  if (vm.count("target-ra")) {
    design_json = design_into(program, cli, thresholds, g);
  } else {
    r.type = parse_base_type<Dim>(cli.type);
    if (is_profile_base(r.type)) return report_profile_base(r, vm, thresholds);
    r.progress = terminal_progress(program + " base", false);
    g = generate_base<Dim>(r);
    done_line(r.progress);
  }
  const RoughnessReport<Dim> report =
      measure_base(g, thresholds, vm.count("vtk") > 0 || vm.count("png") > 0 || out_format == ParticleFormat::vtk);
  print_warnings(program + " base", report.warnings);
  if (out_format == ParticleFormat::csv) write_base_csv(g.base, cli.out_csv);
  if (out_format == ParticleFormat::lammps_data) write_lammps_data(g.base, cli.out_csv);
  if (out_format == ParticleFormat::vtk) write_base_vtk_files(g.base, report, cli.out_csv);
  if (vm.count("vtk")) write_base_vtk_files(g.base, report, cli.out_vtk);
  if (vm.count("png")) draw_base_png(g.base, report, cli.out_png);
  if (vm.count("json")) std::cout << base_json(g, report, design_json) << "\n";
  else write_base_text(std::cout, g, report);
  return 0;
}

template int base_command<2>(const std::string&, const std::vector<std::string>&);
template int base_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
