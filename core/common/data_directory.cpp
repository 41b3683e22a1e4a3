#include "core/common/data_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace dem {

namespace {

std::mutex& lock() {
  static std::mutex m;
  return m;
}

std::string& chosen() {
  static std::string path;
  return path;
}

/// The installed data beside the running program, or empty.
std::string installed_beside_program() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = (exe.parent_path() / DEM_DATA_RELATIVE).lexically_normal();
  return fs::is_regular_file(dir / "slip_thresholds.json", ec) ? dir.string() : std::string();
}

}  // namespace

std::string data_directory() {
  if (const char* env = std::getenv("DEM_DATA_DIR"); env != nullptr && *env != '\0') return env;
  {
    std::lock_guard<std::mutex> guard(lock());
    if (!chosen().empty()) return chosen();
  }
  static const std::string installed = installed_beside_program();
  if (!installed.empty()) return installed;
  return DEM_SOURCE_DATA_DIR;
}

void set_data_directory(const std::string& path) {
  std::lock_guard<std::mutex> guard(lock());
  chosen() = path;
}

}  // namespace dem
