#pragma once
/** @file
 * @brief Atomic file output: write to a temporary file beside the target,
 *  then rename it into place, so that no reader sees a partial file. A
 *  symbolic link is followed (its target replaced, the link kept); a path
 *  that is a directory, a FIFO or a device is refused (output_target).
 */
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/file_kind.hpp"

namespace dem {

/** @brief The temporary file beside `path` that write_atomically() and
 *  writers taking a file name (VTK's) write first; named by the process, so
 *  that two processes writing the same file do not share it. */
inline std::string temporary_path(const std::string& path) {
  return output_target(path) + ".tmp." + std::to_string(::getpid());
}

/** @brief Renames the finished temporary file into place (removes it on
 *  failure). @throws IoError. */
inline void commit_temporary(const std::string& path) {
  const std::string tmp = temporary_path(path);
  std::error_code ec;
  std::filesystem::rename(tmp, output_target(path), ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename the temporary file into place: " + ec.message());
  }
}

/** @brief Calls `write(stream)` on a temporary file and renames it to `path`.
 *  @throws IoError; the target is untouched on failure. */
inline void write_atomically(const std::string& path,
                             const std::function<void(std::ostream&)>& write) {
  const std::string tmp = temporary_path(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError(path + ": write failed (disk full?)");
    }
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError(path + ": closing the file failed (disk full?)");
    }
  }
  commit_temporary(path);
}

}  // namespace dem
