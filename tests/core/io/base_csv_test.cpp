/** @file
 * @brief Base files (core/io/base_csv): reading good files, every error with
 *  its file and line, the write/read round trip; and the base checks
 *  (core/bases/base_checks): wrapping, overlaps, polydispersity, box size.
 */
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/base_csv.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;

namespace {


/** The message of the InputError thrown by `read_base_csv<Dim>(path)`; fails
 *  the test (and returns "") when it throws nothing or something else. */
template <int Dim>
std::string input_error_of(const std::string& path) {
  try {
    (void)dem::read_base_csv<Dim>(path);
  } catch (const dem::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": expected dem::InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": expected dem::InputError, nothing was thrown";
  return "";
}

/** Checks that reading the 3D file `text` fails with an InputError whose
 *  message names "path:line:" and contains `word`. */
template <int Dim>
void expect_file_error(const TempDir& dir, const std::string& name, const std::string& text,
                       int line, const std::string& word) {
  SCOPED_TRACE(name);
  const std::string path = dir.write(name, text);
  const std::string msg = input_error_of<Dim>(path);
  EXPECT_NE(msg.find(path + ":" + std::to_string(line) + ":"), std::string::npos)
      << "message does not name " << path << ":" << line << ": " << msg;
  EXPECT_NE(msg.find(word), std::string::npos) << "message does not mention '" << word
                                               << "': " << msg;
}

bool contains(const std::vector<std::string>& warnings, const std::string& word) {
  for (const auto& w : warnings)
    if (w.find(word) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& warnings) {
  std::string out;
  for (const auto& w : warnings) out += "[" + w + "] ";
  return out;
}

/** |a - b| <= rel * max(|a|, |b|), with an absolute floor for zeros. */
::testing::AssertionResult near_relative(double a, double b, double rel) {
  const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
  if (std::abs(a - b) <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b << " (relative difference "
                                       << std::abs(a - b) / scale << " > " << rel << ")";
}

template <int Dim>
void expect_same_base(const dem::Base<Dim>& written, const dem::Base<Dim>& read) {
  ASSERT_EQ(read.n_particles(), written.n_particles());
  for (int k = 0; k < Dim - 1; ++k)
    EXPECT_TRUE(near_relative(read.box.length[k], written.box.length[k], 1e-15)) << "box " << k;
  EXPECT_EQ(read.has_labels(), written.has_labels());
  for (std::size_t i = 0; i < written.n_particles(); ++i) {
    const auto& w = written.particles[i];
    const auto& r = read.particles[i];
    for (int a = 0; a < Dim; ++a)
      EXPECT_TRUE(near_relative(r.centre[a], w.centre[a], 1e-15)) << "particle " << i << " axis " << a;
    EXPECT_TRUE(near_relative(r.diameter, w.diameter, 1e-15)) << "particle " << i;
    EXPECT_EQ(r.label, w.label) << "particle " << i;
  }
}

bool any_tmp_file(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

}  // namespace

// --- Reading good files -------------------------------------------------------

TEST(BaseCsvRead, Good3DFileGivesValuesAndBox) {
  const TempDir dir;
  const std::string path = dir.write("good.csv",
                                     "# a 3D base\n"
                                     "# box 0.15 0.05\n"
                                     "x,y,z,d\n"
                                     "0.001,0.0025,0.002,0.005\n"
                                     "0.006,0.0025,0.012,0.005\n"
                                     "1e-2,2.5e-3,+0.03,5e-3\n");
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  EXPECT_TRUE(f.has_box);
  EXPECT_DOUBLE_EQ(f.base.box.length[0], 0.15);
  EXPECT_DOUBLE_EQ(f.base.box.length[1], 0.05);
  ASSERT_EQ(f.base.n_particles(), 3u);
  EXPECT_FALSE(f.base.has_labels());
  const double expected[3][4] = {{0.001, 0.0025, 0.002, 0.005},
                                 {0.006, 0.0025, 0.012, 0.005},
                                 {0.01, 0.0025, 0.03, 0.005}};
  for (int i = 0; i < 3; ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(f.base.particles[i].centre[a], expected[i][a]);
    EXPECT_DOUBLE_EQ(f.base.particles[i].diameter, expected[i][3]);
    EXPECT_EQ(f.base.particles[i].label, dem::BaseParticle<3>::no_label);
  }
}

TEST(BaseCsvRead, FileWithoutBoxLineHasNoBox) {
  const TempDir dir;
  const std::string path = dir.write("nobox.csv", "x,y,z,d\n0.001,0.0025,0.002,0.005\n");
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  EXPECT_FALSE(f.has_box);
  EXPECT_EQ(f.base.n_particles(), 1u);
}

TEST(BaseCsvRead, ColumnsInAnyOrder) {
  const TempDir dir;
  const std::string path = dir.write("order.csv",
                                     "# box 0.15 0.05\n"
                                     "d,z,y,x\n"
                                     "0.005,0.03,0.0025,0.01\n"
                                     "0.005,0.04,0.0035,0.02\n");
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  ASSERT_EQ(f.base.n_particles(), 2u);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[0], 0.01);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[1], 0.0025);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[2], 0.03);
  EXPECT_DOUBLE_EQ(f.base.particles[0].diameter, 0.005);
  EXPECT_DOUBLE_EQ(f.base.particles[1].centre[0], 0.02);
  EXPECT_DOUBLE_EQ(f.base.particles[1].centre[1], 0.0035);
  EXPECT_DOUBLE_EQ(f.base.particles[1].centre[2], 0.04);
}

TEST(BaseCsvRead, Columns2DInAnyOrder) {
  const TempDir dir;
  const std::string path = dir.write("order2d.csv",
                                     "# box 0.15\n"
                                     "y,d,x\n"
                                     "0.0025,0.005,0.01\n");
  const dem::BaseFile<2> f = dem::read_base_csv<2>(path);
  EXPECT_TRUE(f.has_box);
  EXPECT_DOUBLE_EQ(f.base.box.length[0], 0.15);
  ASSERT_EQ(f.base.n_particles(), 1u);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[0], 0.01);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[1], 0.0025);
  EXPECT_DOUBLE_EQ(f.base.particles[0].diameter, 0.005);
}

TEST(BaseCsvRead, LayerColumnSetsLabels) {
  const TempDir dir;
  const std::string path = dir.write("labels.csv",
                                     "# box 0.15 0.05\n"
                                     "x,layer,y,z,d\n"
                                     "0.001,0,0.0025,0.002,0.005\n"
                                     "0.006,1,0.0065,0.012,0.005\n"
                                     "0.011,2,0.0105,0.022,0.005\n");
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  ASSERT_EQ(f.base.n_particles(), 3u);
  EXPECT_TRUE(f.base.has_labels());
  EXPECT_EQ(f.base.particles[0].label, 0);
  EXPECT_EQ(f.base.particles[1].label, 1);
  EXPECT_EQ(f.base.particles[2].label, 2);
  EXPECT_DOUBLE_EQ(f.base.particles[1].centre[1], 0.0065);
  EXPECT_DOUBLE_EQ(f.base.particles[2].centre[2], 0.022);
}

TEST(BaseCsvRead, CommentsAndBlankLinesAreSkipped) {
  const TempDir dir;
  const std::string path = dir.write("comments.csv",
                                     "\n"
                                     "# written by hand\n"
                                     "   \n"
                                     "# boxes: a comment whose first word is not box\n"
                                     "# box 0.15 0.05\n"
                                     "\n"
                                     "x, y, z, d\r\n"
                                     "# a comment between rows\n"
                                     "0.001, 0.0025, 0.002, 0.005\r\n"
                                     "\n"
                                     "\t\n"
                                     "  # indented comment\n"
                                     "0.006,0.0025,0.012,0.005\n"
                                     "\n");
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  EXPECT_TRUE(f.has_box);
  EXPECT_DOUBLE_EQ(f.base.box.length[0], 0.15);
  ASSERT_EQ(f.base.n_particles(), 2u);
  EXPECT_DOUBLE_EQ(f.base.particles[0].centre[2], 0.002);
  EXPECT_DOUBLE_EQ(f.base.particles[1].centre[0], 0.006);
}

// --- Errors: InputError naming "path:line:" and the problem -------------------

TEST(BaseCsvErrors, MissingColumn) {
  const TempDir dir;
  expect_file_error<3>(dir, "missing.csv", "# box 0.15 0.05\nx,y,d\n0.001,0.0025,0.005\n", 2,
                       "missing column 'z'");
  expect_file_error<2>(dir, "missing2d.csv", "x,d\n0.001,0.005\n", 1, "missing column 'y'");
}

TEST(BaseCsvErrors, UnknownColumn) {
  const TempDir dir;
  expect_file_error<3>(dir, "extra.csv",
                       "# box 0.15 0.05\nx,y,z,d,w\n0.001,0.0025,0.002,0.005,1\n", 2,
                       "column 'w'");
  expect_file_error<3>(dir, "extra_word.csv",
                       "# box 0.15 0.05\nx,y,z,d,w\n0.001,0.0025,0.002,0.005,1\n", 2,
                       "unexpected");
  // z is not a column of a 2D base.
  expect_file_error<2>(dir, "z_in_2d.csv", "x,y,z,d\n0.001,0.0025,0.002,0.005\n", 1,
                       "column 'z'");
}

TEST(BaseCsvErrors, DuplicateColumn) {
  const TempDir dir;
  expect_file_error<3>(dir, "dup.csv", "# box 0.15 0.05\nx,y,z,x,d\n1,2,3,4,5\n", 2, "twice");
  expect_file_error<3>(dir, "dup_layer.csv",
                       "# box 0.15 0.05\nx,y,z,d,layer,layer\n1,2,3,4,0,0\n", 2, "twice");
}

TEST(BaseCsvErrors, RowWithTooManyFields) {
  const TempDir dir;
  expect_file_error<3>(dir, "many.csv",
                       "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,0.002,0.005\n"
                       "0.006,0.0025,0.012,0.005,0.1\n",
                       4, "fields");
}

TEST(BaseCsvErrors, RowWithTooFewFields) {
  const TempDir dir;
  expect_file_error<3>(dir, "few.csv",
                       "# box 0.15 0.05\nx,y,z,d\n\n0.001,0.0025,0.002,0.005\n0.006,0.0025,0.012\n",
                       5, "fields");
}

TEST(BaseCsvErrors, NonNumber) {
  const TempDir dir;
  expect_file_error<3>(dir, "abc.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,abc,0.002,0.005\n", 3,
                       "not a number");
  expect_file_error<3>(dir, "abc_col.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,abc,0.002,0.005\n",
                       3, "'y'");
  expect_file_error<3>(dir, "empty_field.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,,0.002,0.005\n",
                       3, "not a number");
  expect_file_error<3>(dir, "trailing.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025x,0.002,0.005\n",
                       3, "not a number");
  expect_file_error<2>(dir, "abc2d.csv", "# box 0.15\nx,y,d\n0.001,0.0025,abc\n", 3,
                       "not a number");
}

TEST(BaseCsvErrors, NanAndInfinity) {
  const TempDir dir;
  expect_file_error<3>(dir, "nan.csv", "# box 0.15 0.05\nx,y,z,d\nnan,0.0025,0.002,0.005\n", 3,
                       "not finite");
  expect_file_error<3>(dir, "NaN_upper.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,NaN,0.002,0.005\n",
                       3, "not finite");
  expect_file_error<3>(dir, "inf.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,inf,0.005\n", 3,
                       "not finite");
  expect_file_error<3>(dir, "neg_inf.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,-inf,0.005\n",
                       3, "not finite");
  expect_file_error<3>(dir, "inf_d.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,0.002,inf\n", 3,
                       "not finite");
}

TEST(BaseCsvErrors, NonPositiveDiameter) {
  const TempDir dir;
  expect_file_error<3>(dir, "zero_d.csv", "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,0.002,0\n", 3,
                       "positive");
  expect_file_error<3>(dir, "neg_d.csv",
                       "# box 0.15 0.05\nx,y,z,d\n0.001,0.0025,0.002,0.005\n"
                       "0.006,0.0025,0.012,-0.005\n",
                       4, "positive");
  expect_file_error<2>(dir, "neg_d2d.csv", "# box 0.15\nx,y,d\n0.001,0.0025,-0.005\n", 3,
                       "positive");
}

TEST(BaseCsvErrors, NonIntegerLayerLabel) {
  const TempDir dir;
  expect_file_error<3>(dir, "layer15.csv",
                       "# box 0.15 0.05\nx,y,z,d,layer\n0.001,0.0025,0.002,0.005,1.5\n", 3,
                       "integer");
  expect_file_error<3>(dir, "layer_neg.csv",
                       "# box 0.15 0.05\nx,y,z,d,layer\n0.001,0.0025,0.002,0.005,-1\n", 3,
                       "integer");
  expect_file_error<3>(dir, "layer_word.csv",
                       "# box 0.15 0.05\nx,y,z,d,layer\n0.001,0.0025,0.002,0.005,top\n", 3,
                       "integer");
}

TEST(BaseCsvErrors, BadBoxLine) {
  const TempDir dir;
  expect_file_error<3>(dir, "box_one.csv", "# box 0.15\nx,y,z,d\n0.001,0.0025,0.002,0.005\n", 1,
                       "box");
  expect_file_error<3>(dir, "box_three.csv",
                       "# comment\n# box 0.15 0.05 0.2\nx,y,z,d\n0.001,0.0025,0.002,0.005\n", 2,
                       "two lengths");
  expect_file_error<2>(dir, "box_two_2d.csv", "# box 0.15 0.05\nx,y,d\n0.001,0.0025,0.005\n", 1,
                       "one length");
  expect_file_error<3>(dir, "box_negative.csv",
                       "# box 0.15 -0.05\nx,y,z,d\n0.001,0.0025,0.002,0.005\n", 1, "positive");
  expect_file_error<3>(dir, "box_zero.csv", "x,y,z,d\n# box 0 0.05\n0.001,0.0025,0.002,0.005\n",
                       2, "positive");
  expect_file_error<3>(dir, "box_word.csv", "# box 0.15 wide\nx,y,z,d\n0.001,0.0025,0.002,0.005\n",
                       1, "not a number");
  expect_file_error<3>(dir, "box_nan.csv", "# box nan 0.05\nx,y,z,d\n0.001,0.0025,0.002,0.005\n",
                       1, "not finite");
}

TEST(BaseCsvErrors, BadCriticalLine) {
  const TempDir dir;
  const std::string rows = "x,y,d\n0.001,0.0025,0.005\n";
  expect_file_error<2>(dir, "crit_model.csv", "# box 0.15\n# critical wavy 0.5\n" + rows, 2, "wavy");
  expect_file_error<2>(dir, "crit_none.csv", "# critical staggered\n" + rows, 1, "delta");
  expect_file_error<2>(dir, "crit_neg.csv", "# critical arcs -0.5\n" + rows, 1, "positive");
  expect_file_error<2>(dir, "crit_word.csv", "# critical arcs high\n" + rows, 1, "not a number");
}

TEST(BaseCsvErrors, HeaderOnlyHasNoParticles) {
  const TempDir dir;
  const std::string path = dir.write("header_only.csv", "# box 0.15 0.05\nx,y,z,d\n\n# nothing\n");
  const std::string msg = input_error_of<3>(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("no particles"), std::string::npos) << msg;
}

TEST(BaseCsvErrors, EmptyFileHasNoHeader) {
  const TempDir dir;
  const std::string path = dir.write("empty.csv", "# box 0.15 0.05\n");
  const std::string msg = input_error_of<3>(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("header"), std::string::npos) << msg;
}

TEST(BaseCsvErrors, MissingFileIsIoError) {
  const TempDir dir;
  const std::string path = (dir.path() / "does_not_exist.csv").string();
  EXPECT_THROW((void)dem::read_base_csv<3>(path), dem::IoError);
  EXPECT_THROW((void)dem::read_base_csv<2>(path), dem::IoError);
  try {
    (void)dem::read_base_csv<3>(path);
  } catch (const dem::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// --- Round trip ------------------------------------------------------------

TEST(BaseCsvRoundTrip, Example3D) {
  const TempDir dir;
  const dem::Base<3> base = dem::example_base<3>();
  const std::string path = (dir.path() / "example3d.csv").string();
  dem::write_base_csv(base, path);
  EXPECT_FALSE(any_tmp_file(dir.path()));
  EXPECT_FALSE(fs::exists(dem::temporary_path(path)));
  const dem::BaseFile<3> f = dem::read_base_csv<3>(path);
  EXPECT_TRUE(f.has_box);
  expect_same_base(base, f.base);
}

TEST(BaseCsvRoundTrip, Example2D) {
  const TempDir dir;
  const dem::Base<2> base = dem::example_base<2>();
  const std::string path = (dir.path() / "example2d.csv").string();
  dem::write_base_csv(base, path);
  EXPECT_FALSE(any_tmp_file(dir.path()));
  const dem::BaseFile<2> f = dem::read_base_csv<2>(path);
  EXPECT_TRUE(f.has_box);
  expect_same_base(base, f.base);
}

TEST(BaseCsvRoundTrip, LabelledStaggeredRows2D) {
  const TempDir dir;
  const dem::Base<2> base = dem::staggered_rows(0.005, 1.2, 10);
  ASSERT_TRUE(base.has_labels());
  const std::string path = (dir.path() / "staggered.csv").string();
  dem::write_base_csv(base, path);
  EXPECT_FALSE(any_tmp_file(dir.path()));
  const dem::BaseFile<2> f = dem::read_base_csv<2>(path);
  EXPECT_TRUE(f.has_box);
  EXPECT_TRUE(f.base.has_labels());
  expect_same_base(base, f.base);
  int n0 = 0, n1 = 0;
  for (const auto& p : f.base.particles) (p.label == 0 ? n0 : n1) += 1;
  EXPECT_EQ(n0, 10);
  EXPECT_EQ(n1, 10);
}

TEST(BaseCsvRoundTrip, CriticalModelAndWall2D) {
  const TempDir dir;
  dem::Base<2> base = dem::staggered_rows(0.005, 1.2, 10);
  base.wall = -0.006;
  base.critical = dem::CriticalModel{dem::CriticalModel::Kind::staggered, 1.2};
  const std::string path = (dir.path() / "staggered_critical.csv").string();
  dem::write_base_csv(base, path);
  const dem::BaseFile<2> f = dem::read_base_csv<2>(path);
  ASSERT_TRUE(f.base.critical.has_value());
  EXPECT_EQ(f.base.critical->kind, dem::CriticalModel::Kind::staggered);
  EXPECT_EQ(f.base.critical->delta, 1.2);
  ASSERT_TRUE(f.base.wall.has_value());
  EXPECT_EQ(*f.base.wall, -0.006);
  // A base without a model reads back without one (the standard L_cr).
  const std::string plain = (dir.path() / "plain.csv").string();
  dem::write_base_csv(dem::staggered_rows(0.005, 1.2, 10), plain);
  EXPECT_FALSE(dem::read_base_csv<2>(plain).base.critical.has_value());
}

TEST(BaseCsvRoundTrip, OverwritesAnExistingFile) {
  const TempDir dir;
  const std::string path = dir.write("old.csv", "this is not a base file\n");
  const dem::Base<3> base = dem::example_base<3>();
  dem::write_base_csv(base, path);
  EXPECT_FALSE(any_tmp_file(dir.path()));
  expect_same_base(base, dem::read_base_csv<3>(path).base);
}

TEST(BaseCsvRoundTrip, UnwritableDirectoryIsIoError) {
  const TempDir dir;
  const std::string path = (dir.path() / "no_such_dir" / "base.csv").string();
  EXPECT_THROW(dem::write_base_csv(dem::example_base<2>(), path), dem::IoError);
}

// --- Base checks --------------------------------------------------------------

namespace {

dem::Base<3> two_spheres(double x0, double x1, double z, double d, double L, double W) {
  dem::Base<3> base;
  base.origin = "two spheres";
  base.box.length = {L, W};
  for (double x : {x0, x1}) {
    dem::BaseParticle<3> p;
    p.centre = {x, d / 2.0, z};
    p.diameter = d;
    base.particles.push_back(p);
  }
  return base;
}

}  // namespace

TEST(BaseCheck, CleanBaseGivesDiameterAndNoWarning) {
  dem::Base<3> base = dem::hexagonal_layer(0.005, 0.005, 4, 4, dem::HexOrientation::streamwise,
                                           {0.0, 0.0}, 0.0025);
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(dem::check_base(base, false, warnings), 0.005);
  EXPECT_TRUE(warnings.empty()) << joined(warnings);
}

TEST(BaseCheck, ParticleOutsideTheBoxIsWrapped) {
  const double d = 0.005, L = 0.05, W = 0.04;
  dem::Base<3> base = two_spheres(0.01, L + 0.02, 0.01, d, L, W);
  base.particles[0].centre[2] = -0.01;  // outside along z too
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(dem::check_base(base, false, warnings), d);
  EXPECT_TRUE(contains(warnings, "wrapped")) << joined(warnings);
  EXPECT_FALSE(contains(warnings, "overlapping")) << joined(warnings);
  EXPECT_NEAR(base.particles[1].centre[0], 0.02, 1e-15);
  EXPECT_NEAR(base.particles[0].centre[2], W - 0.01, 1e-15);
  for (const auto& p : base.particles) {
    EXPECT_GE(p.centre[0], 0.0);
    EXPECT_LT(p.centre[0], L);
    EXPECT_GE(p.centre[2], 0.0);
    EXPECT_LT(p.centre[2], W);
  }
}

TEST(BaseCheck, DiscOutsideTheBoxIsWrapped2D) {
  dem::Base<2> base = dem::disc_line(0.005, 0.01, 5, 0.0, 0.0025);
  base.particles[2].centre[0] -= base.box.length[0];
  std::vector<std::string> warnings;
  dem::check_base(base, false, warnings);
  EXPECT_TRUE(contains(warnings, "wrapped")) << joined(warnings);
  EXPECT_NEAR(base.particles[2].centre[0], 0.02, 1e-15);
}

TEST(BaseCheck, OverlappingParticlesWarn) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.010, 0.013, 0.01, d, 0.05, 0.04);
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(dem::check_base(base, false, warnings), d);
  EXPECT_TRUE(contains(warnings, "overlapping")) << joined(warnings);
  EXPECT_FALSE(contains(warnings, "wrapped")) << joined(warnings);
}

TEST(BaseCheck, PolydisperseBaseIsRefused) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.01, 0.02, 0.01, d, 0.05, 0.04);
  base.particles[1].diameter = 0.006;
  std::vector<std::string> warnings;
  try {
    dem::check_base(base, false, warnings);
    ADD_FAILURE() << "a polydisperse base was accepted without allow_mean";
  } catch (const dem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("polydisperse"), std::string::npos) << e.what();
  }
}

TEST(BaseCheck, PolydisperseBaseWithMeanWarns) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.01, 0.02, 0.01, d, 0.05, 0.04);
  base.particles[1].diameter = 0.006;
  std::vector<std::string> warnings;
  EXPECT_DOUBLE_EQ(dem::check_base(base, true, warnings), 0.0055);
  EXPECT_TRUE(contains(warnings, "mean")) << joined(warnings);
}

TEST(BaseCheck, TinyDiameterSpreadIsNotPolydisperse) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.01, 0.02, 0.01, d, 0.05, 0.04);
  base.particles[1].diameter = d * (1.0 + 1e-9);
  std::vector<std::string> warnings;
  EXPECT_NEAR(dem::check_base(base, false, warnings), d, 1e-8 * d);
  EXPECT_TRUE(warnings.empty()) << joined(warnings);
}

TEST(BaseCheck, BoxSmallerThanAParticleThrows) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.001, 0.002, 0.001, d, 0.004, 0.04);
  std::vector<std::string> warnings;
  EXPECT_THROW(dem::check_base(base, false, warnings), dem::InputError);
  dem::Base<3> narrow = two_spheres(0.01, 0.03, 0.001, d, 0.05, 0.003);
  EXPECT_THROW(dem::check_base(narrow, false, warnings), dem::InputError);
  dem::Base<2> line = dem::disc_line(d, d, 1, 0.0, d / 2.0);
  line.box.length[0] = 0.004;
  std::vector<std::string> w2;
  EXPECT_THROW(dem::check_base(line, false, w2), dem::InputError);
}

TEST(BaseCheck, EmptyBaseThrows) {
  dem::Base<3> base;
  base.box.length = {0.05, 0.05};
  std::vector<std::string> warnings;
  EXPECT_THROW(dem::check_base(base, false, warnings), dem::InputError);
}

TEST(BaseOverlap, FoundAcrossThePeriodicBoundary) {
  const double d = 0.005, L = 0.05;
  const dem::Base<3> base = two_spheres(0.001, L - 0.001, 0.02, d, L, 0.04);
  const dem::OverlapReport o = dem::find_overlaps(base, d);
  EXPECT_EQ(o.n_pairs, 1u);
  EXPECT_NEAR(o.max_overlap, (d - 0.002) / d, 1e-9);
  EXPECT_EQ(o.first_i, 0);
  EXPECT_EQ(o.first_j, 1);
}

TEST(BaseOverlap, FoundAcrossThePeriodicBoundaryAlongZ) {
  const double d = 0.005, W = 0.04;
  dem::Base<3> base = two_spheres(0.02, 0.02, 0.001, d, 0.05, W);
  base.particles[1].centre[2] = W - 0.001;
  EXPECT_EQ(dem::find_overlaps(base, d).n_pairs, 1u);
}

TEST(BaseOverlap, FoundAcrossThePeriodicBoundary2D) {
  const double d = 0.005, L = 0.05;
  dem::Base<2> base = dem::disc_line(d, 0.01, 5, 0.001, d / 2.0);
  base.particles[4].centre[0] = L - 0.001;
  const dem::OverlapReport o = dem::find_overlaps(base, d);
  EXPECT_EQ(o.n_pairs, 1u);
}

TEST(BaseOverlap, NoneInATouchingHexagonalLayer) {
  const double d = 0.005;
  const dem::Base<3> base =
      dem::hexagonal_layer(d, d, 4, 4, dem::HexOrientation::streamwise, {0.0, 0.0}, 0.0);
  ASSERT_EQ(base.n_particles(), 16u);
  const dem::OverlapReport o = dem::find_overlaps(base, d);
  EXPECT_EQ(o.n_pairs, 0u);
  EXPECT_EQ(o.first_i, -1);
}

TEST(BaseOverlap, NoneInATouchingDiscLine) {
  const double d = 0.005;
  const dem::Base<2> base = dem::disc_line(d, d, 8, 0.0, d / 2.0);
  EXPECT_EQ(dem::find_overlaps(base, d).n_pairs, 0u);
}

TEST(BaseOverlap, CountsEveryPairOnce) {
  const double d = 0.005;
  dem::Base<3> base = two_spheres(0.010, 0.012, 0.02, d, 0.05, 0.04);
  dem::BaseParticle<3> p = base.particles[0];
  p.centre[0] = 0.014;
  base.particles.push_back(p);  // 0-1 and 1-2 overlap (0.002 apart), 0-2 at 0.004 also
  EXPECT_EQ(dem::find_overlaps(base, d).n_pairs, 3u);
}
