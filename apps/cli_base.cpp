/** @file
 * @brief `base`: generates a base of Table I (or designs one for a target
 *  R_a), reports its geometry and roughness, writes it as CSV and VTK.
 */
#include <boost/program_options.hpp>
#include <iostream>
#include <omp.h>
#include <optional>
#include <sstream>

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

namespace po = boost::program_options;

namespace dem::apps {

namespace {

std::string ends_with_or_fail(const std::string& path, const std::string& ext, const char* option) {
  if (path.size() < ext.size() || path.compare(path.size() - ext.size(), ext.size(), ext) != 0)
    throw InputError(std::string("--") + option + ": the file name must end in " + ext + ", got '" + path + "'");
  return path;
}

}  // namespace

template <int Dim>
int base_command(const std::string& program, const std::vector<std::string>& args) {
  BaseRequest r;
  std::string type, out_csv, out_vtk, thresholds_file, target;
  int threads = 0;
  po::options_description opts(program + " base: generate a base of the paper's Table I, "
                                         "report its H_b, eta and R_a, write it for the engine and ParaView");
  auto add = opts.add_options();
  add("help,h", "this help");
  add("type", po::value(&type),
      Dim == 3 ? "poured|layer|two-layer|hex|optimal|flat (docs/table1-bases.md)"
               : "line|staggered|arcs|optimal|poured|flat (docs/table1-bases.md)");
  add_request_options<Dim>(opts, r);
  add("target-ra", po::value(&target),
      "design mode: a wanted R_a, or 'optimal' (the roughest base at this Phi); replaces --type");
  add("threads", po::value(&threads), "OpenMP threads (poured; default OMP_NUM_THREADS)");
  add("out", po::value(&out_csv),
      "write the base to FILE: .csv (this project's CSV), .data (LAMMPS data file, atom_style sphere, "
      "type 1, for read_data) or .vtp (VTK, as --vtk)");
  add("format", po::value<std::string>()->default_value("auto"),
      "format of --out: csv|lammps-data|vtk (auto: from the file name)");
  add("vtk", po::value(&out_vtk),
      Dim == 3 ? "write the particles to FILE.vtp and the voids to FILE_voids.vtp (ParaView)"
               : "write the particles to FILE.vtp (ParaView)");
  add("thresholds", po::value(&thresholds_file), "slip-class thresholds (JSON; default data/slip_thresholds.json)");
  add("json", "print one JSON object instead of the readable report");

  po::variables_map vm;
  if (!parse_options(opts, args, vm)) return 0;
  if (vm.count("target-ra") && vm.count("type"))
    throw InputError("give --type or --target-ra (the design mode chooses the type), not both");
  if (!vm.count("target-ra") && !vm.count("type"))
    throw InputError("give --type (" + std::string(Dim == 3 ? "poured|layer|two-layer|hex|optimal|flat"
                                                            : "line|staggered|arcs|optimal|poured|flat") +
                     ") or --target-ra");
  read_request_options(vm, r);
  const ParticleFormat out_format =
      vm.count("out") ? output_format(out_csv, parse_particle_format(vm["format"].as<std::string>()), "--out")
                      : ParticleFormat::automatic;
  if (!vm.count("out") && !vm["format"].defaulted()) throw InputError("--format needs --out (the file it is the format of)");
  if (vm.count("vtk")) ends_with_or_fail(out_vtk, ".vtp", "vtk");
  if (vm.count("threads")) {
    if (threads < 1) throw InputError("--threads must be at least 1");
    omp_set_num_threads(threads);
  }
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
    if (!design.reached) std::cerr << program << " base: warning: " << design.message << "\n";
  } else {
    r.type = parse_base_type<Dim>(type);
    r.progress = terminal_progress(program + " base", false);
    g = generate_base<Dim>(r);
    done_line(r.progress);
  }
  const bool out_vtk_too = out_format == ParticleFormat::vtk;
  report = measure_base(g, thresholds, vm.count("vtk") > 0 || out_vtk_too);
  for (const auto& w : report.warnings) std::cerr << program << " base: warning: " << w << "\n";
  auto write_vtk = [&](const std::string& path) {
    write_base_vtp(g.base, report, path);
    if constexpr (Dim == 3)
      if (!g.base.particles.empty())
        write_voids_vtp(g.base, report, path.substr(0, path.size() - 4) + "_voids.vtp");
  };
  if (out_format == ParticleFormat::csv) write_base_csv(g.base, out_csv);
  if (out_format == ParticleFormat::lammps_data) write_lammps_data(g.base, out_csv);
  if (out_format == ParticleFormat::vtk) write_vtk(out_csv);
  if (vm.count("vtk")) write_vtk(out_vtk);
  if (vm.count("json")) std::cout << base_json(g, report, design_json) << "\n";
  else write_base_text(std::cout, g, report);
  return 0;
}

template int base_command<2>(const std::string&, const std::vector<std::string>&);
template int base_command<3>(const std::string&, const std::vector<std::string>&);

}  // namespace dem::apps
