#include "core/io/base_file.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "core/bases/base_checks.hpp"
#include "core/common/allocation.hpp"
#include "core/common/errors.hpp"
#include "core/io/particle_files/column_text.hpp"
#include "core/io/particle_files/lammps_data.hpp"
#include "core/io/particle_files/mercury_data.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/particle_files/vtk_particles.hpp"

namespace dem {

namespace {

constexpr const char* axis_names = "xyz";

std::string fmt(double v, int precision = 4) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

/// The first line of a file that is not blank, for the message of a file
/// of no known format.
std::string first_line(std::string_view text) {
  std::size_t pos = 0;
  std::size_t n = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    ++n;
    const std::string_view l = trim(text.substr(pos, nl - pos));
    if (!l.empty()) return std::to_string(n) + ": '" + std::string(l.substr(0, 80)) + (l.size() > 80 ? "...'" : "'");
    pos = nl + 1;
  }
  return "1: (empty)";
}

ParticleTable read_table_as(const std::string& path, const BaseReadOptions& o, int dim) {
  ParticleFormat format = o.format;
  if (format == ParticleFormat::vtk) return read_vtk_particles(path);
  TextFile file(path);
  if (format == ParticleFormat::automatic) {
    if (looks_like_vtk(file.text())) return read_vtk_particles(path);
    if (looks_binary(file.text()))
      throw InputError(path + ": a binary file, not a particle file of a known format (tried " +
                       particle_format_names().substr(5) + "; binary LAMMPS dumps are not read: write a text dump)");
    format = detect_particle_format(std::string_view(file.text()).substr(0, 1 << 16));
    if (format == ParticleFormat::automatic)
      throw InputError(path + ":" + first_line(file.text()) + ": matches no known format (tried " +
                       particle_format_names().substr(5) + "); give --format");
  }
  switch (format) {
    case ParticleFormat::csv: return read_csv_table(file, dim);
    case ParticleFormat::xyzr: return read_xyzr_table(file, o.columns);
    case ParticleFormat::lammps_data: return read_lammps_data(file);
    case ParticleFormat::lammps_dump: return read_lammps_dump(file, o.frame);
    case ParticleFormat::mercury: return read_mercury_data(file, o.frame);
    default: break;
  }
  throw InputError(path + ": no reader for the format " + to_string(format));
}

ParticleTable read_table(const std::string& path, const BaseReadOptions& o, int dim) {
  return allocating("the particles of '" + path + "'", -1.0, 0.0, "the file: its rows and its declared counts",
                    [&] { return read_table_as(path, o, dim); });
}

/// Where particle `i` is in the file, for messages.
std::string where(const ParticleTable& t, std::size_t i) {
  if (i < t.line.size()) return t.path + ":" + std::to_string(t.line[i]);
  return t.path + ": particle " + std::to_string(i + 1);
}

/// Keeps the particles for which `keep(i)` holds, in every column.
template <class Keep>
void keep_rows(ParticleTable& t, Keep keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!keep(i)) continue;
    t.position[k] = t.position[i];
    t.diameter[k] = t.diameter[i];
    if (!t.velocity.empty()) t.velocity[k] = t.velocity[i];
    if (!t.omega.empty()) t.omega[k] = t.omega[i];
    if (!t.id.empty()) t.id[k] = t.id[i];
    if (!t.type.empty()) t.type[k] = t.type[i];
    if (!t.fixed.empty()) t.fixed[k] = t.fixed[i];
    if (!t.label.empty()) t.label[k] = t.label[i];
    if (!t.line.empty()) t.line[k] = t.line[i];
    ++k;
  }
  auto cut = [k](auto& v) {
    if (!v.empty()) v.resize(k);
  };
  cut(t.position), cut(t.diameter), cut(t.velocity), cut(t.omega), cut(t.id), cut(t.type), cut(t.fixed), cut(t.label),
      cut(t.line);
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) {
    if (!s.empty()) s += ',';
    s += std::to_string(x);
  }
  return s;
}

/// --types, --fixed-only: which particles of the file are the base.
void select_by_columns(ParticleTable& t, const BaseReadOptions& o, std::vector<std::string>& taken) {
  if (!o.types.empty()) {
    if (t.type.empty()) throw InputError("--types: " + t.path + " has no type column");
    const std::set<int> present(t.type.begin(), t.type.end());
    const std::set<int> wanted(o.types.begin(), o.types.end());
    keep_rows(t, [&](std::size_t i) { return wanted.count(t.type[i]) > 0; });
    if (t.size() == 0)
      throw InputError("--types " + join(o.types) + " select no particle of " + t.path + " (its types: " +
                       join(std::vector<int>(present.begin(), present.end())) + ")");
    taken.push_back("types " + join(o.types));
  }
  if (o.fixed_only) {
    if (t.fixed.empty()) throw InputError("--fixed-only: " + t.path + " has no fixed or frozen column");
    keep_rows(t, [&](std::size_t i) { return t.fixed[i] != 0; });
    if (t.size() == 0) throw InputError("--fixed-only: no particle of " + t.path + " is fixed");
    taken.push_back("fixed ones");
  }
}

/// Mean diameter, extent along each file axis (centre spread plus d), in d.
struct Shape {
  double d = 0.0;
  std::array<double, 3> lo{}, hi{}, thickness{};  ///< thickness in units of d
};

Shape shape_of(const ParticleTable& t) {
  Shape s;
  for (int a = 0; a < 3; ++a) {
    s.lo[a] = std::numeric_limits<double>::infinity();
    s.hi[a] = -s.lo[a];
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    sum += t.diameter[i];
    for (int a = 0; a < 3; ++a) {
      s.lo[a] = std::min(s.lo[a], t.position[i][a]);
      s.hi[a] = std::max(s.hi[a], t.position[i][a]);
    }
  }
  s.d = t.size() ? sum / static_cast<double>(t.size()) : 0.0;
  for (int a = 0; a < 3; ++a) s.thickness[a] = t.size() ? (s.hi[a] - s.lo[a]) / s.d + 1.0 : 0.0;
  return s;
}

constexpr double thin_limit = 3.0, wide_limit = 5.0;  ///< in d: a base's vertical and lateral extents

std::string extents(const Shape& s, const std::vector<int>& axes) {
  std::string out;
  for (int a : axes) out += (out.empty() ? "" : ", ") + fmt(s.thickness[a], 3) + " d along " + axis_names[a];
  return out;
}

/// The sense of a detected vertical: the flat side (more centres within
/// 0.1 d of the extreme: the side that rested on a wall) is down.
int flat_side_sign(const ParticleTable& t, const Shape& s, int a, std::string& why) {
  std::size_t at_lo = 0, at_hi = 0;
  for (const auto& p : t.position) {
    at_lo += p[a] < s.lo[a] + 0.1 * s.d ? 1 : 0;
    at_hi += p[a] > s.hi[a] - 0.1 * s.d ? 1 : 0;
  }
  if (at_hi > at_lo) {
    why += "; its flat side (" + std::to_string(at_hi) + " centres within 0.1 d of the top of the file's " +
           axis_names[a] + " range against " + std::to_string(at_lo) + " of the bottom) is taken as down";
    return -1;
  }
  return 1;
}

struct Frame {
  AxisChoice vertical;
  int streamwise = 0, spanwise = 2, normal = -1;  ///< file axes; normal: 2D's out-of-plane axis
};

Frame choose_frame(const ParticleTable& t, const BaseReadOptions& o, int dim, BaseSource& src) {
  const Shape s = shape_of(t);
  Frame f;
  // The candidate axes: all three in 3D; in 2D the plane of the discs.
  std::vector<int> axes{0, 1, 2};
  if (dim == 2) {
    if (t.n_coords == 2) {
      f.normal = 2;
    } else {
      const double tiny = 1e-9 * std::max(s.d, 1e-300);
      std::vector<int> flat;
      for (int a = 0; a < 3; ++a)
        if (t.size() == 0 || s.hi[a] - s.lo[a] <= tiny) flat.push_back(a);
      int used = -1;
      if (o.vertical && o.streamwise) used = 3 - o.vertical->axis - *o.streamwise;
      if (used >= 0) {
        if (std::find(flat.begin(), flat.end(), used) == flat.end())
          throw InputError(t.path + ": a 2D base lies in one plane, but its particles spread along " +
                           std::string(1, axis_names[used]) + " (" + fmt(s.thickness[used], 3) +
                           " d), the axis --vertical and --streamwise leave out (run dem3d)");
        f.normal = used;
      } else if (flat.empty()) {
        throw InputError(t.path + ": a 2D base lies in one plane, but its particles spread along x, y and z (" +
                         extents(s, {0, 1, 2}) + "): run dem3d, or give --vertical and --streamwise");
      } else {
        f.normal = flat.size() == 1 ? flat.front() : (std::find(flat.begin(), flat.end(), 2) != flat.end() ? 2 : flat.back());
        if (o.vertical && o.vertical->axis == f.normal) f.normal = flat.front() == f.normal ? flat.back() : flat.front();
      }
    }
    axes.erase(std::find(axes.begin(), axes.end(), f.normal));
  }
  auto is_candidate = [&](int a) { return std::find(axes.begin(), axes.end(), a) != axes.end(); };
  if (o.vertical) {
    if (!is_candidate(o.vertical->axis))
      throw InputError("--vertical " + o.vertical->name() + ": the 2D base lies in the " +
                       std::string(1, axis_names[axes[0]]) + axis_names[axes[1]] + " plane");
    f.vertical = *o.vertical;
    src.vertical_reason = "--vertical";
  } else if (t.project_frame) {
    f.vertical = {1, 1};
    src.vertical_reason = "this project's frame (y up)";
  } else {
    std::vector<int> bounded;
    for (int a : axes)
      if (t.box[a].periodic_known && !t.box[a].periodic) bounded.push_back(a);
    if (bounded.size() == 1) {
      f.vertical = {bounded.front(), 1};
      src.vertical_reason = std::string("the file's only non-periodic axis");
      f.vertical.sign = flat_side_sign(t, s, bounded.front(), src.vertical_reason);
    } else {
      std::vector<int> thin, wide;
      for (int a : axes) {
        if (s.thickness[a] <= thin_limit) thin.push_back(a);
        if (s.thickness[a] > wide_limit) wide.push_back(a);
      }
      if (thin.size() != 1 || wide.size() != axes.size() - 1)
        throw InputError(t.path + ": cannot tell the vertical axis: the particles span " + extents(s, axes) +
                         " (a base is thinner than 3 d along its vertical and wider than 5 d along the others): give "
                         "--vertical x|y|z (or -x, -y, -z for a base whose normal points down the axis)");
      f.vertical = {thin.front(), 1};
      src.vertical_reason = "detected: the base is " + fmt(s.thickness[thin.front()], 3) + " d thick along " +
                            axis_names[thin.front()] + " and " + extents(s, wide);
      f.vertical.sign = flat_side_sign(t, s, thin.front(), src.vertical_reason);
    }
  }
  // A vertical that was not given must be one the base is thin along.
  if (!o.vertical && s.thickness[f.vertical.axis] > thin_limit)
    for (int a : axes)
      if (a != f.vertical.axis && s.thickness[a] <= thin_limit)
        throw InputError(t.path + ": the base is " + fmt(s.thickness[a], 3) + " d thick along " + axis_names[a] +
                         " but " + fmt(s.thickness[f.vertical.axis], 3) + " d along " + axis_names[f.vertical.axis] +
                         ", its vertical by " + src.vertical_reason + ": give --vertical " + axis_names[a] + " if " +
                         axis_names[a] + " is up (or --vertical " + axis_names[f.vertical.axis] + " to keep " +
                         axis_names[f.vertical.axis] + ")");
  if (o.streamwise) {
    if (*o.streamwise == f.vertical.axis || !is_candidate(*o.streamwise))
      throw InputError(std::string("--streamwise ") + axis_names[*o.streamwise] +
                       ": must be an axis of the base's plane other than the vertical " + f.vertical.name());
    f.streamwise = *o.streamwise;
  } else {
    f.streamwise = -1;
    for (int a : axes)
      if (a != f.vertical.axis && f.streamwise < 0) f.streamwise = a;
  }
  f.spanwise = -1;
  if (dim == 3) f.spanwise = 3 - f.vertical.axis - f.streamwise;
  src.vertical = f.vertical.name();
  src.streamwise = std::string(1, axis_names[f.streamwise]);
  if (dim == 3) src.spanwise = std::string(1, axis_names[f.spanwise]);
  return f;
}

}  // namespace

AxisChoice AxisChoice::parse(const std::string& text, const std::string& option, bool allow_sign) {
  AxisChoice c;
  std::string_view s = text;
  if (allow_sign && !s.empty() && (s.front() == '-' || s.front() == '+')) {
    c.sign = s.front() == '-' ? -1 : 1;
    s.remove_prefix(1);
  }
  if (s.size() != 1 || s[0] < 'x' || s[0] > 'z')
    throw InputError(option + ": expected " + (allow_sign ? "x, y, z, -x, -y or -z" : "x, y or z") + ", got '" +
                     text + "'");
  c.axis = s[0] - 'x';
  return c;
}

std::string AxisChoice::name() const {
  std::string s(sign < 0 ? "-" : "");
  s += axis_names[axis];
  return s;
}

namespace {

/// Where the file's frame came from: its timestep or time among its frames.
std::string frame_text(const ParticleTable& t, const BaseReadOptions& o) {
  if (t.timestep)
    return "timestep " + std::to_string(*t.timestep) + " (" + (t.n_frames > 1 ? o.frame.describe() + " of " : "") +
           std::to_string(t.n_frames) + " frame" + (t.n_frames > 1 ? "s" : "") + ")";
  if (t.time)
    return "time " + fmt(*t.time, 6) + " (" + o.frame.describe() + " of " + std::to_string(t.n_frames) + ")";
  return "";
}

/** After the selection by columns (`taken`: what it took) and the frame,
 *  the rows below --below; what was taken said in `src.selection`. */
void select_below(ParticleTable& t, const BaseReadOptions& o, const Frame& f, std::vector<std::string>& taken,
                  BaseSource& src) {
  const int v = f.vertical.axis, sv = f.vertical.sign;
  if (o.below) {
    keep_rows(t, [&](std::size_t i) { return sv * t.position[i][v] < *o.below; });
    if (t.size() == 0)
      throw InputError("--below " + fmt(*o.below, 8) + ": no particle of " + t.path + " has its centre below it (along " +
                       f.vertical.name() + ")");
    taken.push_back("centres below " + fmt(*o.below, 8) + " along " + f.vertical.name());
  }
  src.n_taken = t.size();
  std::string sel;
  for (const auto& s : taken) sel += (sel.empty() ? "" : ", ") + s;
  src.selection = sel.empty() ? "all" : sel;
}

/// Metres per file unit: the option's, else the file's own, else 1.
double unit_scale(const ParticleTable& t, const BaseReadOptions& o, BaseSource& src) {
  double scale = 1.0;
  if (o.scale) {
    scale = *o.scale;
    if (t.unit_scale && *t.unit_scale != scale)
      src.notes.push_back(o.scale_option + " replaces the file's own unit (" + fmt(*t.unit_scale) + " m)");
  } else if (t.unit_scale) {
    scale = *t.unit_scale;
  }
  src.scale = scale;
  return scale;
}

/** The lateral axes (file axes `file_axis`): each one's box length and
 *  origin, its periodicity said in `src.periodic`; a bounded axis given a
 *  box that holds the particles with a gap of d across its edge (no
 *  particle touches another's image), warned. @throws InputError for a
 *  particle more than one box length outside a periodic box. */
template <int Dim>
std::array<double, 2> lateral_box(const ParticleTable& t, const std::array<int, 2>& file_axis, const Shape& s,
                                  double scale, BaseFile<Dim>& out) {
  constexpr int nl = DimTraits<Dim>::n_lateral;
  BaseSource& src = out.source;
  std::array<double, 2> origin{0.0, 0.0};
  out.has_box = true;
  std::vector<int> lateral_sorted(file_axis.begin(), file_axis.begin() + nl);
  std::sort(lateral_sorted.begin(), lateral_sorted.end());
  for (int k = 0; k < nl; ++k) {
    const int a = file_axis[k];
    const AxisBounds& b = t.box[a];
    double L = 0.0;
    if (b.known) {
      L = b.hi - b.lo;
      origin[k] = b.lo;
    } else if (t.lateral_lengths.size() == static_cast<std::size_t>(nl)) {
      const int pos = static_cast<int>(std::find(lateral_sorted.begin(), lateral_sorted.end(), a) - lateral_sorted.begin());
      L = t.project_frame ? t.lateral_lengths[k] : t.lateral_lengths[pos];
    } else {
      out.has_box = false;
    }
    std::string periodic = b.periodic_known ? (b.periodic ? "periodic (the file says)" : "bounded (the file says)")
                                            : (b.known ? "periodic (assumed)" : (L > 0.0 ? "periodic" : "no box in the file"));
    if (b.periodic_known && !b.periodic && t.size() > 0) {
      const double lo = std::min(b.lo, s.lo[a] - 0.5 * s.d);
      const double hi = std::max(b.hi, s.hi[a] + 0.5 * s.d) + s.d;
      origin[k] = lo;
      L = hi - lo;
      out.base.bounded[k] = true;
      src.warnings.push_back(t.path + ": the box is not periodic along the file's " + std::string(1, axis_names[a]) +
                             " axis: R_a assumes a periodic base, so the voids that span its edges are left out");
    }
    out.base.box.length[k] = L * scale;
    src.periodic.push_back(std::string(1, "xz"[k]) + " (file " + axis_names[a] + "): " + periodic);
    if (b.known && !(b.periodic_known && !b.periodic))
      for (std::size_t i = 0; i < t.size(); ++i) {
        const double x = t.position[i][a];
        if (x < b.lo - L || x > b.hi + L)
          throw InputError(where(t, i) + ": the particle at " + std::string(1, axis_names[a]) + " = " + fmt(x, 8) +
                           " lies outside the periodic box [" + fmt(b.lo, 8) + ", " + fmt(b.hi, 8) +
                           "] by more than one box length");
      }
  }
  return origin;
}

/** The particles, the wall and the critical model in this project's frame
 *  (`map`). @throws InputError for a diameter no granular base has, or a
 *  wall above the particles. */
template <int Dim>
void to_particles(const ParticleTable& t, const FileFrame& map, const Shape& s, Base<Dim>& base, BaseSource& src) {
  base.origin = t.path;
  base.particles.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    BaseParticle<Dim> p;
    p.centre = map.position<Dim>(t.position[i]);
    p.diameter = t.diameter[i] * map.scale;
    // Sizes no granular base has: refused (a denormal diameter made R_a NaN).
    if (!(p.diameter >= 1e-9 && p.diameter <= 1e3)) {
      std::ostringstream msg;
      msg << t.path << (i < t.line.size() && t.line[i] > 0 ? ":" + std::to_string(t.line[i]) : std::string()) << ": particle "
          << i << ": a diameter of " << p.diameter
          << " m, outside 1e-9 to 1e3 m (the file's units? --length-unit, --scale)";
      throw InputError(msg.str());
    }
    if (!t.label.empty()) p.label = t.label[i];
    base.particles.push_back(p);
  }
  if (t.wall) {
    base.wall = map.sign * *t.wall * map.scale;
    if (!base.particles.empty() && *base.wall > base.top_height()) {
      std::ostringstream msg;
      msg << "'# wall " << *t.wall << "' lies above the top of the base (y = " << base.top_height()
          << "): the flat plane must be under the particles";
      throw InputError(t.path + ":" + std::to_string(t.wall_line) + ": " + msg.str());
    }
  }
  base.critical = t.critical;
  if (!base.particles.empty()) {
    const double d = s.d * map.scale;
    if (d < 1e-6 || d > 1.0)
      src.warnings.push_back(t.path + ": the particles' mean diameter is " + fmt(d) +
                             " m, outside 1 um to 1 m: is the file in other units? (--length-unit mm|um|cm|m or --scale X)");
  }
}

/** Columns taken as x y z r for want of a header: refused when the particles
 *  then overlap as if the size were a diameter. */
template <int Dim>
void check_assumed_columns(const ParticleTable& t, const std::array<int, 2>& file_axis, const Shape& s,
                           const BaseFile<Dim>& out) {
  const Base<Dim>& base = out.base;
  if (!t.assumed_columns || base.n_particles() < 2) return;
  const double scale = out.frame.scale;
  Base<Dim> probe = base;
  if (!out.has_box)  // no periodic images: a box wider than the particles
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      const int a = file_axis[k];
      probe.box.length[k] = (s.hi[a] - s.lo[a] + 2.0 * s.d) * scale;
      for (auto& p : probe.particles) p.centre[DimTraits<Dim>::lateral_axes[k]] -= (s.lo[a] - out.frame.origin[k] - s.d) * scale;
    }
  const OverlapReport overlap = find_overlaps(probe, s.d * scale);
  if (overlap.max_overlap > 0.3 && overlap.n_pairs * 10 >= base.n_particles())
    throw InputError(t.path + ": with the columns taken as x y z r (no header), " + std::to_string(overlap.n_pairs) +
                     " pairs of particles overlap by up to " + fmt(overlap.max_overlap, 3) +
                     " d: the size column looks like a diameter: give --columns x,y,z,d");
}

}  // namespace

template <int Dim>
BaseFile<Dim> base_from_table(ParticleTable t, const BaseReadOptions& o) {
  BaseFile<Dim> out;
  BaseSource& src = out.source;
  src.path = t.path;
  src.format = t.format;
  src.notes = t.notes;
  src.n_in_file = t.size();
  src.frame = frame_text(t, o);
  if (t.size() == 0 && !t.wall) throw InputError(t.path + ": the file holds no particle");
  // The frame is chosen on the rows the columns select (--types, ...), before --below.
  std::vector<std::string> taken;
  select_by_columns(t, o, taken);
  const Frame f = choose_frame(t, o, Dim, src);
  select_below(t, o, f, taken, src);
  const double scale = unit_scale(t, o, src);
  const std::array<int, 2> file_axis{f.streamwise, f.spanwise};
  const Shape s = shape_of(t);
  const std::array<double, 2> origin = lateral_box(t, file_axis, s, scale, out);
  FileFrame& map = out.frame;
  map.streamwise = f.streamwise;
  map.vertical = f.vertical.axis;
  map.spanwise = Dim == 3 ? f.spanwise : f.normal;
  map.sign = f.vertical.sign;
  map.origin = origin;
  map.scale = scale;
  to_particles(t, map, s, out.base, src);
  check_assumed_columns(t, file_axis, s, out);
  return out;
}

template <int Dim>
BaseFile<Dim> read_base_file(const std::string& path, const BaseReadOptions& options) {
  ParticleTable table = read_table(path, options, Dim);
  return base_from_table<Dim>(std::move(table), options);
}

ParticleFormat output_format(const std::string& path, ParticleFormat format, const std::string& option) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (format == ParticleFormat::automatic) {
    if (ends(".csv")) return ParticleFormat::csv;
    if (ends(".data")) return ParticleFormat::lammps_data;
    if (ends(".vtp")) return ParticleFormat::vtk;
    throw InputError(option + ": the file name must end in .csv, .data (LAMMPS) or .vtp (VTK), got '" + path +
                     "' (or name the format with --format)");
  }
  if (format == ParticleFormat::csv || format == ParticleFormat::lammps_data) return format;
  if (format == ParticleFormat::vtk) {
    if (!ends(".vtp")) throw InputError(option + ": a VTK base is written as XML PolyData, its name must end in .vtp");
    return format;
  }
  throw InputError(option + ": bases are written as csv, lammps-data or vtk, not " + to_string(format));
}

template BaseFile<2> read_base_file<2>(const std::string&, const BaseReadOptions&);
template BaseFile<3> read_base_file<3>(const std::string&, const BaseReadOptions&);
template BaseFile<2> base_from_table<2>(ParticleTable, const BaseReadOptions&);
template BaseFile<3> base_from_table<3>(ParticleTable, const BaseReadOptions&);

}  // namespace dem
