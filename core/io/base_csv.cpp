#include "core/io/base_csv.hpp"

#include <iomanip>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"

namespace dem {

template <int Dim>
BaseFile<Dim> read_base_csv(const std::string& path) {
  BaseReadOptions options;
  options.format = ParticleFormat::csv;
  return read_base_file<Dim>(path, options);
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
