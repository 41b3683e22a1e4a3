#include "core/io/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <algorithm>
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
  std::error_code ec;
  // An earlier run's figures go first: a figure not drawn now is not left
  // standing beside results it does not show.
  for (const std::string& name : outputs) fs::remove(fs::path(dir) / name, ec);
  const std::string log = script + ".log";
  const std::string cmd = "cd '" + dir + "' && gnuplot '" + script + "' >'" + log + "' 2>&1";
  const bool ran = std::system(cmd.c_str()) == 0;
  // Each figure drawn whole is kept, whatever became of the others (a
  // script that fails at one figure has closed those before it: an SVG
  // whole ends in </svg>); no .tmp stays.
  auto whole = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary | std::ios::ate);
    if (!in) return false;
    const std::streamoff size = in.tellg();
    const std::streamoff tail = std::min<std::streamoff>(size, 64);
    std::string end(static_cast<std::size_t>(tail), '\0');
    in.seekg(size - tail);
    in.read(end.data(), tail);
    return end.find("</svg>") != std::string::npos;
  };
  std::string missing;
  for (const std::string& name : outputs) {
    const fs::path tmp = fs::path(dir) / (name + ".tmp");
    const bool svg = fs::path(name).extension() == ".svg";
    if (fs::exists(tmp, ec) && (ran ? !svg || whole(tmp) : svg && whole(tmp))) fs::rename(tmp, fs::path(dir) / name, ec);
    else missing += (missing.empty() ? "" : ", ") + name;
    fs::remove(tmp, ec);
  }
  if (!ran) return "gnuplot failed: see " + log + "; not drawn: " + (missing.empty() ? std::string("none") : missing);
  if (!missing.empty()) return "gnuplot did not write " + missing;
  std::remove((fs::path(dir) / log).string().c_str());
  return "";
}

}  // namespace dem
