/** @file
 * @brief run_gnuplot: each figure drawn whole is kept when a later one of
 *  the same script fails; no temporary file stays; an earlier run's
 *  figure that is not drawn again is removed.
 */
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/gnuplot.hpp"

namespace dem {
namespace {

namespace fs = std::filesystem;

TEST(Gnuplot, AFailingFigureLeavesTheOthersAndNoTemporaryFile) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const fs::path dir = fs::path(::testing::TempDir()) / "gnuplot_figures";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "empty.dat") << "";
  std::ofstream(dir / "c.svg") << "an earlier run's figure";
  const std::string why = run_gnuplot(dir.string(), "plots.gp", [](std::ostream& out) {
    out << "set terminal svg\nset output 'a.svg.tmp'\nplot x\nset output\n"
        << "set output 'b.svg.tmp'\nplot 'empty.dat' using 1:2\nset output\n"  // no points: gnuplot stops here
        << "set output 'c.svg.tmp'\nplot x**2\nset output\n";
  }, {"a.svg", "b.svg", "c.svg"});
  EXPECT_NE(why.find("not drawn: b.svg, c.svg"), std::string::npos) << why;
  EXPECT_TRUE(fs::exists(dir / "a.svg")) << "the figure drawn before the failure is kept";
  EXPECT_FALSE(fs::exists(dir / "b.svg"));
  EXPECT_FALSE(fs::exists(dir / "c.svg")) << "an earlier run's figure is not left beside new results";
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace dem
