#include "core/io/checkpoint.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace dem {

namespace {
constexpr char magic[8] = {'D', 'E', 'M', 'C', 'K', 'P', 'T', '1'};
constexpr std::size_t header_size = 8 + 4 + 4 + 8 + 8;
}  // namespace

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void write_checkpoint(const std::string& path, int dim, const std::string& payload) {
  ByteWriter header;
  for (char c : magic) header.put(c);
  header.put<std::uint32_t>(checkpoint_version);
  header.put<std::uint32_t>(static_cast<std::uint32_t>(dim));
  header.put<std::uint64_t>(payload.size());
  header.put<std::uint64_t>(fnv1a64(payload));
  write_atomically(path, [&](std::ostream& out) {
    out.write(header.bytes().data(), static_cast<std::streamsize>(header.bytes().size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  });
}

std::string read_checkpoint(const std::string& path, int dim, std::uint32_t* version_out) {
  require_regular_input(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the checkpoint");
  std::ostringstream all;
  all << in.rdbuf();
  const std::string bytes = all.str();
  if (bytes.size() < header_size || std::memcmp(bytes.data(), magic, 8) != 0)
    throw InputError(path + ": not a checkpoint of this program (bad magic or too short)");
  ByteReader head(bytes, path);
  for (int k = 0; k < 8; ++k) head.get<char>();
  const auto version = head.get<std::uint32_t>();
  const auto file_dim = head.get<std::uint32_t>();
  const auto size = head.get<std::uint64_t>();
  const auto checksum = head.get<std::uint64_t>();
  if (version < oldest_checkpoint_version || version > checkpoint_version)
    throw InputError(path + ": checkpoint format version " + std::to_string(version) +
                     ", this program reads versions " + std::to_string(oldest_checkpoint_version) + " to " +
                     std::to_string(checkpoint_version));
  if (static_cast<int>(file_dim) != dim)
    throw InputError(path + ": a " + std::to_string(file_dim) + "D checkpoint, this program is " +
                     std::to_string(dim) + "D");
  if (bytes.size() - header_size != size)
    throw InputError(path + ": truncated or padded checkpoint: " +
                     std::to_string(bytes.size() - header_size) + " payload bytes, header says " +
                     std::to_string(size));
  std::string payload = bytes.substr(header_size);
  if (fnv1a64(payload) != checksum)
    throw InputError(path + ": corrupt checkpoint (checksum mismatch)");
  if (version_out) *version_out = version;
  return payload;
}

template <int Dim>
void save_simulation(ByteWriter& out, const Simulation<Dim>& sim) {
  const Particles<Dim>& p = sim.particles();
  out.put<double>(sim.time());
  out.put<std::int64_t>(sim.n_steps());
  out.put(sim.gravity());
  out.put_vector(p.x);
  out.put_vector(p.v);
  out.put_vector(p.f);
  out.put_vector(p.w);
  out.put_vector(p.torque);
  out.put_vector(p.radius);
  out.put_vector(p.inv_mass);
  out.put_vector(p.inv_inertia);
  out.put_vector(p.species);
  out.put_vector(p.fixed);
  out.put_vector(p.id);
  const ContactHistory<Dim> h = sim.contact_history();
  out.put<std::uint64_t>(h.pairs.size());
  for (const auto& s : h.pairs) {
    out.put<std::uint64_t>(s.id_i);
    out.put<std::uint64_t>(s.id_j);
    out.put(s.xi);
  }
  out.put<std::uint64_t>(h.walls.size());
  for (const auto& w : h.walls) out.put_vector(w);
  out.put_vector(h.list.x_build);  // format 7
  out.put(h.list.drift_centre);
  out.put<std::int64_t>(h.list.n_builds);
}

template <int Dim>
void load_simulation(ByteReader& in, Simulation<Dim>& sim, std::uint32_t version) {
  using Vec = typename DimTraits<Dim>::Vec;
  const double time = in.get<double>();
  const long steps = static_cast<long>(in.get<std::int64_t>());
  Vec g;
  in.get_into(g);
  Particles<Dim> s;
  in.get_vector(s.x);
  in.get_vector(s.v);
  in.get_vector(s.f);
  in.get_vector(s.w);
  in.get_vector(s.torque);
  in.get_vector(s.radius);
  in.get_vector(s.inv_mass);
  in.get_vector(s.inv_inertia);
  in.get_vector(s.species);
  in.get_vector(s.fixed);
  in.get_vector(s.id);
  const std::size_t n = s.x.size();
  for (auto size : {s.v.size(), s.f.size(), s.w.size(), s.torque.size(), s.radius.size(),
                    s.inv_mass.size(), s.inv_inertia.size(), s.species.size(), s.fixed.size(),
                    s.id.size()})
    if (size != n) throw InputError("checkpoint: particle arrays of different lengths");
  for (std::size_t k = 0; k < n; ++k) {
    const bool finite = s.x[k].allFinite() && s.v[k].allFinite() && std::isfinite(DimTraits<Dim>::squared_norm(s.w[k])) &&
                        std::isfinite(s.radius[k]) && s.radius[k] > 0.0 && std::isfinite(s.inv_mass[k]) &&
                        s.inv_mass[k] >= 0.0 && std::isfinite(s.inv_inertia[k]) && s.inv_inertia[k] >= 0.0;
    if (!finite) throw InputError("checkpoint: particle " + std::to_string(k) + " has a non-finite or impossible state (corrupt)");
  }
  if (!std::isfinite(time) || time < 0.0 || steps < 0 || !g.allFinite())
    throw InputError("checkpoint: impossible clock or gravity (corrupt)");
  Particles<Dim>& p = sim.particles();
  if (p.size() > n) throw InputError("checkpoint: fewer particles than the base");
  // The saved run may have sorted its particles: they are matched by id (the
  // insertion index), and the saved order is taken over.
  std::vector<std::size_t> where(n, n);
  for (std::size_t k = 0; k < n; ++k) {
    if (s.id[k] >= n || where[s.id[k]] != n)
      throw InputError("checkpoint: particle ids are not a permutation of 0.." + std::to_string(n - 1));
    where[s.id[k]] = k;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t k = where[i];
    if (p.radius[i] != s.radius[k] || p.fixed[i] != s.fixed[k] || p.species[i] != s.species[k])
      throw InputError("checkpoint: particle " + std::to_string(i) +
                       " does not match the base it was saved with");
  }
  for (std::size_t i = p.size(); i < n; ++i) {
    const std::size_t k = where[i];
    sim.add_particle(s.x[k], s.v[k], 2.0 * s.radius[k], s.species[k], s.fixed[k] != 0);
  }
  p.x = s.x, p.v = s.v, p.f = s.f, p.w = s.w, p.torque = s.torque, p.radius = s.radius;
  p.inv_mass = s.inv_mass, p.inv_inertia = s.inv_inertia, p.species = s.species;
  p.fixed = s.fixed, p.id = s.id;
  ContactHistory<Dim> h;
  const auto n_pairs = in.get_count(16);
  if (n_pairs > n * 64) throw InputError("checkpoint: implausible number of contacts");
  h.pairs.resize(n_pairs);
  for (auto& ps : h.pairs) {
    ps.id_i = in.get<std::uint64_t>();
    ps.id_j = in.get<std::uint64_t>();
    in.get_into(ps.xi);
  }
  const auto n_walls = in.get_count(8);
  if (n_walls > 64) throw InputError("checkpoint: implausible number of walls");
  h.walls.resize(n_walls);
  for (auto& w : h.walls) in.get_vector(w);
  if (version >= 7) {  // the neighbour list's state
    in.get_vector(h.list.x_build);
    in.get_into(h.list.drift_centre);
    h.list.n_builds = static_cast<long>(in.get<std::int64_t>());
    if (!h.list.x_build.empty() && h.list.x_build.size() != n)
      throw InputError("checkpoint: the neighbour list's positions are not of the particles (corrupt)");
    for (const auto& x : h.list.x_build)
      if (!x.allFinite()) throw InputError("checkpoint: a non-finite neighbour-list position (corrupt)");
    if (!h.list.drift_centre.allFinite() || h.list.n_builds < 0)
      throw InputError("checkpoint: impossible neighbour-list state (corrupt)");
  }
  sim.set_gravity(g);
  sim.restore(time, steps, h);
}

template void save_simulation<2>(ByteWriter&, const Simulation<2>&);
template void save_simulation<3>(ByteWriter&, const Simulation<3>&);
template void load_simulation<2>(ByteReader&, Simulation<2>&, std::uint32_t);
template void load_simulation<3>(ByteReader&, Simulation<3>&, std::uint32_t);

}  // namespace dem
