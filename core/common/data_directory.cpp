#include "core/common/data_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <utility>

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

/// The directory by the rule, with the rule's step that chose it.
std::pair<std::string, const char*> choose() {
  if (const char* env = std::getenv("DEM_DATA_DIR"); env != nullptr && *env != '\0') return {env, "$DEM_DATA_DIR"};
  {
    std::lock_guard<std::mutex> guard(lock());
    if (!chosen().empty()) return {chosen(), "set by the caller"};
  }
  static const std::string installed = installed_beside_program();
  if (!installed.empty()) return {installed, "installed beside the program"};
  return {DEM_SOURCE_DATA_DIR, "the source tree"};
}

}  // namespace

std::string data_directory() { return choose().first; }

std::string data_directory_reason() { return choose().second; }

void set_data_directory(const std::string& path) {
  std::lock_guard<std::mutex> guard(lock());
  chosen() = path;
}

}  // namespace dem
