#include "core/io/gnuplot.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace dem {

namespace fs = std::filesystem;

std::string run_gnuplot(const std::string& dir, const std::string& script,
                        const std::function<void(std::ostream&)>& preamble,
                        const std::vector<GnuplotFigure>& figures) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    return "gnuplot not found: plots skipped (install gnuplot-nox)";
  std::ostringstream head;
  if (preamble) preamble(head);
  std::vector<std::string> bodies;
  for (const GnuplotFigure& f : figures) {
    std::ostringstream body;
    f.write(body);
    bodies.push_back(body.str());
  }
  write_atomically((fs::path(dir) / script).string(), [&](std::ostream& out) {
    out << head.str();
    for (const std::string& b : bodies) out << b;
  });
  std::error_code ec;
  // An earlier run's figures go first: a figure not drawn now is not left
  // standing beside results it does not show.
  for (const GnuplotFigure& f : figures) fs::remove(fs::path(dir) / f.output, ec);
  const std::string log = script + ".log", one = script + ".figure.tmp";
  fs::remove(fs::path(dir) / log, ec);
  std::string missing;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const fs::path tmp = fs::path(dir) / (figures[i].output + ".tmp");
    write_atomically((fs::path(dir) / one).string(), [&](std::ostream& out) { out << head.str() << bodies[i]; });
    const std::string cmd = "cd '" + dir + "' && gnuplot '" + one + "' >>'" + log + "' 2>&1";
    const bool drawn = std::system(cmd.c_str()) == 0 && fs::exists(tmp, ec);
    if (drawn) fs::rename(tmp, fs::path(dir) / figures[i].output, ec);
    else missing += (missing.empty() ? "" : ", ") + figures[i].output;
    fs::remove(tmp, ec);
  }
  fs::remove(fs::path(dir) / one, ec);
  if (!missing.empty()) return "gnuplot did not draw " + missing + ": see " + log;
  fs::remove(fs::path(dir) / log, ec);
  return "";
}

}  // namespace dem
