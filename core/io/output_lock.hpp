#pragma once
/** @file
 * @brief OutputLock: one run per output folder. A run holds an exclusive
 *  lock (flock) on `DIR/.lock`, which records its process id; a second run
 *  into the same folder is refused while the first lives. The kernel drops
 *  the lock of a process that died, so its stale file is simply taken over
 *  (with a warning naming the dead process).
 */
#include <string>

namespace dem {

class OutputLock {
 public:
  /** @brief Creates `dir` if needed and locks it.
   *  @throws InputError naming the process that holds it; IoError. */
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  /// Non-empty when a dead run's lock file was taken over.
  const std::string& warning() const { return warning_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::string warning_;
};

}  // namespace dem
