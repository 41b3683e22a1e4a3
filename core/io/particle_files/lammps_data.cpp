#include "core/io/particle_files/lammps_data.hpp"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"

namespace dem {

namespace {

/// What this project writes first on the title line of its data files.
constexpr std::string_view own_title = "base-roughness base:";

std::string_view strip_comment(std::string_view line) {
  const auto hash = line.find('#');
  return trim(hash == std::string_view::npos ? line : line.substr(0, hash));
}

/// Metres per length unit of a LAMMPS `units` style; 0 when it has none (lj).
double metres_per_unit(std::string_view style) {
  if (style == "si") return 1.0;
  if (style == "cgs") return 1e-2;
  if (style == "micro") return 1e-6;
  if (style == "nano") return 1e-9;
  if (style == "real" || style == "metal") return 1e-10;
  if (style == "electron") return 5.29177210903e-11;
  return 0.0;
}

/// The title line: LAMMPS's `units = X`, and this project's wall and critical model.
bool read_title(TextFile& file, std::string_view title, ParticleTable& t) {
  if (const auto u = title.find("units = "); u != std::string_view::npos) {
    std::string_view style = title.substr(u + 8);
    style = style.substr(0, style.find_first_of(" ,\t"));
    if (const double m = metres_per_unit(style); m > 0.0) {
      t.unit_scale = m;
      if (m != 1.0) t.notes.push_back("LAMMPS units " + std::string(style) + ": lengths scaled to metres");
    } else {
      t.notes.push_back("LAMMPS units " + std::string(style) + " have no length in metres: lengths taken as metres unless --scale says otherwise");
    }
  }
  if (title.rfind(own_title, 0) != 0) return false;
  t.project_frame = true;
  // key=value words: wall=Y critical=MODEL:DELTA labels=types
  std::vector<std::string_view> w;
  split_fields(title.substr(own_title.size()), ' ', w);
  bool labels = false;
  for (const auto word : w) {
    const auto eq = word.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = word.substr(0, eq), value = word.substr(eq + 1);
    if (key == "wall") t.wall = number_or_fail(file, value, "wall");
    if (key == "labels") labels = value == "types";
    if (key == "critical") {
      const auto colon = value.find(':');
      if (colon == std::string_view::npos) file.fail("critical=MODEL:DELTA expected, got '" + std::string(word) + "'");
      CriticalModel m;
      m.kind = parse_critical_kind(value.substr(0, colon), "the title's critical model");
      m.delta = number_or_fail(file, value.substr(colon + 1), "critical delta");
      t.critical = m;
    }
  }
  t.wall_line = 1;
  return labels;
}

/// Column positions of the Atoms section.
struct AtomColumns {
  int id = 0, type = 1, diameter = 2, x = 4;  ///< sphere: id type diameter density x y z
  std::size_t min_fields = 7;
};

AtomColumns atom_columns(const TextFile& file, std::string_view style_comment, std::size_t n_fields) {
  std::vector<std::string_view> styles;
  split_fields(style_comment, ' ', styles);
  AtomColumns c;
  if (styles.empty()) {
    if (n_fields == 7 || n_fields == 10) return c;
    file.fail("'Atoms' without a style comment and " + std::to_string(n_fields) +
              " columns: expected atom_style sphere (id type diameter density x y z); write it with 'Atoms # sphere'");
  }
  if (styles[0] == "sphere" || styles[0] == "granular") return c;
  if (styles[0] == "hybrid") {
    if (styles.size() > 1 && styles[1] != "sphere" && styles[1] != "granular")
      file.fail("'Atoms # hybrid " + std::string(styles[1]) + " ...': the first sub-style must be sphere (for the diameter)");
    return AtomColumns{0, 1, 5, 2, 7};  // id type x y z diameter density ...
  }
  file.fail("'Atoms # " + std::string(styles[0]) +
            "': not an atom style with a diameter (expected sphere, granular or hybrid sphere)");
}

}  // namespace

ParticleTable read_lammps_data(TextFile& file) {
  ParticleTable t;
  t.path = file.path();
  t.format = "lammps-data";
  std::string_view line;
  if (!file.next_line(line)) throw InputError(file.path() + ": empty file");
  const bool labels_from_types = read_title(file, line, t);
  long long n_atoms = -1;
  std::vector<std::string_view> w;
  bool in_atoms = false, atoms_read = false;
  bool after_atoms = false;  ///< right after the Atoms rows: the next line must start a section
  // Header: counts and box, up to the first section keyword.
  while (file.next_line(line)) {
    const std::string_view body = strip_comment(line);
    if (body.empty()) continue;
    if (std::isalpha(static_cast<unsigned char>(body.front()))) {  // a section keyword
      after_atoms = false;
      in_atoms = body == "Atoms";
      if (in_atoms) {
        const auto hash = line.find('#');
        const std::string_view style = hash == std::string_view::npos ? std::string_view{} : trim(line.substr(hash + 1));
        if (n_atoms < 0) file.fail("'Atoms' before the 'atoms' count of the header");
        // Skip blank lines, then n_atoms lines.
        std::size_t got = 0;
        AtomColumns cols;
        // Reserved up to a million: a header's count is a claim, the rows are the file.
        const auto expected = static_cast<std::size_t>(std::min<long long>(n_atoms, 1 << 20));
        t.position.reserve(expected);
        t.diameter.reserve(expected);
        t.id.reserve(expected);
        t.type.reserve(expected);
        while (got < static_cast<std::size_t>(n_atoms) && file.next_line(line)) {
          const std::string_view row = strip_comment(line);
          if (row.empty()) continue;
          split_fields(row, ' ', w);
          if (std::isalpha(static_cast<unsigned char>(row.front())))
            file.fail("section 'Atoms' ends after " + std::to_string(got) + " atoms, the header says " +
                      std::to_string(n_atoms) + " (truncated)");
          if (got == 0) cols = atom_columns(file, style, w.size());
          if (w.size() < cols.min_fields)
            file.fail("expected at least " + std::to_string(cols.min_fields) + " columns in 'Atoms', got " +
                      std::to_string(w.size()));
          t.id.push_back(integer_or_fail(file, w[cols.id], "atom-ID"));
          t.type.push_back(static_cast<int>(integer_or_fail(file, w[cols.type], "atom-type")));
          const double d = number_or_fail(file, w[cols.diameter], "diameter");
          if (!(d > 0.0)) file.fail("the diameter '" + std::string(w[cols.diameter]) + "' must be positive");
          t.diameter.push_back(d);
          t.position.push_back({number_or_fail(file, w[cols.x], "x"), number_or_fail(file, w[cols.x + 1], "y"),
                                number_or_fail(file, w[cols.x + 2], "z")});
          t.line.push_back(file.line_number());
          ++got;
        }
        if (got < static_cast<std::size_t>(n_atoms))
          file.fail("the file ends after " + std::to_string(got) + " atoms of 'Atoms', the header says " +
                    std::to_string(n_atoms) + " (truncated)");
        atoms_read = true;
        after_atoms = true;
      }
      continue;  // other sections: their numeric lines are skipped below
    }
    if (after_atoms)  // a row past the header's count: LAMMPS refuses the file, so does this reader
      file.fail("section 'Atoms' holds more rows than the header's " + std::to_string(n_atoms) +
                " atoms (the count is wrong, or rows were added)");
    if (atoms_read || in_atoms) continue;
    split_fields(body, ' ', w);
    if (w.size() == 2 && w[1] == "atoms") {
      n_atoms = integer_or_fail(file, w[0], "atoms");
      if (n_atoms < 0) file.fail("a negative number of atoms");
    } else if (w.size() == 4 && (w[2] == "xlo" || w[2] == "ylo" || w[2] == "zlo")) {
      const int a = w[2][0] - 'x';
      AxisBounds& b = t.box[a];
      b.lo = number_or_fail(file, w[0], std::string(w[2]));
      b.hi = number_or_fail(file, w[1], std::string(w[3]));
      if (!(b.hi > b.lo)) file.fail(std::string(w[3]) + " must exceed " + std::string(w[2]));
      b.known = true;
    } else if (w.size() == 6 && w[3] == "xy") {
      file.fail("a triclinic box (xy xz yz) is not supported: a base needs an orthogonal periodic box");
    }
  }
  if (n_atoms < 0) throw InputError(file.path() + ": not a LAMMPS data file (no 'N atoms' line in the header)");
  if (!atoms_read && n_atoms > 0) throw InputError(file.path() + ": no 'Atoms' section");
  if (labels_from_types)
    for (const int type : t.type) t.label.push_back(type - 1);
  if (!t.project_frame)
    t.notes.push_back("a data file does not record which axes are periodic: the lateral axes are taken as periodic");
  return t;
}

template <int Dim>
void write_lammps_data(const Base<Dim>& base, const std::string& path) {
  const double d = base.particles.empty() ? 1e-3 : base.particles.front().diameter;
  const double bottom = base.wall_height();
  // Layer labels, where the base has them, are the atom types (label + 1).
  int n_types = 1;
  if (base.has_labels())
    for (const auto& p : base.particles) n_types = std::max(n_types, p.label + 1);
  write_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    // The title: what read_lammps_data takes back (key=value), LAMMPS's units, the origin.
    out << own_title << " wall=" << base.wall_height();
    if (base.critical) out << " critical=" << to_string(base.critical->kind) << ':' << base.critical->delta;
    if (base.has_labels()) out << " labels=types";
    out << " frame=x-streamwise,y-up,z-spanwise, units = si, from " << base.origin;
    out << "\n\n" << base.n_particles() << " atoms\n" << n_types << " atom types\n\n";
    out << 0.0 << ' ' << base.box.length[0] << " xlo xhi\n";
    out << bottom - d << ' ' << base.top_height() + 2.0 * d << " ylo yhi\n";
    if constexpr (Dim == 3) out << 0.0 << ' ' << base.box.length[1] << " zlo zhi\n";
    else out << -0.5 * d << ' ' << 0.5 * d << " zlo zhi\n";
    out << "\nAtoms # sphere\n\n";
    std::size_t id = 0;
    for (const auto& p : base.particles) {
      out << ++id << ' ' << (base.has_labels() ? p.label + 1 : 1) << ' ' << p.diameter << " 2500 " << p.centre[0] << ' ' << p.centre[1] << ' '
          << (Dim == 3 ? p.centre[Dim - 1] : 0.0) << '\n';
    }
  });
}

template void write_lammps_data<2>(const Base<2>&, const std::string&);
template void write_lammps_data<3>(const Base<3>&, const std::string&);

}  // namespace dem
