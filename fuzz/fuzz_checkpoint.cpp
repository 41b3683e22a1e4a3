/** @file
 * @brief libFuzzer target: a chute checkpoint (the payload that
 *  ChuteExperiment::load reads, after read_checkpoint's header and checksum)
 *  from arbitrary bytes. Bad input must end in InputError.
 */
#include <cstdint>
#include <string>

#include "core/chute/chute_experiment.hpp"
#include "core/common/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1) (void)dem::ChuteExperiment<2>::load(bytes);
    else (void)dem::ChuteExperiment<3>::load(bytes);
  } catch (const dem::InputError&) {
  } catch (const dem::IoError&) {
  }
  return 0;
}
