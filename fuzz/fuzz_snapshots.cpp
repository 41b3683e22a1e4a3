/** @file
 * @brief libFuzzer target: what `analyze --dump` reads, a series of
 *  snapshots: a dump of one or many frames (LAMMPS or LIGGGHTS, `ITEM:
 *  TIME`, box flags, gzip), MercuryDPM frames, or a ParaView `.pvd`
 *  collection (its XML from the bytes; the two VTK files it may name exist,
 *  made at the start). Every frame is read as analyze reads it. The first
 *  byte picks the kind. Bad input must end in InputError or IoError.
 */
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/snapshot_series.hpp"

namespace {

const std::string& work_dir() {
  static const std::string dir = [] {
    const std::string d = "/tmp/fuzz_snapshots_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    for (const char* name : {"a.vtp", "b.vtp"}) {
      std::ofstream out(d + "/" + name);
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "<PolyData><Piece NumberOfPoints=\"2\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
             "NumberOfPolys=\"0\"><PointData><DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">0.0025 "
             "0.0025</DataArray></PointData><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">0 0 0 0.005 0 0</DataArray></Points></Piece></PolyData>\n</VTKFile>\n";
    }
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* names[] = {"dump.fuzz", "dump.fuzz.gz", "frames.data", "run.pvd"};
  const std::string path = work_dir() + "/" + names[data[0] % 4];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    const auto refs = dem::list_snapshots(path, 1e-5);
    std::size_t n = 0;
    dem::for_each_snapshot(refs, [&](dem::ParticleTable& t, double) { n += t.size(); });
  } catch (const dem::InputError&) {
  } catch (const dem::IoError&) {
  }
  std::remove(path.c_str());
  return 0;
}
