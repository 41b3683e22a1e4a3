#pragma once
/** @file
 * @brief What kind of file a path names, so that inputs and outputs that
 *  are not regular files are refused at once: a FIFO would block a reader
 *  for ever, and the rename of an atomic write would replace a device or a
 *  FIFO by a regular file. A symbolic link is followed (its target read, or
 *  replaced atomically).
 */
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/common/errors.hpp"

namespace dem {

/** @brief "" for a regular file or a path that names nothing; else what it
 *  is ("a directory", "a FIFO", "a character device", "a block device", "a
 *  socket"), of the link's target for a symbolic link. */
inline std::string special_file_kind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

/** @brief Refuses an input that is not a regular file (before opening it:
 *  a FIFO's open() would block). @throws InputError naming it and what it is. */
inline void require_regular_input(const std::string& path) {
  const std::string kind = special_file_kind(path);
  if (!kind.empty()) throw InputError(path + ": is " + kind + ", not a regular file: give a file to read");
}

/** @brief The file an output to `path` replaces: `path` itself, or the
 *  target of the symbolic link it is (followed to the end, so that the
 *  atomic rename replaces the target and keeps the link).
 *  @throws InputError when that is not a regular file or nothing (a
 *  directory, a FIFO, a device: nothing is written). */
inline std::string output_target(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(path);
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    if (hops > 40) throw InputError(path + ": a loop of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw IoError(path + ": cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  const std::string kind = special_file_kind(p.string());
  if (!kind.empty())
    throw InputError(path + (p.string() != path ? " (a link to " + p.string() + ")" : std::string()) + ": is " +
                     kind + ", not a regular file: nothing written; give a file name to write");
  return p.string();
}

}  // namespace dem
