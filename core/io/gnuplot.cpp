#include "core/io/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/io/atomic_file.hpp"

namespace dem {

namespace fs = std::filesystem;

std::string run_gnuplot(const std::string& dir, const std::string& script,
                        const std::function<void(std::ostream&)>& write,
                        const std::vector<std::string>& outputs) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "gnuplot not found: plots skipped (install gnuplot-nox)";
  write_atomically((fs::path(dir) / script).string(), write);
  const std::string log = script + ".log";
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + script + "' >'" + log + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) return "gnuplot failed: see " + log + "; plots skipped";
  for (const std::string& name : outputs) {
    std::error_code ec;
    fs::rename(fs::path(dir) / (name + ".tmp"), fs::path(dir) / name, ec);
    if (ec) return "gnuplot did not write " + name;
  }
  std::remove((fs::path(dir) / log).string().c_str());
  return "";
}

}  // namespace dem
