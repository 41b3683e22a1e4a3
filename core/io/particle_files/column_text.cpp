#include "core/io/particle_files/column_text.hpp"

#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/particle_files/column_layout.hpp"

namespace dem {

namespace {

/// `# box`, `# wall`, `# critical` of this project's CSV; false for a
/// plain comment.
/// The line of the first `# box`, `# wall`, `# critical`: a second one is refused.
struct DirectiveLines {
  std::size_t box = 0, wall = 0, critical = 0;
};

bool read_directive(TextFile& file, std::string_view line, int dim, ParticleTable& t, DirectiveLines& seen) {
  std::vector<std::string_view> words;
  split_fields(line.substr(1), ' ', words);
  if (words.empty()) return false;
  const std::string_view word = words.front();
  std::size_t* first = word == "box" ? &seen.box : word == "wall" ? &seen.wall : word == "critical" ? &seen.critical : nullptr;
  if (first) {
    if (*first != 0)
      file.fail("a second '# " + std::string(word) + "' line (the first is line " + std::to_string(*first) +
                "): which one is meant?");
    *first = file.line_number();
  }
  if (word == "wall") {
    if (words.size() != 2) file.fail("'# wall' needs one height (y of the flat plane)");
    t.wall = number_or_fail(file, words[1], "wall");
    t.wall_line = file.line_number();
    return true;
  }
  if (word == "critical") {
    if (words.size() != 3)
      file.fail("'# critical' needs a model and its thickness delta/d (e.g. '# critical staggered 0.5')");
    CriticalModel m;
    try {
      m.kind = parse_critical_kind(words[1], "'# critical'");
    } catch (const InputError& e) {
      file.fail(e.what());
    }
    m.delta = number_or_fail(file, words[2], "critical delta");
    if (!(m.delta > 0.0)) file.fail("'# critical': delta/d must be positive");
    t.critical = m;
    return true;
  }
  if (word != "box") return false;
  if (words.size() - 1 != static_cast<std::size_t>(dim - 1))
    file.fail(std::string("'# box' needs ") + (dim == 2 ? "one length (L)" : "two lengths (L W)") +
              ", got " + std::to_string(words.size() - 1));
  t.lateral_lengths.clear();
  for (std::size_t k = 1; k < words.size(); ++k) {
    const double L = number_or_fail(file, words[k], "box");
    if (!(L > 0.0)) file.fail("'# box' lengths must be positive");
    t.lateral_lengths.push_back(L);
  }
  return true;
}

/// The column names of a `#` header line, or empty when its words are not
/// all column names with at least the coordinates and a size.
std::vector<std::string_view> header_names(std::string_view comment) {
  std::string_view body = trim(comment.substr(1));
  if (body.rfind("format", 0) == 0) body = trim(body.substr(6));
  std::vector<std::string_view> words;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= body.size(); ++i)
    if (i == body.size() || body[i] == ' ' || body[i] == '\t' || body[i] == ',' || body[i] == '_') {
      if (i > start) words.push_back(body.substr(start, i - start));
      start = i + 1;
    }
  bool x = false, y = false, size = false;
  for (const auto w : words) {
    for (const char c : w)
      if (!std::isalnum(static_cast<unsigned char>(c))) return {};
    const auto col = column_named(w, ColumnNames::text);
    x |= col == Column::x;
    y |= col == Column::y;
    size |= col == Column::radius || col == Column::diameter;
  }
  if (!(x && y && size)) return {};
  return words;
}

}  // namespace

ParticleTable read_csv_table(TextFile& file, int dim) {
  ParticleTable t;
  t.path = file.path();
  t.format = "csv";
  t.project_frame = true;
  ColumnLayout layout;
  bool have_header = false;
  std::vector<std::string_view> fields;
  std::string_view raw;
  DirectiveLines seen;
  while (file.next_line(raw)) {
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      read_directive(file, line, dim, t, seen);
      continue;
    }
    split_fields(line, ',', fields);
    if (!have_header) {
      layout = make_layout(fields, ColumnNames::csv, file, file.line_number(), dim);
      start_table(layout, file.text().size() / 32, t);
      have_header = true;
      continue;
    }
    append_row(file, fields, layout, t);
  }
  t.n_coords = dim;
  if (!have_header)
    throw InputError(file.path() + ": no header row (expected " +
                     std::string(dim == 2 ? "x,y,d[,layer]" : "x,y,z,d[,layer]") + ")");
  if (t.size() == 0 && !t.wall)
    throw InputError(file.path() + ": no particles after the header (a flat base needs a '# wall Y' line)");
  return t;
}

ParticleTable read_xyzr_table(TextFile& file, const std::vector<std::string>& columns) {
  ParticleTable t;
  t.path = file.path();
  t.format = "xyzr";
  std::vector<std::string_view> header, fields;
  std::size_t header_line = 0;
  ColumnLayout layout;
  bool started = false;
  char sep = ' ';
  std::string_view raw;
  while (file.next_line(raw)) {
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (!started)
        if (auto names = header_names(line); !names.empty()) {
          header = std::move(names);
          header_line = file.line_number();
        }
      continue;
    }
    if (!started) {
      sep = line.find(',') != std::string_view::npos ? ',' : ' ';
      split_fields(line, sep, fields);
      std::vector<std::string_view> names;
      std::string given;
      if (!columns.empty()) {
        for (const auto& c : columns) names.emplace_back(c);
        t.notes.push_back("columns from --columns");
      } else if (!header.empty()) {
        names = header;
        t.notes.push_back("columns from the header on line " + std::to_string(header_line));
      } else if (fields.size() == 4 || fields.size() == 3) {
        static const std::vector<std::string_view> xyzr{"x", "y", "z", "r"}, xyr{"x", "y", "r"};
        names = fields.size() == 4 ? xyzr : xyr;
        t.assumed_columns = true;
        t.notes.push_back(std::string("no header: columns taken as ") + (fields.size() == 4 ? "x y z r" : "x y r") +
                          " (the format's order; --columns says otherwise)");
      } else {
        file.fail("no header naming the columns and " + std::to_string(fields.size()) +
                  " fields a line: give --columns (e.g. --columns id,type,x,y,z,r)");
      }
      layout = make_layout(names, ColumnNames::text, file, columns.empty() && !header.empty() ? header_line : file.line_number(),
                           2);
      start_table(layout, file.text().size() / 32, t);
      started = true;
    } else {
      split_fields(line, sep, fields);
    }
    append_row(file, fields, layout, t);
  }
  if (!started) throw InputError(file.path() + ": no particle lines");
  return t;
}

}  // namespace dem
