#include "options/base_file_options.hpp"

#include <cmath>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace po = boost::program_options;

namespace dem::options {

namespace {

/// The names of the reading options, in the order they are declared.
const char* const reading_options[] = {"format",   "vertical", "streamwise", "types",       "fixed-only",
                                       "below",    "frame",    "columns",    "length-unit", "scale"};

double metres_per(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 1e-2;
  if (unit == "mm") return 1e-3;
  if (unit == "um") return 1e-6;
  throw InputError("--length-unit: expected m, cm, mm or um, got '" + unit + "'");
}

}  // namespace

std::vector<int> parse_int_list(const std::string& text, const std::string& option) {
  std::vector<std::string_view> fields;
  split_fields(text, ',', fields);
  std::vector<int> out;
  for (const auto f : fields) {
    long long t = 0;
    if (!parse_integer(f, t)) throw InputError(option + ": '" + std::string(f) + "' is not an integer (expected e.g. 1,3)");
    out.push_back(static_cast<int>(t));
  }
  return out;
}

void add_base_file_options(po::options_description& opts) {
  auto add = opts.add_options();
  add("format", po::value<std::string>()->default_value("auto"),
      ("base file format: " + particle_format_names() + " (auto: told by the content)").c_str());
  add("vertical", po::value<std::string>(),
      "the file's axis normal to the base, pointing up: x|y|z|-x|-y|-z (default: y in this project's files, "
      "else the one non-periodic axis of a dump, else the axis the base is thin along)");
  add("streamwise", po::value<std::string>(), "the file's stream-wise axis: x|y|z (default: the first other than the vertical)");
  add("types", po::value<std::string>(), "keep only the particles of these types, e.g. 1,3 (files with a type column)");
  add("fixed-only", po::bool_switch(), "keep only the particles of a 'fixed' or 'frozen' column that are fixed");
  add("below", po::value<double>(), "keep only the centres below this height (file units, along the vertical)");
  add("frame", po::value<std::string>(), "dumps: first|last|TIMESTEP (default last); MercuryDPM: first|last|N (from 0)");
  add("columns", po::value<std::string>(), "plain text: the columns, e.g. x,y,z,r or id,type,x,y,z,d");
  add("length-unit", po::value<std::string>(), "the file's length unit: m|cm|mm|um (default m, or the file's own)");
  add("scale", po::value<double>(), "metres per file length unit (instead of --length-unit)");
}

BaseReadOptions base_read_options(const po::variables_map& vm) {
  BaseReadOptions o;
  o.format = parse_particle_format(vm["format"].as<std::string>());
  if (vm.count("vertical")) o.vertical = AxisChoice::parse(vm["vertical"].as<std::string>(), "--vertical", true);
  if (vm.count("streamwise"))
    o.streamwise = AxisChoice::parse(vm["streamwise"].as<std::string>(), "--streamwise", false).axis;
  if (vm.count("types")) o.types = parse_int_list(vm["types"].as<std::string>(), "--types");
  o.fixed_only = vm.count("fixed-only") && vm["fixed-only"].as<bool>();
  if (vm.count("below")) {
    o.below = vm["below"].as<double>();
    if (!std::isfinite(*o.below)) throw InputError("--below must be finite");
  }
  if (vm.count("frame")) o.frame = FrameChoice::parse(vm["frame"].as<std::string>());
  if (vm.count("columns")) {
    std::vector<std::string_view> fields;
    const std::string text = vm["columns"].as<std::string>();
    split_fields(text, ',', fields);
    for (const auto f : fields) o.columns.emplace_back(f);
    if (o.format != ParticleFormat::automatic && o.format != ParticleFormat::xyzr)
      throw InputError("--columns is for plain-text files (--format xyzr), not " + to_string(o.format));
    o.format = ParticleFormat::xyzr;
  }
  if (vm.count("length-unit") && vm.count("scale")) throw InputError("give --length-unit or --scale, not both");
  if (vm.count("length-unit")) {
    o.scale = metres_per(vm["length-unit"].as<std::string>());
    o.scale_option = "--length-unit " + vm["length-unit"].as<std::string>();
  }
  if (vm.count("scale")) {
    o.scale = vm["scale"].as<double>();
    if (!(*o.scale > 0.0) || !std::isfinite(*o.scale))
      throw InputError("--scale must be positive, got " + std::to_string(*o.scale));
  }
  return o;
}

void print_base_file_options(std::ostream& out, const po::variables_map& vm) {
  for (const char* name : reading_options) {
    if (!vm.count(name) || vm[name].defaulted()) continue;
    const auto& v = vm[name].value();
    out << name << " = ";
    if (const auto* s = boost::any_cast<std::string>(&v)) out << *s;
    else if (const auto* b = boost::any_cast<bool>(&v)) out << (*b ? "true" : "false");
    else if (const auto* d = boost::any_cast<double>(&v)) out << *d;
    else out << "true";
    out << "\n";
  }
}

std::string base_file_help() {
  return "Base files (--format auto tells them apart by their content):\n"
         "  csv          this project's CSV: header x,y,z,d (2D x,y,d; also radius/r, diameter, id, type, fixed, layer),\n"
         "               '# box L W', '# wall Y', '# critical MODEL DELTA'; y up\n"
         "  xyzr         plain text, one particle a line (Yade export.text '#format x_y_z_r', '# x y z r', or --columns)\n"
         "  lammps-data  LAMMPS data file, atom_style sphere/granular or hybrid sphere (write_data)\n"
         "  lammps-dump  LAMMPS/LIGGGHTS text dump (dump custom, with radius or diameter), plain or .gz; --frame; scaled or unscaled coordinates\n"
         "  vtk          .vtp/.vtu/.vtk with a radius, radii or diameter point array (LIGGGHTS custom/vtk, Yade, this project)\n"
         "  mercury      MercuryDPM .data (header N time xmin ymin zmin xmax ymax zmax; x y z vx vy vz r ...)\n"
         "The internal frame is x stream-wise, y up, z span-wise. Without --vertical, a foreign file's vertical is its\n"
         "one non-periodic axis (a dump's box flags), else the axis the base is thinner than 3 d along while wider\n"
         "than 5 d along the others (its flat side down); otherwise the command asks for --vertical.\n";
}

}  // namespace dem::options
