#include "core/io/particle_files/lammps_dump.hpp"

#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/particle_files/column_layout.hpp"

namespace dem {

namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

/// The next line, which must be the item `item`.
void expect_item(TextFile& file, std::string_view item, std::string_view& line) {
  if (!file.next_line(line)) file.fail("the file ends before 'ITEM: " + std::string(item) + "'");
  if (!starts_with(trim(line), "ITEM: " + std::string(item)))
    file.fail("expected 'ITEM: " + std::string(item) + "', got '" + std::string(trim(line)) + "'");
}

std::string_view value_line(TextFile& file, std::string_view after) {
  std::string_view line;
  if (!file.next_line(line)) file.fail("the file ends after 'ITEM: " + std::string(after) + "'");
  return trim(line);
}

/// The box of a frame: `ITEM: BOX BOUNDS [xy xz yz] f1 f2 f3` and three lines.
void read_box(TextFile& file, std::string_view item_line, ParticleTable* t) {
  std::vector<std::string_view> words;
  split_fields(item_line, ' ', words);  // ITEM: BOX BOUNDS ...
  std::vector<std::string_view> flags(words.begin() + 3, words.end());
  if (!flags.empty() && flags.front() == "xy")
    file.fail("a triclinic box (xy xz yz) is not supported: a base needs an orthogonal periodic box");
  if (!flags.empty() && flags.size() != 3)
    file.fail("'ITEM: BOX BOUNDS' needs three boundary flags (e.g. pp pp fm), got " + std::to_string(flags.size()));
  std::vector<std::string_view> f;
  for (int a = 0; a < 3; ++a) {
    const std::string_view line = value_line(file, "BOX BOUNDS");
    split_fields(line, ' ', f);
    if (f.size() < 2) file.fail("box bounds: expected 'lo hi', got '" + std::string(line) + "'");
    const char* axis[3] = {"xlo", "ylo", "zlo"};
    const double lo = number_or_fail(file, f[0], axis[a]);
    const double hi = number_or_fail(file, f[1], std::string(1, "xyz"[a]) + "hi");
    if (!(hi > lo)) file.fail("box bounds: hi must exceed lo");
    if (!t) continue;
    AxisBounds& b = t->box[a];
    b.known = true;
    b.lo = lo;
    b.hi = hi;
    if (!flags.empty()) {
      b.periodic = flags[a] == "pp";
      b.periodic_known = true;
    }
  }
}

}  // namespace

FrameChoice FrameChoice::parse(const std::string& text) {
  FrameChoice c;
  if (text == "first") c.kind = Kind::first;
  else if (text == "last") c.kind = Kind::last;
  else if (long long ts = 0; parse_integer(text, ts) && ts >= 0) {
    c.kind = Kind::timestep;
    c.timestep = ts;
  } else {
    throw InputError("--frame: expected 'first', 'last' or a timestep, got '" + text + "'");
  }
  return c;
}

std::string FrameChoice::describe() const {
  switch (kind) {
    case Kind::first: return "first";
    case Kind::last: return "last";
    case Kind::timestep: return "timestep " + std::to_string(timestep);
  }
  return "";
}

std::vector<DumpFrame> scan_dump_frames(TextFile& file) {
  std::vector<DumpFrame> frames;
  std::string_view line;
  while (file.next_line(line)) {
    if (trim(line).empty()) continue;
    DumpFrame fr;
    // dump_modify units/time yes: 'ITEM: UNITS' and 'ITEM: TIME' before the timestep.
    while (trim(line) == "ITEM: UNITS" || trim(line) == "ITEM: TIME") {
      const bool time = trim(line) == "ITEM: TIME";
      const std::string_view value = value_line(file, time ? "TIME" : "UNITS");
      if (time) fr.time = number_or_fail(file, value, "time");
      if (!file.next_line(line)) file.fail("the file ends before 'ITEM: TIMESTEP'");
    }
    if (!starts_with(trim(line), "ITEM: TIMESTEP"))
      file.fail("expected 'ITEM: TIMESTEP' (a LAMMPS dump frame), got '" + std::string(trim(line)) + "'");
    fr.timestep = integer_or_fail(file, value_line(file, "TIMESTEP"), "timestep");
    std::string_view item;
    expect_item(file, "NUMBER OF ATOMS", item);
    const long long n = integer_or_fail(file, value_line(file, "NUMBER OF ATOMS"), "number of atoms");
    if (n < 0) file.fail("a negative number of atoms");
    fr.n_atoms = static_cast<std::size_t>(n);
    fr.box_offset = file.offset();
    expect_item(file, "BOX BOUNDS", item);
    fr.box_line = file.line_number();
    read_box(file, trim(item), nullptr);
    expect_item(file, "ATOMS", item);
    fr.header_line = file.line_number();
    // Skip the atoms, checking that the next frame does not start early.
    const std::size_t got = file.skip_lines(fr.n_atoms);
    if (got < fr.n_atoms)
      file.fail_at(fr.header_line, "frame at timestep " + std::to_string(fr.timestep) + ": 'NUMBER OF ATOMS' says " +
                                       std::to_string(fr.n_atoms) + ", the file ends after " + std::to_string(got) +
                                       " atom lines (truncated)");
    frames.push_back(fr);
  }
  if (frames.empty()) throw InputError(file.path() + ": no frame (an empty dump)");
  return frames;
}

ParticleTable read_dump_frame(TextFile& file, const DumpFrame& fr, std::size_t n_frames) {
  ParticleTable t;
  t.path = file.path();
  t.format = "lammps-dump";
  t.timestep = fr.timestep;
  t.time = fr.time;
  t.n_frames = n_frames;
  // Back to the frame's box line: its box and columns are read now.
  file.seek(fr.box_offset, fr.box_line - 1);
  std::string_view item;
  file.next_line(item);
  read_box(file, trim(item), &t);
  std::string_view atoms_item;
  file.next_line(atoms_item);
  atoms_item = trim(atoms_item);
  std::vector<std::string_view> names;
  split_fields(atoms_item, ' ', names);
  names.erase(names.begin(), names.begin() + 2);  // "ITEM:" "ATOMS"
  if (names.empty())
    file.fail_at(fr.header_line, "'ITEM: ATOMS' names no columns (an old dump without column names is not supported)");
  const ColumnLayout layout = make_layout(names, ColumnNames::dump, file, fr.header_line, 3);
  start_table(layout, fr.n_atoms, t);
  std::vector<std::string_view> fields;
  std::string_view line;
  for (std::size_t i = 0; i < fr.n_atoms; ++i) {
    file.next_line(line);
    split_fields(line, ' ', fields);
    if (!fields.empty() && fields.front() == "ITEM:")
      file.fail("frame at timestep " + std::to_string(fr.timestep) + ": 'NUMBER OF ATOMS' says " +
                std::to_string(fr.n_atoms) + ", the frame has " + std::to_string(i) + " (truncated)");
    append_row(file, fields, layout, t);
  }
  const bool scaled[3] = {layout.has(Column::xs), layout.has(Column::ys), layout.has(Column::zs)};
  for (auto& p : t.position)
    for (int a = 0; a < 3; ++a)
      if (scaled[a]) p[a] = t.box[a].lo + p[a] * (t.box[a].hi - t.box[a].lo);
  if (scaled[0] || scaled[1] || scaled[2]) t.notes.push_back("scaled coordinates converted with the frame's box");
  t.n_coords = 3;
  return t;
}

ParticleTable read_lammps_dump(TextFile& file, const FrameChoice& choice) {
  const std::vector<DumpFrame> frames = scan_dump_frames(file);
  const DumpFrame* pick = nullptr;
  switch (choice.kind) {
    case FrameChoice::Kind::first: pick = &frames.front(); break;
    case FrameChoice::Kind::last: pick = &frames.back(); break;
    case FrameChoice::Kind::timestep:
      for (const auto& f : frames)
        if (f.timestep == choice.timestep) pick = &f;
      if (!pick) {
        std::ostringstream msg;
        msg << file.path() << ": --frame " << choice.timestep << ": no frame at that timestep (the file has "
            << frames.size() << " frame(s), timesteps " << frames.front().timestep << " to " << frames.back().timestep
            << ")";
        throw InputError(msg.str());
      }
      break;
  }
  return read_dump_frame(file, *pick, frames.size());
}

}  // namespace dem
