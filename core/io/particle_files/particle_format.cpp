#include "core/io/particle_files/particle_format.hpp"

#include <vector>

#include "core/common/errors.hpp"
#include "core/io/particle_files/mercury_data.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/particle_files/vtk_particles.hpp"

namespace dem {

namespace {

struct Named {
  ParticleFormat format;
  const char* name;
};
constexpr Named names[] = {{ParticleFormat::automatic, "auto"},      {ParticleFormat::csv, "csv"},
                           {ParticleFormat::xyzr, "xyzr"},           {ParticleFormat::lammps_data, "lammps-data"},
                           {ParticleFormat::lammps_dump, "lammps-dump"}, {ParticleFormat::vtk, "vtk"},
                           {ParticleFormat::mercury, "mercury"}};

/// The first `n` non-blank lines of `text`.
std::vector<std::string_view> first_lines(std::string_view text, std::size_t n, bool skip_comments) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (lines.size() < n && pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view l = trim(text.substr(pos, nl - pos));
    if (!l.empty() && !(skip_comments && l.front() == '#')) lines.push_back(l);
    pos = nl + 1;
  }
  return lines;
}

bool numbers_only(std::string_view line) {
  std::vector<std::string_view> f;
  split_fields(line, line.find(',') != std::string_view::npos ? ',' : ' ', f);
  double v = 0.0;
  for (const auto x : f)
    if (!parse_double(x, v)) return false;
  return !f.empty();
}

}  // namespace

std::string to_string(ParticleFormat f) {
  for (const auto& n : names)
    if (n.format == f) return n.name;
  return "?";
}

std::string particle_format_names() {
  std::string s;
  for (const auto& n : names) s += std::string(s.empty() ? "" : "|") + n.name;
  return s;
}

ParticleFormat parse_particle_format(std::string_view name, std::string_view option) {
  for (const auto& n : names)
    if (name == n.name) return n.format;
  throw InputError(std::string(option) + ": unknown format '" + std::string(name) + "' (expected " +
                   particle_format_names() + ")");
}

ParticleFormat detect_particle_format(std::string_view head) {
  if (looks_like_vtk(head)) return ParticleFormat::vtk;
  const auto lines = first_lines(head, 12, false);
  if (lines.empty()) return ParticleFormat::automatic;
  if (lines.front().rfind("ITEM: TIMESTEP", 0) == 0 || lines.front() == "ITEM: UNITS" || lines.front() == "ITEM: TIME")
    return ParticleFormat::lammps_dump;
  // A data file: a title, then header lines such as "N atoms" and "lo hi xlo xhi".
  bool atoms = false, xlo = false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string_view> w;
    split_fields(lines[i], ' ', w);
    atoms |= w.size() == 2 && w[1] == "atoms";
    xlo |= w.size() >= 4 && w[2] == "xlo" && w[3] == "xhi";
  }
  if (atoms && xlo) return ParticleFormat::lammps_data;
  if (looks_like_mercury(head)) return ParticleFormat::mercury;
  const auto data = first_lines(head, 2, true);
  if (data.empty()) return ParticleFormat::automatic;
  if (!numbers_only(data.front()) && data.front().find(',') != std::string_view::npos)
    return ParticleFormat::csv;
  if (numbers_only(data.front())) return ParticleFormat::xyzr;
  return ParticleFormat::automatic;
}

}  // namespace dem
