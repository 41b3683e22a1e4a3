/** @file
 * @brief Bases from the files of other codes (core/io/base_file.hpp): the
 *  fixtures of tests/data/bases, made by LAMMPS and LIGGGHTS themselves
 *  (make_fixtures.sh), in every orientation, each against the same base in
 *  this project's CSV; the axis rules; frames; the writers' round trips;
 *  and every bad input refused with its file and line.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/bases/base_checks.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/base_file.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/io/base_vtk.hpp"
#include "core/io/particle_files/lammps_data.hpp"
#include "core/roughness/roughness.hpp"
#include "temp_dir.hpp"

namespace {

std::string fixture(const std::string& name) { return std::string(DEM_TEST_FIXTURES_DIR) + "/bases/" + name; }

template <int Dim>
double ra_of(dem::BaseFile<Dim> file, double phi = 1.0) {
  std::vector<std::string> warnings;
  const double d = dem::check_base(file.base, false, warnings);
  const auto options = dem::roughness_options_for(file.base, phi);
  return dem::compute_roughness(file.base, d, options, dem::SlipThresholds{}).ra;
}

template <int Dim>
double ra_of_file(const std::string& path, const dem::BaseReadOptions& o = {}) {
  return ra_of(dem::read_base_file<Dim>(path, o));
}

/// The InputError message of reading `path` (fails the test if none).
template <int Dim>
std::string read_error(const std::string& path, const dem::BaseReadOptions& o = {}) {
  try {
    (void)dem::read_base_file<Dim>(path, o);
  } catch (const dem::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

void expect_mentions(const std::string& message, const std::string& word) {
  EXPECT_NE(message.find(word), std::string::npos) << "'" << message << "' does not mention '" << word << "'";
}

const char* const orientations[] = {"z", "x", "y", "-z"};

}  // namespace

// --- Files made by LAMMPS and LIGGGHTS ---------------------------------------

TEST(BaseFormats, DenseMonolayerFromLammpsIsTransitionInEveryOrientation) {
  // R_a of a close-packed layer at Phi = 1 is 1/sqrt(3) (paper IV.C: 0.58),
  // the example: z up must not read as 0.968.
  const double reference = ra_of_file<3>(fixture("dense_reference.csv"));
  EXPECT_NEAR(reference, 1.0 / std::sqrt(3.0), 1e-12);
  for (const std::string up : orientations) {
    for (const std::string kind : {".data", ".dump", "_scaled.dump"}) {
      const std::string path = fixture("dense_" + up + kind);
      if (up == "-z" && kind == "_scaled.dump") continue;
      SCOPED_TRACE(path);
      const auto file = dem::read_base_file<3>(path);
      EXPECT_EQ(file.source.vertical.back(), up.back());
      EXPECT_EQ(file.source.n_taken, 80u);
      EXPECT_NEAR(ra_of(file), reference, 1e-12);
    }
  }
}

TEST(BaseFormats, PouredBaseFromLammpsGivesTheReferenceInEveryOrientation) {
  const double reference = ra_of_file<3>(fixture("poured_reference.csv"));
  EXPECT_GT(reference, 0.62);  // a two-layer poured base at H_b = 1.8 d: non-slip
  for (const std::string up : orientations) {
    for (const std::string kind : {".data", ".dump", "_scaled.dump"}) {
      if (up == "-z" && kind == "_scaled.dump") continue;
      const std::string path = fixture("poured_" + up + kind);
      SCOPED_TRACE(path);
      const auto file = dem::read_base_file<3>(path);
      // The sense is found too: -z is the base turned over.
      EXPECT_EQ(file.source.vertical, up);
      EXPECT_NEAR(ra_of(file), reference, 1e-12);
    }
  }
}

TEST(BaseFormats, GzipDumpIsThePlainDump) {
  const auto plain = dem::read_base_file<3>(fixture("poured_z.dump"));
  const auto gz = dem::read_base_file<3>(fixture("poured_z.dump.gz"));
  ASSERT_EQ(plain.base.n_particles(), gz.base.n_particles());
  for (std::size_t i = 0; i < plain.base.n_particles(); ++i)
    EXPECT_EQ(plain.base.particles[i].centre, gz.base.particles[i].centre);
  EXPECT_EQ(gz.source.format, "lammps-dump");
}

TEST(BaseFormats, LiggghtsDumpAndVtkGiveTheReference) {
  const double reference = ra_of_file<3>(fixture("poured_reference.csv"));
  EXPECT_NEAR(ra_of_file<3>(fixture("liggghts_poured_z.dump")), reference, 1e-12);
  // custom/vtk writes single precision and no box: the box is given.
  auto vtk = dem::read_base_file<3>(fixture("liggghts_poured_z.vtk"));
  EXPECT_EQ(vtk.source.format, "vtk");
  EXPECT_FALSE(vtk.has_box);
  vtk.base.box.length << 0.04, 0.04;
  EXPECT_NEAR(ra_of(vtk), reference, 1e-4);
}

TEST(BaseFormats, YadeTextAndMercuryDataGiveTheReference) {
  const double reference = ra_of_file<3>(fixture("poured_reference.csv"));
  auto yade = dem::read_base_file<3>(fixture("yade_poured.txt"));
  EXPECT_EQ(yade.source.format, "xyzr");
  yade.base.box.length << 0.04, 0.04;  // export.text has no box
  EXPECT_NEAR(ra_of(yade), reference, 1e-12);
  const auto mercury = dem::read_base_file<3>(fixture("mercury_poured.data"));
  EXPECT_EQ(mercury.source.format, "mercury");
  EXPECT_TRUE(mercury.has_box);
  EXPECT_NEAR(ra_of(mercury), reference, 1e-12);
}

TEST(BaseFormats, TypesAndBelowPickTheBaseOutOfBaseAndFlow) {
  const double reference = ra_of_file<3>(fixture("poured_reference.csv"));
  dem::BaseReadOptions by_type;
  by_type.types = {1};
  const auto a = dem::read_base_file<3>(fixture("poured_with_flow_z.dump"), by_type);
  EXPECT_EQ(a.source.n_in_file, 222u);
  EXPECT_EQ(a.source.n_taken, 78u);
  EXPECT_NEAR(ra_of(a), reference, 1e-12);
  dem::BaseReadOptions below;
  below.below = 0.008;
  EXPECT_NEAR(ra_of_file<3>(fixture("poured_with_flow_z.dump"), below), reference, 1e-12);
  dem::BaseReadOptions none;
  none.types = {7};
  expect_mentions(read_error<3>(fixture("poured_with_flow_z.dump"), none), "select no particle");
  dem::BaseReadOptions no_column;
  no_column.types = {1};
  expect_mentions(read_error<3>(fixture("yade_poured.txt"), no_column), "no type column");
}

TEST(BaseFormats, LineOfDiscsFromLammps2D) {
  // Set 11, eps = 0.4: R_a = 0.7 at Phi = 1 (README table).
  for (const std::string name : {"line2d.data", "line2d.dump"}) {
    SCOPED_TRACE(name);
    const auto file = dem::read_base_file<2>(fixture(name));
    EXPECT_EQ(file.source.vertical, "y");
    EXPECT_NEAR(ra_of(file), 0.7, 1e-12);
  }
}

TEST(BaseFormats, FramesOfADump) {
  const std::string path = fixture("poured_pour_frames.dump");
  dem::BaseReadOptions o;
  o.vertical = dem::AxisChoice{2, 1};
  o.frame = dem::FrameChoice::parse("first");
  auto first = dem::read_base_file<3>(path, o);
  EXPECT_NE(first.source.frame.find("timestep 0"), std::string::npos) << first.source.frame;
  o.frame = dem::FrameChoice::parse("30000");
  EXPECT_NE(dem::read_base_file<3>(path, o).source.frame.find("timestep 30000"), std::string::npos);
  o.frame = dem::FrameChoice::parse("last");
  const auto last = dem::read_base_file<3>(path, o);
  EXPECT_NE(last.source.frame.find("timestep 45000 (last of 4 frames)"), std::string::npos) << last.source.frame;
  // The last frame is the settled pour: lower than the first.
  double top_first = first.base.top_height(), top_last = last.base.top_height();
  EXPECT_LT(top_last, top_first);
  o.frame = dem::FrameChoice::parse("7");
  const std::string e = read_error<3>(path, o);
  expect_mentions(e, "no frame at that timestep");
  expect_mentions(e, "timesteps 0 to 45000");
  EXPECT_THROW(dem::FrameChoice::parse("middle"), dem::InputError);
}

// --- Axes ---------------------------------------------------------------------

TEST(BaseFormats, CsvWithZUpIsRefusedUnlessVerticalSaysSo) {
  // The case: a dense monolayer converted by hand with z up left in
  // place gave R_a = 0.968, non-slip. Now: an error naming --vertical z,
  // and 0.577 with it.
  const TempDir dir;
  const auto ref = dem::read_base_file<3>(fixture("dense_reference.csv"));
  std::ostringstream csv;
  csv.precision(17);
  csv << "# box " << ref.base.box.length[0] << ' ' << ref.base.box.length[1] << "\nx,y,z,d\n";
  for (const auto& p : ref.base.particles)
    csv << p.centre[0] << ',' << p.centre[2] << ',' << p.centre[1] << ',' << p.diameter << '\n';
  const std::string path = dir.write("z_up.csv", csv.str());
  const std::string e = read_error<3>(path);
  expect_mentions(e, "--vertical z");
  dem::BaseReadOptions o;
  o.vertical = dem::AxisChoice::parse("z", "--vertical", true);
  EXPECT_NEAR(ra_of_file<3>(path, o), 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(BaseFormats, AmbiguousVerticalIsRefused) {
  // A cube of particles, no box flags: no axis is thin.
  const TempDir dir;
  std::ostringstream txt;
  txt << "# x y z r\n";
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) txt << i * 0.01 << ' ' << j * 0.01 << ' ' << k * 0.01 << " 0.0025\n";
  const std::string e = read_error<3>(dir.write("cube.txt", txt.str()));
  expect_mentions(e, "cannot tell the vertical axis");
  expect_mentions(e, "--vertical");
}

TEST(BaseFormats, StreamwiseAxisAndScale) {
  // The dense layer z up read with y stream-wise and in millimetres.
  dem::BaseReadOptions o;
  o.streamwise = 1;
  const auto f = dem::read_base_file<3>(fixture("dense_z.dump"), o);
  EXPECT_EQ(f.source.streamwise, "y");
  EXPECT_EQ(f.source.spanwise, "x");
  EXPECT_DOUBLE_EQ(f.base.box.length[0], 5 * std::sqrt(3.0) * 0.005);
  EXPECT_NEAR(ra_of(f), 1.0 / std::sqrt(3.0), 1e-12);
  o.scale = 1e-4;
  const auto mm = dem::read_base_file<3>(fixture("dense_z.dump"), o);
  EXPECT_DOUBLE_EQ(mm.base.particles[0].diameter, 0.005e-4);
  bool warned = false;
  for (const auto& w : mm.source.warnings) warned |= w.find("--length-unit") != std::string::npos;
  EXPECT_TRUE(warned) << "a 5 um base gets no unit warning";
}

TEST(BaseFormats, NonPeriodicLateralAxisLeavesTheEdgeVoidsOut) {
  // The dense layer's dump with its x axis declared bounded ('ff'): the
  // report warns, and the voids that would join the two ends are dropped.
  const TempDir dir;
  std::ifstream in(fixture("dense_z.dump"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("BOX BOUNDS pp pp ff"), 19, "BOX BOUNDS ff pp ff");
  dem::BaseReadOptions o;
  o.vertical = dem::AxisChoice{2, 1};
  auto f = dem::read_base_file<3>(dir.write("bounded.dump", s), o);
  ASSERT_TRUE(f.base.bounded[0]);
  EXPECT_FALSE(f.base.bounded[1]);
  std::vector<std::string> warnings;
  const double d = dem::check_base(f.base, false, warnings);
  const auto r = dem::compute_roughness(f.base, d, dem::roughness_options_for(f.base, 1.0), dem::SlipThresholds{});
  // Every void left is a dense triangle: R_a is still that of a dense layer.
  EXPECT_NEAR(r.ra, 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_LT(r.layers.back().n_voids, 160u);  // 2N = 160 in the periodic layer
  bool warned = false;
  for (const auto& w : r.warnings) warned |= w.find("non-periodic") != std::string::npos;
  EXPECT_TRUE(warned);
}

// --- Writers: round trips -----------------------------------------------------

template <int Dim>
void expect_round_trips(const dem::Base<Dim>& base, const TempDir& dir) {
  const double ra = ra_of(dem::BaseFile<Dim>{base, true, {}, {}});
  dem::write_base_csv(base, (dir.path() / "b.csv").string());
  dem::write_lammps_data(base, (dir.path() / "b.data").string());
  dem::BaseFile<Dim> tmp{base, true, {}, {}};
  std::vector<std::string> warnings;
  const double d = dem::check_base(tmp.base, true, warnings);
  auto options = dem::roughness_options_for(base, 1.0);
  options.keep_voids = true;
  dem::write_base_vtp(base, dem::compute_roughness(base, d, options, dem::SlipThresholds{}),
                      (dir.path() / "b.vtp").string());
  for (const std::string name : {"b.csv", "b.data", "b.vtp"}) {
    SCOPED_TRACE(name);
    const auto back = dem::read_base_file<Dim>((dir.path() / name).string());
    EXPECT_TRUE(back.has_box);
    EXPECT_EQ(back.source.vertical, "y");
    EXPECT_EQ(back.base.n_particles(), base.n_particles());
    EXPECT_NEAR(ra_of(back), ra, 1e-12);
    EXPECT_EQ(back.base.critical.has_value(), base.critical.has_value());
  }
}

TEST(BaseFormats, WritersRoundTripThePouredBase) {
  const TempDir dir;
  expect_round_trips(dem::read_base_file<3>(fixture("poured_reference.csv")).base, dir);
}

TEST(BaseFormats, WritersRoundTripTheExamples) {
  const TempDir dir;
  expect_round_trips(dem::example_base<3>(), dir);
  expect_round_trips(dem::example_base<2>(), dir);
  // A labelled base with its critical model and flat plane (section IV.D).
  auto labelled = dem::read_base_file<2>(std::string(DEM_TEST_DATA_DIR) + "/examples/staggered_delta1.2.csv").base;
  ASSERT_TRUE(labelled.has_labels());
  expect_round_trips(labelled, dir);
}

// --- Bad input: refused with the file, the line and the reason ----------------

TEST(BaseFormatsErrors, TruncatedDumpFrame) {
  const TempDir dir;
  std::ifstream in(fixture("poured_z.dump"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.resize(s.size() - 300);  // the last few atoms cut off
  s.resize(s.rfind('\n') + 1);
  const std::string e = read_error<3>(dir.write("cut.dump", s));
  expect_mentions(e, "cut.dump:9:");
  expect_mentions(e, "truncated");
}

TEST(BaseFormatsErrors, DumpWithoutRadiusColumn) {
  const TempDir dir;
  const std::string e = read_error<3>(dir.write(
      "norad.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
                    "ITEM: ATOMS id type x y z\n1 1 0.5 0.5 0.5\n"));
  expect_mentions(e, "norad.dump:9:");
  expect_mentions(e, "no radius or diameter column");
}

TEST(BaseFormatsErrors, NanAndNegativeRadii) {
  const TempDir dir;
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
                           "ITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.01\n";
  std::string e = read_error<3>(dir.write("nan.dump", head + "2 1 0.7 0.5 0.5 nan\n"));
  expect_mentions(e, "nan.dump:11:");
  expect_mentions(e, "not finite");
  e = read_error<3>(dir.write("neg.dump", head + "2 1 0.7 0.5 0.5 -0.01\n"));
  expect_mentions(e, "neg.dump:11:");
  expect_mentions(e, "positive");
}

TEST(BaseFormatsErrors, AtomFarOutsideThePeriodicBox) {
  const TempDir dir;
  const std::string e = read_error<3>(dir.write(
      "far.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 0.1\n0 0.1\n0 0.1\n"
                  "ITEM: ATOMS id type x y z radius\n1 1 0.05 0.05 0.0025 0.0025\n2 1 0.35 0.05 0.0025 0.0025\n"));
  expect_mentions(e, "far.dump:11:");
  expect_mentions(e, "more than one box length");
}

TEST(BaseFormatsErrors, GzipCutShort) {
  const TempDir dir;
  std::ifstream in(fixture("poured_z.dump.gz"), std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  std::string s = bytes.str();
  s.resize(s.size() / 2);
  expect_mentions(read_error<3>(dir.write("cut.dump.gz", s)), "cut short");
}

TEST(BaseFormatsErrors, BinaryJunkAndUnknownText) {
  const TempDir dir;
  std::string junk(2000, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 7919) % 256);
  expect_mentions(read_error<3>(dir.write("junk.bin", junk)), "binary");
  const std::string e = read_error<3>(dir.write("words.txt", "\nhello world\nthis is no base\n"));
  expect_mentions(e, "words.txt:2:");
  expect_mentions(e, "matches no known format");
  expect_mentions(e, "lammps-dump");
}

TEST(BaseFormatsErrors, DataFileAndMercuryTruncated) {
  const TempDir dir;
  std::ifstream in(fixture("dense_z.data"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.resize(s.find("\n50 1 ") + 1);
  expect_mentions(read_error<3>(dir.write("cut.data", s)), "truncated");
  expect_mentions(read_error<3>(dir.write("cut_mercury.data", "3 0 0 0 0 0.1 0.1 0.1\n0.01 0.02 0.0025 0 0 0 0.0025 0 0 0 0 0 0 0\n0.02 0.02 0.0025 0 0 0 0.0025 0 0 0 0 0 0 0\n")),
                  "truncated");
}

TEST(BaseFormatsErrors, HeaderlessTextWithDiametersIsCaught) {
  // x y z d without a header: read as x y z r the spheres would overlap
  // by half their size; the reader asks for --columns.
  const TempDir dir;
  const auto ref = dem::read_base_file<3>(fixture("dense_reference.csv"));
  std::ostringstream txt;
  txt.precision(17);
  for (const auto& p : ref.base.particles)
    txt << p.centre[0] << ' ' << p.centre[2] << ' ' << p.centre[1] << ' ' << p.diameter << '\n';
  dem::BaseReadOptions o;
  o.vertical = dem::AxisChoice{2, 1};
  const std::string path = dir.write("xyzd.txt", txt.str());
  const std::string e = read_error<3>(path, o);
  expect_mentions(e, "looks like a diameter");
  expect_mentions(e, "--columns x,y,z,d");
  o.columns = {"x", "y", "z", "d"};
  auto g = dem::read_base_file<3>(path, o);
  g.base.box = ref.base.box;
  EXPECT_NEAR(ra_of(g), 1.0 / std::sqrt(3.0), 1e-12);
}

// --- Inputs the fuzzers found (tests/data/fuzz; dev/fuzz.sh) --------------

TEST(FuzzRegressions, DamagedCheckpointsAreRefused) {
  // Each file: a selector byte (bit 0: 2D) and a checkpoint payload. They
  // made load() allocate 7 GB for a count past the data, and read past the
  // profile sums of a grid from a state with impossible positions.
  for (const std::string name : {"checkpoint_huge_count.bin", "checkpoint_profile_overflow.bin"}) {
    SCOPED_TRACE(name);
    std::ifstream in(std::string(DEM_TEST_FIXTURES_DIR) + "/fuzz/" + name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string all = bytes.str();
    ASSERT_FALSE(all.empty());
    const std::string payload = all.substr(1);
    // Payloads of format 5, read as such.
    if (all[0] & 1) EXPECT_THROW((void)dem::ChuteExperiment<2>::load(payload, 5), dem::InputError);
    else EXPECT_THROW((void)dem::ChuteExperiment<3>::load(payload, 5), dem::InputError);
  }
}
