/** @file
 * @brief libFuzzer target: a `chute --config` file (key = value lines, the
 *  options' types, negative unsigned values, repeated keys, the FILE:LINE
 *  of a bad line), read by the command itself with --print-config. The
 *  first byte picks the dimension. Bad input must end in InputError,
 *  IoError or Boost's option errors (reported as bad input by run<Dim>).
 */
#include <unistd.h>

#include <boost/program_options/errors.hpp>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "apps/run.hpp"
#include "core/common/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const std::string path = "/tmp/fuzz_config_" + std::to_string(::getpid()) + ".cfg";
  static std::ostringstream sink;
  std::cout.rdbuf(sink.rdbuf());  // the printed configuration is not the point
  sink.str("");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  // --print-config makes the base first (d_p may come from its d); a poured
  // base is a DEM pour of seconds. The command line wins over the file, so
  // it fixes a flat base here: every other key is the file's.
  const std::vector<std::string> args = {"--base-type", "flat", "--config", path, "--print-config"};
  try {
    if (data[0] & 1) (void)dem::apps::chute_command<2>("dem2d", args);
    else (void)dem::apps::chute_command<3>("dem3d", args);
  } catch (const dem::InputError&) {
  } catch (const dem::IoError&) {
  } catch (const boost::program_options::error&) {
  }
  return 0;
}
