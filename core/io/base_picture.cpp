#include "core/io/base_picture.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "core/io/gnuplot.hpp"
#include "core/roughness/slip_class.hpp"

namespace dem {

namespace {

/// A gnuplot string in double quotes: backslash and quote escaped, a newline as \n.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\\' || c == '"') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + "\"";
}

/// Perceptually uniform, readable in grey: viridis at five stops.
constexpr const char* palette =
    "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n";

}  // namespace

template <int Dim>
std::string write_base_png(const Base<Dim>& base, const RoughnessReport<Dim>& report, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path file(path);
  const std::string dir = file.parent_path().empty() ? "." : file.parent_path().string();
  const std::string name = file.filename().string();
  const std::string script = file.stem().string() + ".gp";
  constexpr int up = DimTraits<Dim>::vertical_axis;
  const int across = 0, depth = Dim == 3 ? 2 : up;  // the picture's axes: x and z (3D), x and y (2D)
  const int top = report.voids.empty() ? -1 : static_cast<int>(report.voids.size()) - 1;
  return run_gnuplot(dir, script, {}, {{name, [&](std::ostream& out) {
    out << std::setprecision(9);
    out << "# gnuplot script written by dem: a picture of a base; redraw with: gnuplot " << script << "\n"
        << "set encoding utf8\nset terminal pngcairo size "
        << (Dim == 3 ? "1000," + std::to_string(std::clamp(
                                   static_cast<int>(1000.0 * base.box.length[1] / base.box.length[0]) + 120, 300, 1600))
                     : std::string("1400,360"))
        << " font 'sans,11'\nset output " << quoted(name + ".tmp") << "\n";
    // Two lines: the measures, then where the base came from (shortened).
    std::ostringstream title;
    std::string origin = base.origin;
    if (origin.size() > 110) origin = origin.substr(0, 107) + "...";
    title << "R_a = " << std::setprecision(4) << report.ra << ", R_p = " << report.rp << " ("
          << to_string(report.slip_class) << ") at Φ = " << report.options.phi << ", d = " << report.d
          << " m\n" << origin;
    out << "set title " << quoted(title.str()) << " noenhanced font ',10'\nset size ratio -1\nunset key\n"
        << palette << "set cbrange [0:1]\nset cblabel 'R_{aij} (capped local roughness)'\n";
    const double lx = base.box.length[0];
    out << "set xrange [0:" << lx << "]\nset xlabel 'x (m, stream-wise)'\n";
    if constexpr (Dim == 3) {
      out << "set yrange [0:" << base.box.length[1] << "]\nset ylabel 'z (m, span-wise)'\n";
    } else {
      const double lo = base.wall_height(), hi = base.top_height();
      const double pad = std::max(0.25 * (hi - lo), report.d);
      out << "set yrange [" << lo - pad << ":" << hi + pad << "]\nset ylabel 'y (m)'\n";
      if (std::isfinite(report.d) && report.d > 0.0) out << "set ytics " << report.d << "\n";  // a tic every d
      out << "set arrow from 0, " << lo << " to " << lx << ", " << lo << " nohead lw 2 lc rgb 'black' back\n";
    }
    // The voids of the top layer, each at the image of its vertices nearest the first.
    int object = 1;
    std::ostringstream gaps;
    gaps << std::setprecision(9);
    if (top >= 0) {
      const LayerVoids<Dim>& layer = report.voids[top];
      for (std::size_t v = 0; v < layer.voids.n_voids(); ++v) {
        const auto& first = base.particles[layer.particles[layer.voids.vertices[v][0]]].centre;
        std::ostringstream corners;
        corners << std::setprecision(9);
        for (int k = 0; k < Dim; ++k) {
          auto c = base.particles[layer.particles[layer.voids.vertices[v][k]]].centre;
          c[0] = first[0] + base.box.minimum_image(c[0] - first[0], 0);
          if constexpr (Dim == 3) c[2] = first[2] + base.box.minimum_image(c[2] - first[2], 1);
          corners << (k == 0 ? "from " : " to ") << c[across] << "," << c[depth];
        }
        if constexpr (Dim == 3) {
          out << "set object " << object++ << " polygon " << corners.str() << " to " << first[across] << ","
              << first[depth] << " fc palette cb " << layer.roughness[v]
              << " fs solid 1 border lc rgb 'white' lw 0.3 behind\n";
        } else {  // a gap: x, y, dx, dy, R_aij (drawn as a clipped bar)
          auto second = base.particles[layer.particles[layer.voids.vertices[v][1]]].centre;
          second[0] = first[0] + base.box.minimum_image(second[0] - first[0], 0);
          gaps << first[0] << ' ' << first[up] << ' ' << second[0] - first[0] << ' ' << second[up] - first[up]
               << ' ' << layer.roughness[v] << '\n';
        }
      }
    }
    out << "$gaps << EOD\n" << gaps.str() << "EOD\n";
    // The particles: outlines, the top layer's black.
    out << "$top << EOD\n";
    for (std::size_t i = 0; i < base.particles.size(); ++i)
      if (i < report.particle_layer.size() && report.particle_layer[i] == top)
        out << base.particles[i].centre[across] << ' ' << base.particles[i].centre[depth] << ' '
            << base.particles[i].diameter / 2.0 << '\n';
    out << "EOD\n$lower << EOD\n";
    for (std::size_t i = 0; i < base.particles.size(); ++i)
      if (!(i < report.particle_layer.size() && report.particle_layer[i] == top))
        out << base.particles[i].centre[across] << ' ' << base.particles[i].centre[depth] << ' '
            << base.particles[i].diameter / 2.0 << '\n';
    out << "EOD\n"
        << "plot $lower using 1:2:3 with circles lc rgb 'gray60' fs transparent solid 0 border, "
           "$top using 1:2:3 with circles lc rgb 'black' fs transparent solid 0 border, "
           "$top using 1:2:(0) with points ps 0 lc palette"  // the colour bar's scale
        << (Dim == 2 ? ", $gaps using 1:2:3:4:5 with vectors nohead lw 5 lc palette\n" : "\n")
        << "set output\n";
  }}});
}

template std::string write_base_png<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
template std::string write_base_png<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);

}  // namespace dem
