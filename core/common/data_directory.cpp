#include "core/common/data_directory.hpp"

#include <dlfcn.h>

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

/// The installed data at `relative` from the folder of `file`, or empty.
std::string installed_beside(const std::filesystem::path& file, const char* relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = (fs::absolute(file, ec).parent_path() / relative).lexically_normal();
  return fs::is_regular_file(dir / "slip_thresholds.json", ec) ? dir.string() : std::string();
}

/// The installed data beside the file that holds this code: the installed
/// shared library a program linked to (PREFIX/lib -> PREFIX/share/...), or
/// the program itself when the library is linked in statically (PREFIX/bin).
std::pair<std::string, const char*> installed() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&data_directory), &info) != 0 && info.dli_fname && *info.dli_fname) {
    const std::string beside_library = installed_beside(info.dli_fname, DEM_DATA_RELATIVE_TO_LIB);
    if (!beside_library.empty()) return {beside_library, "installed beside the library"};
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::string beside_program = installed_beside(exe, DEM_DATA_RELATIVE);
    if (!beside_program.empty()) return {beside_program, "installed beside the program"};
  }
  return {};
}

/// The directory by the rule, with the rule's step that chose it.
std::pair<std::string, const char*> choose() {
  if (const char* env = std::getenv("DEM_DATA_DIR"); env != nullptr && *env != '\0') return {env, "$DEM_DATA_DIR"};
  {
    std::lock_guard<std::mutex> guard(lock());
    if (!chosen().empty()) return {chosen(), "set by the caller"};
  }
  static const std::pair<std::string, const char*> found = installed();
  if (!found.first.empty()) return found;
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
