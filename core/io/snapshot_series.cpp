#include "core/io/snapshot_series.hpp"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/particle_files/lammps_dump.hpp"
#include "core/io/particle_files/mercury_data.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/particle_files/vtk_particles.hpp"

namespace dem {

namespace {

std::vector<std::string> expand(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  return out;
}

/// The (file, time) pairs of a ParaView collection: its DataSet elements.
std::vector<std::pair<std::string, double>> read_pvd(const std::string& path) {
  TextFile f(path);
  const std::string_view text = f.text();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::pair<std::string, double>> out;
  std::size_t pos = 0;
  auto attribute = [](std::string_view element, std::string_view name) -> std::string {
    const std::string key = std::string(name) + "=\"";
    const auto at = element.find(key);
    if (at == std::string_view::npos) return {};
    const auto end = element.find('"', at + key.size());
    return std::string(element.substr(at + key.size(), end - at - key.size()));
  };
  while ((pos = text.find("<DataSet", pos)) != std::string_view::npos) {
    const auto end = text.find('>', pos);
    const std::string_view element = text.substr(pos, end - pos);
    const std::string file = attribute(element, "file"), step = attribute(element, "timestep");
    double t = 0.0;
    if (file.empty() || !parse_double(step, t))
      throw InputError(path + ": a DataSet without file or timestep: " + std::string(element.substr(0, 120)));
    out.emplace_back((dir / file).string(), t);
    pos = end;
  }
  if (out.empty()) throw InputError(path + ": a .pvd collection listing no DataSet");
  return out;
}

}  // namespace

std::map<long long, std::string> files_by_timestep(const std::string& pattern) {
  const std::string name = std::filesystem::path(pattern).filename().string();
  const std::size_t star = pattern.rfind('*');
  if (std::count(name.begin(), name.end(), '*') != 1 || pattern.find('*') != star)
    throw InputError("'" + pattern + "': expected one '*' in the file name, for the timestep (e.g. DIR/contacts.*.gz)");
  const std::string prefix = pattern.substr(0, star), suffix = pattern.substr(star + 1);
  std::map<long long, std::string> out;
  for (const std::string& path : expand(pattern)) {
    const std::string_view middle =
        std::string_view(path).substr(prefix.size(), path.size() - prefix.size() - suffix.size());
    long long step = 0;
    if (!parse_integer(middle, step) || step < 0)
      throw InputError(path + ": its name gives no timestep where '" + pattern + "' has its '*'");
    out[step] = path;
  }
  return out;
}

std::vector<SnapshotRef> list_snapshots(const std::string& pattern, double dt) {
  std::vector<SnapshotRef> refs;
  if (pattern.size() > 4 && pattern.ends_with(".pvd")) {
    for (const auto& [file, t] : read_pvd(pattern)) refs.push_back({file, 0, t, ParticleFormat::vtk});
  } else {
    const std::vector<std::string> files = expand(pattern);
    if (files.empty()) throw InputError("--dump '" + pattern + "': no file matches");
    for (const std::string& path : files) {
      TextFile f(path);
      if (looks_like_vtk(f.text()))
        throw InputError(path + ": VTK snapshots carry no time: give their .pvd collection (chute.pvd) to --dump");
      const ParticleFormat format = detect_particle_format(f.text().substr(0, 1 << 16));
      if (format == ParticleFormat::lammps_dump) {
        const auto frames = scan_dump_frames(f);
        for (std::size_t k = 0; k < frames.size(); ++k)
          refs.push_back({path, k, frames[k].time ? *frames[k].time : frames[k].timestep * dt, format,
                          !frames[k].time.has_value()});
      } else if (format == ParticleFormat::mercury) {
        // Frame times from the headers: read the frames one by one.
        for (std::size_t k = 0;; ++k) {
          TextFile g(path);
          FrameChoice c;
          c.kind = FrameChoice::Kind::timestep;
          c.timestep = static_cast<long long>(k);
          const ParticleTable t = read_mercury_data(g, c);
          refs.push_back({path, k, *t.time, format});
          if (k + 1 >= t.n_frames) break;
        }
      } else {
        throw InputError(path + ": not a snapshot of a run (expected a LAMMPS/LIGGGHTS dump, a MercuryDPM .data file "
                                "or a .pvd collection of VTK files)");
      }
    }
  }
  std::stable_sort(refs.begin(), refs.end(), [](const SnapshotRef& a, const SnapshotRef& b) { return a.time < b.time; });
  for (std::size_t k = 1; k < refs.size(); ++k)
    if (refs[k].time == refs[k - 1].time) {
      std::ostringstream msg;
      msg << "--dump '" << pattern << "': two snapshots at t = " << refs[k].time << " s (" << refs[k - 1].path
          << " and " << refs[k].path << "): not one run";
      throw InputError(msg.str());
    }
  return refs;
}

void for_each_snapshot(const std::vector<SnapshotRef>& refs,
                       const std::function<void(ParticleTable&, double)>& visit) {
  std::unique_ptr<TextFile> open;
  std::vector<DumpFrame> frames;
  for (const SnapshotRef& r : refs) {
    ParticleTable t;
    if (r.format == ParticleFormat::vtk) {
      t = read_vtk_particles(r.path);
    } else {
      if (!open || open->path() != r.path) {
        open = std::make_unique<TextFile>(r.path);
        if (r.format == ParticleFormat::lammps_dump) frames = scan_dump_frames(*open);
      }
      if (r.format == ParticleFormat::lammps_dump) {
        t = read_dump_frame(*open, frames[r.frame], frames.size());
      } else {
        FrameChoice c;
        c.kind = FrameChoice::Kind::timestep;
        c.timestep = static_cast<long long>(r.frame);
        open->seek(0, 0);
        t = read_mercury_data(*open, c);
      }
    }
    visit(t, r.time);
  }
}

}  // namespace dem
