#pragma once
/** @file
 * @brief Atomic file output: write to a temporary file beside the target,
 *  then rename it into place, so that no reader sees a partial file.
 */
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/common/errors.hpp"

namespace dem {

/** @brief Calls `write(stream)` on a temporary file and renames it to `path`.
 *  @throws IoError; the target is untouched on failure. */
inline void write_atomically(const std::string& path,
                             const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename the temporary file into place: " + ec.message());
  }
}

}  // namespace dem
