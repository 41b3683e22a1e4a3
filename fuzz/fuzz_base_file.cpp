/** @file
 * @brief libFuzzer target: every base-file reader (this project's CSV, plain
 *  text, LAMMPS data and dump files, MercuryDPM, VTK XML and legacy through
 *  VTK's readers, format detection), then
 *  the base checks and R_a, on arbitrary bytes. The first byte picks the
 *  format and the dimension; the rest is the file. Bad input must end in
 *  InputError or IoError: a crash, a sanitizer report or a hang is a bug.
 */
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/bases/base_checks.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_file.hpp"
#include "core/roughness/roughness.hpp"

namespace {

template <int Dim>
void read_and_evaluate(const std::string& path, const dem::BaseReadOptions& o) {
  dem::BaseFile<Dim> f = dem::read_base_file<Dim>(path, o);
  if (!f.has_box || f.base.particles.empty() || f.base.particles.size() > 2000) return;
  std::vector<std::string> warnings;
  const double d = dem::check_base(f.base, true, warnings);
  (void)dem::compute_roughness(f.base, d, dem::roughness_options_for(f.base, 1.0), dem::SlipThresholds{});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const dem::ParticleFormat formats[] = {dem::ParticleFormat::automatic, dem::ParticleFormat::csv,
                                                dem::ParticleFormat::xyzr,      dem::ParticleFormat::lammps_data,
                                                dem::ParticleFormat::lammps_dump, dem::ParticleFormat::mercury,
                                                dem::ParticleFormat::vtk};
  static const std::string path = "/tmp/fuzz_base_file_" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  dem::BaseReadOptions o;
  o.format = formats[(data[0] & 0x7f) % 7];
  try {
    if (data[0] & 0x80) read_and_evaluate<2>(path, o);
    else read_and_evaluate<3>(path, o);
  } catch (const dem::InputError&) {
  } catch (const dem::IoError&) {
  }
  return 0;
}
