#include "core/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/common/errors.hpp"

namespace dem {

OutputLock::OutputLock(const std::string& dir) : path_((std::filesystem::path(dir) / ".lock").string()) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output folder: " + ec.message());
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path_ + ": cannot create the lock file: " + std::strerror(errno));
  char old[32] = {};
  const ssize_t n = ::pread(fd_, old, sizeof old - 1, 0);
  const std::string holder = n > 0 ? std::string(old, static_cast<std::size_t>(n)) : "";
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(dir + " is in use by another run (process " + (holder.empty() ? "?" : holder) +
                     "): one run per output folder; wait for it or use another --out");
  }
  if (!holder.empty()) warning_ = dir + ": the lock of process " + holder + ", which ended without releasing it, taken over";
  const std::string me = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw IoError(path_ + ": cannot write the lock file");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

}  // namespace dem
