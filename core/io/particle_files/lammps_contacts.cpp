#include "core/io/particle_files/lammps_contacts.hpp"

#include <string_view>

#include "core/common/errors.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

namespace {

/// "'FIELD' is not a number" (built by appending: GCC 12 warns, wrongly, of
/// an overlapping copy in the operator+ chain of a string_view's copy).
std::string not_a_number(std::string_view field) {
  std::string m = "'";
  m.append(field);
  m += "' is not a number";
  return m;
}

std::string_view next_or_fail(TextFile& file, const char* what) {
  std::string_view line;
  if (!file.next_line(line)) file.fail(std::string("the file ends before ") + what);
  return trim(line);
}

/** The frame's header up to its column line, which must name `columns`
 *  after "ITEM: <item>"; the number of rows. */
template <std::size_t N>
std::size_t read_header(TextFile& file, const char* count_item, const char* rows_item,
                        const std::array<const char*, N>& columns, long long& timestep) {
  if (next_or_fail(file, "'ITEM: TIMESTEP'") != "ITEM: TIMESTEP") file.fail("expected 'ITEM: TIMESTEP'");
  if (!parse_integer(next_or_fail(file, "the timestep"), timestep)) file.fail("the timestep is not an integer");
  if (next_or_fail(file, count_item) != std::string("ITEM: ") + count_item)
    file.fail(std::string("expected 'ITEM: ") + count_item + "'");
  long long n = 0;
  if (!parse_integer(next_or_fail(file, "the count"), n) || n < 0) file.fail("the count is not a non-negative integer");
  if (!next_or_fail(file, "'ITEM: BOX BOUNDS'").starts_with("ITEM: BOX BOUNDS")) file.fail("expected 'ITEM: BOX BOUNDS'");
  for (int k = 0; k < 3; ++k) next_or_fail(file, "the box's three lines");
  std::string expected = std::string("ITEM: ") + rows_item;
  for (const char* c : columns) expected += std::string(" ") + c;
  if (next_or_fail(file, "the column line") != expected)
    file.fail("expected the columns '" + expected + "' (the contact dump of this project's LAMMPS deck)");
  return static_cast<std::size_t>(n);
}

/// The numbers of a row of N columns.
template <std::size_t N>
std::array<double, N> read_row(TextFile& file, std::size_t k, std::size_t n) {
  std::string_view line;
  if (!file.next_line(line))
    file.fail("the frame says " + std::to_string(n) + " rows, the file ends after " + std::to_string(k) + " (truncated)");
  std::vector<std::string_view> fields;
  split_fields(trim(line), ' ', fields);
  if (fields.size() != N) file.fail("expected " + std::to_string(N) + " numbers, got " + std::to_string(fields.size()));
  std::array<double, N> v{};
  for (std::size_t c = 0; c < N; ++c)
    if (!parse_double(fields[c], v[c])) file.fail(not_a_number(fields[c]));
  return v;
}

}  // namespace

LammpsContactFrame read_lammps_pair_contacts(const std::string& path) {
  TextFile file(path);
  LammpsContactFrame frame;
  const std::size_t n = read_header(file, "NUMBER OF ENTRIES", "ENTRIES", lammps_pair_columns, frame.timestep);
  frame.pairs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto v = read_row<lammps_pair_columns.size()>(file, k, n);
    LammpsPairContact c;
    c.id_i = static_cast<long long>(v[0]);
    c.id_j = static_cast<long long>(v[1]);
    for (int a = 0; a < 3; ++a) {
      c.force[a] = v[2 + a] + v[5 + a];  // normal + tangential
      c.branch[a] = v[8 + a];
    }
    frame.pairs.push_back(c);
  }
  return frame;
}

std::vector<LammpsWallContact> read_lammps_wall_contacts(const std::string& path, long long* timestep) {
  TextFile file(path);
  long long ts = 0;
  const std::size_t n = read_header(file, "NUMBER OF ATOMS", "ATOMS", lammps_wall_columns, ts);
  if (timestep) *timestep = ts;
  std::vector<LammpsWallContact> walls;
  for (std::size_t k = 0; k < n; ++k) {
    const auto v = read_row<lammps_wall_columns.size()>(file, k, n);
    if (v[1] == 0.0) continue;  // not in contact
    LammpsWallContact c;
    c.id = static_cast<long long>(v[0]);
    for (int a = 0; a < 3; ++a) c.force[a] = v[2 + a], c.point[a] = v[5 + a];
    walls.push_back(c);
  }
  return walls;
}

std::vector<LammpsBasalForce> read_lammps_basal_force(const std::string& path) {
  TextFile file(path);
  std::vector<LammpsBasalForce> rows;
  std::string_view line;
  std::vector<std::string_view> fields;
  std::size_t width = 0;  // the first row's: every row the same
  while (file.next_line(line)) {
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    split_fields(line, ' ', fields);
    if (fields.size() != 4 && fields.size() != 1 + lammps_basal_values)
      file.fail("expected the timestep and 3 or 6 numbers (the base's force, the wall's), got " +
                std::to_string(fields.size()) + " fields");
    if (width == 0) width = fields.size();
    if (fields.size() != width)
      file.fail("a row of " + std::to_string(fields.size()) + " fields after rows of " + std::to_string(width));
    LammpsBasalForce r;
    if (!parse_integer(fields[0], r.timestep)) file.fail("the timestep '" + std::string(fields[0]) + "' is not an integer");
    if (!rows.empty() && r.timestep <= rows.back().timestep) file.fail("the timesteps do not increase");
    std::array<double, lammps_basal_values> v{};
    for (std::size_t c = 1; c < fields.size(); ++c)
      if (!parse_double(fields[c], v[c - 1])) file.fail(not_a_number(fields[c]));
    for (int a = 0; a < 3; ++a) r.force[a] = v[a] - v[3 + a];  // the wall's force on the flow, turned round
    rows.push_back(r);
  }
  if (rows.empty()) file.fail("no row (the run wrote none: was it shorter than one interval?)");
  return rows;
}

}  // namespace dem
