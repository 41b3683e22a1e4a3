#include "core/io/particle_files/mercury_data.hpp"

#include <algorithm>
#include <vector>

#include "core/common/errors.hpp"

namespace dem {

namespace {

struct MercuryFrame {
  std::size_t header_offset = 0, header_line = 0, n = 0;
};

bool all_numbers(const std::vector<std::string_view>& f) {
  double v = 0.0;
  for (const auto x : f)
    if (!parse_double(x, v)) return false;
  return !f.empty();
}

}  // namespace

bool looks_like_mercury(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (lines.size() < 2 && pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view l = trim(text.substr(pos, nl - pos));
    if (!l.empty()) lines.push_back(l);
    pos = nl + 1;
  }
  if (lines.empty()) return false;
  std::vector<std::string_view> head, row;
  split_fields(lines[0], ' ', head);
  long long n = 0;
  if ((head.size() != 6 && head.size() != 8) || !all_numbers(head) || !parse_integer(head[0], n) || n < 0)
    return false;
  if (n == 0) return true;
  if (lines.size() < 2) return false;
  split_fields(lines[1], ' ', row);
  return all_numbers(row) && row.size() > head.size();
}

ParticleTable read_mercury_data(TextFile& file, const FrameChoice& choice) {
  std::vector<MercuryFrame> frames;
  std::vector<std::string_view> f;
  std::string_view line;
  int dim = 0;
  while (true) {
    const std::size_t offset = file.offset();
    if (!file.next_line(line)) break;
    if (trim(line).empty()) continue;
    split_fields(line, ' ', f);
    if (f.size() != 6 && f.size() != 8)
      file.fail("expected a MercuryDPM frame header 'N time xmin ymin zmin xmax ymax zmax' (8 numbers, 2D: 6), got " +
                std::to_string(f.size()) + " fields");
    const int this_dim = f.size() == 8 ? 3 : 2;
    if (dim != 0 && this_dim != dim) file.fail("a frame header of another dimension than the first");
    dim = this_dim;
    const long long n = integer_or_fail(file, f[0], "N");
    if (n < 0) file.fail("a negative particle count");
    frames.push_back({offset, file.line_number(), static_cast<std::size_t>(n)});
    const std::size_t got = file.skip_lines(static_cast<std::size_t>(n));
    if (got < static_cast<std::size_t>(n))
      file.fail_at(frames.back().header_line, "the header says " + std::to_string(n) +
                                                  " particles, the file ends after " + std::to_string(got) + " (truncated)");
  }
  if (frames.empty()) throw InputError(file.path() + ": no frame (an empty file)");
  std::size_t k = frames.size() - 1;
  if (choice.kind == FrameChoice::Kind::first) k = 0;
  if (choice.kind == FrameChoice::Kind::timestep) {
    if (choice.timestep >= static_cast<long long>(frames.size()))
      throw InputError(file.path() + ": --frame " + std::to_string(choice.timestep) + ": the file has " +
                       std::to_string(frames.size()) + " frame(s), numbered from 0");
    k = static_cast<std::size_t>(choice.timestep);
  }
  const MercuryFrame& fr = frames[k];
  ParticleTable t;
  t.path = file.path();
  t.format = "mercury";
  t.n_frames = frames.size();
  t.n_coords = dim;
  file.seek(fr.header_offset, fr.header_line - 1);
  file.next_line(line);
  split_fields(line, ' ', f);
  t.time = number_or_fail(file, f[1], "time");
  const int nb = dim;  // box numbers per corner
  for (int a = 0; a < dim; ++a) {
    AxisBounds& b = t.box[a];
    b.lo = number_or_fail(file, f[2 + a], std::string(1, "xyz"[a]) + "min");
    b.hi = number_or_fail(file, f[2 + nb + a], std::string(1, "xyz"[a]) + "max");
    b.known = b.hi > b.lo;
  }
  const std::size_t min_fields = dim == 3 ? 7 : 5;
  const int radius_col = dim == 3 ? 6 : 4;
  const std::size_t expected = std::min<std::size_t>(fr.n, std::size_t{1} << 20);  // a declared count is a claim
  t.position.reserve(expected);
  t.diameter.reserve(expected);
  t.velocity.reserve(expected);
  for (std::size_t i = 0; i < fr.n; ++i) {
    file.next_line(line);
    split_fields(line, ' ', f);
    if (f.size() < min_fields)
      file.fail("expected at least " + std::to_string(min_fields) + " numbers (" +
                (dim == 3 ? "x y z vx vy vz radius" : "x y vx vy radius") + "), got " + std::to_string(f.size()));
    std::array<double, 3> p{0.0, 0.0, 0.0}, v{0.0, 0.0, 0.0};
    static const char* names3[] = {"x", "y", "z", "vx", "vy", "vz"};
    static const char* names2[] = {"x", "y", "vx", "vy"};
    for (int a = 0; a < dim; ++a) {
      p[a] = number_or_fail(file, f[a], dim == 3 ? names3[a] : names2[a]);
      v[a] = number_or_fail(file, f[dim + a], dim == 3 ? names3[3 + a] : names2[2 + a]);
    }
    const double r = number_or_fail(file, f[radius_col], "radius");
    if (!(r > 0.0)) file.fail("the radius '" + std::string(f[radius_col]) + "' must be positive");
    t.position.push_back(p);
    t.velocity.push_back(v);
    t.diameter.push_back(2.0 * r);
    t.line.push_back(file.line_number());
  }
  t.notes.push_back("frame " + std::to_string(k) + " of " + std::to_string(frames.size()) + " (time " +
                    std::to_string(*t.time) + ")");
  t.notes.push_back("a MercuryDPM .data file does not record which axes are periodic: the lateral axes are taken as periodic");
  return t;
}

}  // namespace dem
