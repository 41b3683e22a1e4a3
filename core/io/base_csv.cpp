#include "core/io/base_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"

namespace dem {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto pos = line.find(sep, start);
    out.push_back(trim(line.substr(start, pos - start)));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

struct Where {
  const std::string& path;
  std::size_t line;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  }
};

double parse_number(std::string_view field, std::string_view column, const Where& at) {
  double v = 0.0;
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || ptr != field.data() + field.size())
    at.fail("column '" + std::string(column) + "': '" + std::string(field) + "' is not a number");
  if (!std::isfinite(v))
    at.fail("column '" + std::string(column) + "': '" + std::string(field) + "' is not finite");
  return v;
}

template <int Dim>
constexpr std::array<const char*, Dim + 1> required_columns() {
  if constexpr (Dim == 2) return {"x", "y", "d"};
  else return {"x", "y", "z", "d"};
}

}  // namespace

template <int Dim>
BaseFile<Dim> read_base_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open the base file");
  BaseFile<Dim> file;
  file.base.origin = path;
  constexpr auto required = required_columns<Dim>();
  // column index of x, y, (z,) d, and layer (-1 if absent)
  std::array<int, Dim + 1> col{};
  col.fill(-1);
  int layer_col = -1;
  std::size_t n_columns = 0;
  bool have_header = false;
  std::string raw;
  std::size_t line_no = 0, wall_line = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const Where at{path, line_no};
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::istringstream words{std::string(line.substr(1))};
      std::string word;
      words >> word;
      if (word == "wall") {
        std::string tok, extra;
        if (!(words >> tok) || (words >> extra)) at.fail("'# wall' needs one height (y of the flat plane)");
        file.base.wall = parse_number(tok, "wall", at);
        wall_line = line_no;
        continue;
      }
      if (word == "critical") {
        std::string kind, tok, extra;
        if (!(words >> kind >> tok) || (words >> extra))
          at.fail("'# critical' needs a model and its thickness delta/d (e.g. '# critical staggered 0.5')");
        CriticalModel m;
        try {
          m.kind = parse_critical_kind(kind, "'# critical'");
        } catch (const InputError& e) {
          at.fail(e.what());
        }
        m.delta = parse_number(tok, "critical delta", at);
        if (!(m.delta > 0.0)) at.fail("'# critical': delta/d must be positive");
        file.base.critical = m;
        continue;
      }
      if (word != "box") continue;  // an ordinary comment
      std::vector<double> lengths;
      std::string tok;
      while (words >> tok) lengths.push_back(parse_number(tok, "box", at));
      if (lengths.size() != static_cast<std::size_t>(Dim - 1))
        at.fail(std::string("'# box' needs ") + (Dim == 2 ? "one length (L)" : "two lengths (L W)") +
                ", got " + std::to_string(lengths.size()));
      for (int k = 0; k < Dim - 1; ++k) {
        if (!(lengths[k] > 0.0)) at.fail("'# box' lengths must be positive");
        file.base.box.length[k] = lengths[k];
      }
      file.has_box = true;
      continue;
    }
    const auto fields = split(line, ',');
    if (!have_header) {
      n_columns = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string_view name = fields[i];
        bool known = false;
        for (int r = 0; r <= Dim; ++r)
          if (name == required[r]) {
            if (col[r] >= 0) at.fail("header: column '" + std::string(name) + "' appears twice");
            col[r] = static_cast<int>(i);
            known = true;
          }
        if (name == "layer") {
          if (layer_col >= 0) at.fail("header: column 'layer' appears twice");
          layer_col = static_cast<int>(i);
          known = true;
        }
        if (!known)
          at.fail("header: unexpected column '" + std::string(name) + "' (a " +
                  DimTraits<Dim>::name + " base has columns " +
                  (Dim == 2 ? "x,y,d[,layer]" : "x,y,z,d[,layer]") + ")");
      }
      for (int r = 0; r <= Dim; ++r)
        if (col[r] < 0)
          at.fail(std::string("header: missing column '") + required[r] + "' (expected " +
                  (Dim == 2 ? "x,y,d[,layer]" : "x,y,z,d[,layer]") + ")");
      have_header = true;
      continue;
    }
    if (fields.size() != n_columns)
      at.fail("expected " + std::to_string(n_columns) + " fields, got " +
              std::to_string(fields.size()));
    BaseParticle<Dim> p;
    for (int a = 0; a < Dim; ++a) p.centre[a] = parse_number(fields[col[a]], required[a], at);
    p.diameter = parse_number(fields[col[Dim]], "d", at);
    if (!(p.diameter > 0.0)) at.fail("the diameter d must be positive");
    if (layer_col >= 0) {
      const std::string_view f = fields[layer_col];
      int label = 0;
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), label);
      if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || label < 0)
        at.fail("column 'layer': '" + std::string(f) + "' is not a non-negative integer");
      p.label = label;
    }
    file.base.particles.push_back(p);
  }
  if (in.bad()) throw IoError(path + ": read error");
  if (!have_header) throw InputError(path + ": no header row (expected " +
                                     std::string(Dim == 2 ? "x,y,d[,layer]" : "x,y,z,d[,layer]") + ")");
  if (file.base.particles.empty() && !file.base.wall)
    throw InputError(path + ": no particles after the header (a flat base needs a '# wall Y' line)");
  if (file.base.wall && !file.base.particles.empty() && *file.base.wall > file.base.top_height()) {
    std::ostringstream msg;
    msg << "'# wall " << *file.base.wall << "' lies above the top of the base (y = " << file.base.top_height()
        << "): the flat plane must be under the particles";
    Where{path, wall_line}.fail(msg.str());
  }
  return file;
}

template <int Dim>
void write_base_csv(const Base<Dim>& base, const std::string& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    out << "# " << base.origin << "\n# box";
    for (int k = 0; k < Dim - 1; ++k) out << ' ' << base.box.length[k];
    if (base.wall) out << "\n# wall " << *base.wall;
    if (base.critical) out << "\n# critical " << to_string(base.critical->kind) << ' ' << base.critical->delta;
    out << '\n' << (Dim == 2 ? "x,y,d" : "x,y,z,d") << (base.has_labels() ? ",layer" : "") << '\n';
    for (const auto& p : base.particles) {
      for (int a = 0; a < Dim; ++a) out << p.centre[a] << ',';
      out << p.diameter;
      if (base.has_labels()) out << ',' << p.label;
      out << '\n';
    }
  });
}

template BaseFile<2> read_base_csv<2>(const std::string&);
template BaseFile<3> read_base_csv<3>(const std::string&);
template void write_base_csv<2>(const Base<2>&, const std::string&);
template void write_base_csv<3>(const Base<3>&, const std::string&);

}  // namespace dem
