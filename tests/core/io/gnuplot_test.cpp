/** @file
 * @brief run_gnuplot: each figure is drawn whatever becomes of the others
 *  of the same script; no temporary file stays; an earlier run's
 *  figure that is not drawn again is removed.
 */
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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
  std::ofstream(dir / "b.svg") << "an earlier run's figure";
  auto figure = [](const std::string& name, const std::string& plot) {
    return GnuplotFigure{name, [=](std::ostream& out) { out << "set output '" << name << ".tmp'\n" << plot << "\nset output\n"; }};
  };
  const std::string why = run_gnuplot(dir.string(), "plots.gp", [](std::ostream& out) { out << "set terminal svg\n"; },
                                      {figure("a.svg", "plot x"),
                                       figure("b.svg", "plot 'empty.dat' using 1:2"),  // no points: gnuplot stops
                                       figure("c.svg", "plot x**2")});
  EXPECT_NE(why.find("did not draw b.svg: see plots.gp.log"), std::string::npos) << why;
  EXPECT_TRUE(fs::exists(dir / "a.svg")) << "the figure before the failing one is drawn";
  EXPECT_TRUE(fs::exists(dir / "c.svg")) << "the figure after the failing one is drawn";
  EXPECT_FALSE(fs::exists(dir / "b.svg")) << "an earlier run's figure is not left beside new results";
  EXPECT_TRUE(fs::exists(dir / "plots.gp.log"));
  std::ifstream script(dir / "plots.gp");
  const std::string text((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "set terminal svg\nset output 'a.svg.tmp'\nplot x\nset output\n"
                  "set output 'b.svg.tmp'\nplot 'empty.dat' using 1:2\nset output\n"
                  "set output 'c.svg.tmp'\nplot x**2\nset output\n")
      << "the script for the user is the preamble and every figure";
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace dem
