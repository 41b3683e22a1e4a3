#include "core/io/particle_files/column_layout.hpp"

#include <algorithm>
#include <array>

#include "core/common/errors.hpp"

namespace dem {

std::optional<Column> column_named(std::string_view n, ColumnNames names) {
  const bool dump = names == ColumnNames::dump;
  if (n == "x" || (dump && n == "xu")) return Column::x;
  if (n == "y" || (dump && n == "yu")) return Column::y;
  if (n == "z" || (dump && n == "zu")) return Column::z;
  if (dump && (n == "xs" || n == "xsu")) return Column::xs;
  if (dump && (n == "ys" || n == "ysu")) return Column::ys;
  if (dump && (n == "zs" || n == "zsu")) return Column::zs;
  if (n == "diameter" || (!dump && n == "d")) return Column::diameter;
  if (n == "radius" || (!dump && n == "r")) return Column::radius;
  if (n == "id") return Column::id;
  if (n == "type") return Column::type;
  if (n == "vx") return Column::vx;
  if (n == "vy") return Column::vy;
  if (n == "vz") return Column::vz;
  if (n == "omegax" || (!dump && n == "wx")) return Column::wx;
  if (n == "omegay" || (!dump && n == "wy")) return Column::wy;
  if (n == "omegaz" || (!dump && n == "wz")) return Column::wz;
  if (!dump && (n == "fixed" || n == "frozen")) return Column::fixed;
  if (!dump && n == "layer") return Column::layer;
  if (names == ColumnNames::csv) return std::nullopt;
  return Column::ignored;
}

int ColumnLayout::index(Column c) const {
  for (std::size_t i = 0; i < field.size(); ++i)
    if (field[i] == c) return static_cast<int>(i);
  return -1;
}

ColumnLayout make_layout(const std::vector<std::string_view>& names, ColumnNames kind,
                         const TextFile& file, std::size_t line, int n_coords_wanted) {
  ColumnLayout layout;
  const char* expected = kind == ColumnNames::csv
                             ? (n_coords_wanted == 2 ? "x,y,d[,layer]" : "x,y,z,d[,layer]")
                             : "x y z and radius or diameter";
  for (const std::string_view name : names) {
    const auto c = column_named(name, kind);
    if (!c)
      file.fail_at(line, "header: unexpected column '" + std::string(name) + "' (a " +
                             (n_coords_wanted == 2 ? "2D" : "3D") + " base has columns " + expected +
                             "; also accepted: radius or r instead of d, diameter, id, type, fixed, vx, vy, vz, wx, wy, wz)");
    if (kind == ColumnNames::csv && n_coords_wanted == 2 && *c == Column::z)
      file.fail_at(line, "header: unexpected column 'z' (a 2D base has columns " + std::string(expected) + ")");
    if (*c != Column::ignored && layout.has(*c))
      file.fail_at(line, "header: column '" + std::string(name) + "' appears twice (or with another name for the same quantity)");
    layout.field.push_back(*c);
    layout.name.emplace_back(name);
  }
  auto coordinate = [&](Column plain, Column scaled, const char* axis) {
    if (!layout.has(plain) && !layout.has(scaled))
      file.fail_at(line, std::string("header: missing column '") + axis + "' (expected " + expected + ")");
    if (layout.has(plain) && layout.has(scaled))
      file.fail_at(line, std::string("header: both scaled and unscaled coordinates along ") + axis);
  };
  coordinate(Column::x, Column::xs, "x");
  coordinate(Column::y, Column::ys, "y");
  if (n_coords_wanted == 3 || layout.has(Column::z) || layout.has(Column::zs))
    coordinate(Column::z, Column::zs, "z");
  if (layout.has(Column::radius) && layout.has(Column::diameter))
    file.fail_at(line, "header: both a radius and a diameter column");
  if (!layout.has(Column::radius) && !layout.has(Column::diameter))
    file.fail_at(line, kind == ColumnNames::csv
                           ? std::string("header: missing column 'd' (expected ") + expected + ")"
                           : "header: no radius or diameter column (the particle size is needed)");
  return layout;
}

void start_table(const ColumnLayout& layout, std::size_t n_declared, ParticleTable& table) {
  // Reserved up to a million rows: a declared count is a claim (a huge one
  // failed as a bare bad_alloc), the rows read are the file.
  const std::size_t n = std::min<std::size_t>(n_declared, std::size_t{1} << 20);
  table.n_coords = layout.has(Column::z) || layout.has(Column::zs) ? 3 : 2;
  table.position.reserve(n);
  table.diameter.reserve(n);
  table.line.reserve(n);
  if (layout.has(Column::vx) || layout.has(Column::vy) || layout.has(Column::vz)) table.velocity.reserve(n);
  if (layout.has(Column::wx) || layout.has(Column::wy) || layout.has(Column::wz)) table.omega.reserve(n);
  if (layout.has(Column::id)) table.id.reserve(n);
  if (layout.has(Column::type)) table.type.reserve(n);
  if (layout.has(Column::fixed)) table.fixed.reserve(n);
  if (layout.has(Column::layer)) table.label.reserve(n);
}

void append_row(const TextFile& file, const std::vector<std::string_view>& fields,
                const ColumnLayout& layout, ParticleTable& table) {
  if (fields.size() != layout.field.size())
    file.fail("expected " + std::to_string(layout.field.size()) + " fields, got " +
              std::to_string(fields.size()));
  std::array<double, 3> pos{0.0, 0.0, 0.0}, vel{0.0, 0.0, 0.0}, omega{0.0, 0.0, 0.0};
  double size = 0.0;
  bool has_v = false, has_w = false;
  long long id = 0, type = 0, fixed = 0, label = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string_view f = fields[i];
    const std::string& name = layout.name[i];
    switch (layout.field[i]) {
      case Column::x: case Column::xs: pos[0] = number_or_fail(file, f, name); break;
      case Column::y: case Column::ys: pos[1] = number_or_fail(file, f, name); break;
      case Column::z: case Column::zs: pos[2] = number_or_fail(file, f, name); break;
      case Column::diameter: size = number_or_fail(file, f, name); break;
      case Column::radius: size = 2.0 * number_or_fail(file, f, name); break;
      case Column::vx: vel[0] = number_or_fail(file, f, name); has_v = true; break;
      case Column::vy: vel[1] = number_or_fail(file, f, name); has_v = true; break;
      case Column::vz: vel[2] = number_or_fail(file, f, name); has_v = true; break;
      case Column::wx: omega[0] = number_or_fail(file, f, name); has_w = true; break;
      case Column::wy: omega[1] = number_or_fail(file, f, name); has_w = true; break;
      case Column::wz: omega[2] = number_or_fail(file, f, name); has_w = true; break;
      case Column::id: id = integer_or_fail(file, f, name); break;
      case Column::type: type = integer_or_fail(file, f, name); break;
      case Column::fixed: {
        double v = number_or_fail(file, f, name);
        if (v != 0.0 && v != 1.0) file.fail("column '" + name + "': '" + std::string(f) + "' is not 0 or 1");
        fixed = static_cast<long long>(v);
        break;
      }
      case Column::layer:
        if (!parse_integer(f, label) || label < 0)
          file.fail("column '" + name + "': '" + std::string(f) + "' is not a non-negative integer");
        break;
      case Column::ignored: break;
    }
  }
  if (!(size > 0.0))
    file.fail(std::string(layout.has(Column::radius) ? "the radius" : "the diameter") + " '" +
              std::string(fields[layout.index(layout.has(Column::radius) ? Column::radius : Column::diameter)]) +
              "' must be positive");
  table.position.push_back(pos);
  table.diameter.push_back(size);
  table.line.push_back(file.line_number());
  if (has_v) table.velocity.push_back(vel);
  if (has_w) table.omega.push_back(omega);
  if (layout.has(Column::id)) table.id.push_back(id);
  if (layout.has(Column::type)) table.type.push_back(static_cast<int>(type));
  if (layout.has(Column::fixed)) table.fixed.push_back(static_cast<int>(fixed));
  if (layout.has(Column::layer)) table.label.push_back(static_cast<int>(label));
}

}  // namespace dem
