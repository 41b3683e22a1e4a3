#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/particle_files/lammps_contacts.hpp"
#include "core/io/snapshot_series.hpp"
#include "tests/temp_dir.hpp"

namespace dem {
namespace {

std::string header(const char* count, const char* rows, long n, const std::string& columns) {
  return "ITEM: TIMESTEP\n22000\nITEM: " + std::string(count) + "\n" + std::to_string(n) +
         "\nITEM: BOX BOUNDS pp mm pp\n0 1\n0 1\n0 1\nITEM: " + rows + " " + columns + "\n";
}

/// `read` of a file holding `text` throws an InputError naming `words`.
template <class Read>
void expect_refused(const TempDir& tmp, Read read, const std::string& text, const std::string& words) {
  const auto path = (tmp.path() / "refused.txt").string();
  std::ofstream(path) << text;
  try {
    read(path);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

std::string pair_columns() {
  std::string c;
  for (const char* n : lammps_pair_columns) c += (c.empty() ? "" : " ") + std::string(n);
  return c;
}

// A pair row: the total force on the first atom is the normal (fx fy fz)
// plus the tangential (p1-p3) part; the branch the separation (p10-p12).
TEST(LammpsContacts, PairRowsGiveTheTotalForceAndTheBranch) {
  TempDir tmp;
  const auto path = (tmp.path() / "contacts.22000").string();
  std::ofstream(path) << header("NUMBER OF ENTRIES", "ENTRIES", 2, pair_columns())
                      << "1 190 -0.25 -0.5 0 0.125 -0.0625 0 -0.0035 -0.00357 0\n"
                      << "2 50 1 2 3 4 5 6 7 8 9\n";
  const LammpsContactFrame f = read_lammps_pair_contacts(path);
  EXPECT_EQ(f.timestep, 22000);
  ASSERT_EQ(f.pairs.size(), 2u);
  EXPECT_EQ(f.pairs[0].id_i, 1);
  EXPECT_EQ(f.pairs[0].id_j, 190);
  EXPECT_EQ(f.pairs[0].force, (std::array<double, 3>{-0.125, -0.5625, 0.0}));
  EXPECT_EQ(f.pairs[0].branch, (std::array<double, 3>{-0.0035, -0.00357, 0.0}));
  EXPECT_EQ(f.pairs[1].force, (std::array<double, 3>{5.0, 7.0, 9.0}));
}

// Another layout, a short frame, a bad number: refused with the line.
TEST(LammpsContacts, OtherLayoutsAndCutFramesAreRefused) {
  TempDir tmp;
  auto refused = [&](const std::string& text, const std::string& words) {
    expect_refused(tmp, read_lammps_pair_contacts, text, words);
  };
  refused(header("NUMBER OF ENTRIES", "ENTRIES", 1, "c_1[1] c_1[2]") + "1 2\n", "expected the columns");
  refused(header("NUMBER OF ENTRIES", "ENTRIES", 2, pair_columns()) + "1 2 3 4 5 6 7 8 9 10 11\n", "(truncated)");
  refused(header("NUMBER OF ENTRIES", "ENTRIES", 1, pair_columns()) + "1 2 3 4 5 6 7 x 9 10 11\n", "'x' is not a number");
  refused(header("NUMBER OF ATOMS", "ATOMS", 1, pair_columns()) + "1 2 3 4 5 6 7 8 9 10 11\n", "NUMBER OF ENTRIES");
}

// The wall file: only the atoms in contact (flag 1), the force and the contact point.
TEST(LammpsContacts, WallRowsInContactOnly) {
  TempDir tmp;
  const auto path = (tmp.path() / "wall.22000").string();
  std::string columns;
  for (const char* n : lammps_wall_columns) columns += (columns.empty() ? "" : " ") + std::string(n);
  std::ofstream(path) << header("NUMBER OF ATOMS", "ATOMS", 3, columns) << "5 0 0 0 0 0 0 0\n"
                      << "6 1 0.5 2 0 0.01 -0.005 0\n7 0 0 0 0 0 0 0\n";
  long long step = 0;
  const auto w = read_lammps_wall_contacts(path, &step);
  EXPECT_EQ(step, 22000);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].id, 6);
  EXPECT_EQ(w[0].force, (std::array<double, 3>{0.5, 2.0, 0.0}));
  EXPECT_EQ(w[0].point, (std::array<double, 3>{0.01, -0.005, 0.0}));
}

// Files by their timestep, from the '*' of the pattern.
TEST(FilesByTimestep, TheStarIsTheTimestep) {
  TempDir tmp;
  for (const char* n : {"contacts.100.gz", "contacts.2000.gz", "dump.100.gz"}) std::ofstream(tmp.path() / n) << "x";
  const auto files = files_by_timestep((tmp.path() / "contacts.*.gz").string());
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files.at(100), (tmp.path() / "contacts.100.gz").string());
  EXPECT_EQ(files.at(2000), (tmp.path() / "contacts.2000.gz").string());
  EXPECT_TRUE(files_by_timestep((tmp.path() / "none.*.gz").string()).empty());
  EXPECT_THROW(files_by_timestep((tmp.path() / "contacts.gz").string()), InputError);
  std::ofstream(tmp.path() / "contacts.x1.gz") << "x";
  EXPECT_THROW(files_by_timestep((tmp.path() / "contacts.*.gz").string()), InputError);
}

// The deck's basal-force file (fix ave/time): comment lines skipped; the
// force on the base is the base particles' less the wall's force on the
// flow (the flow's force on the wall); rows without a wall have 3 numbers.
TEST(LammpsContacts, BasalForceRowsGiveTheForceOnBaseAndWall) {
  TempDir tmp;
  const auto path = (tmp.path() / "basal.txt").string();
  std::ofstream(path) << "# Time-averaged data for fix basal\n"
                      << "# TimeStep f_frozen[1] f_frozen[2] f_frozen[3] c_wallf[1] c_wallf[2] c_wallf[3]\n"
                      << "21000 0.5 -2 0 0.25 0.5 0\n"
                      << "21500 1 -4 0.125 0 0 0\n";
  const auto rows = read_lammps_basal_force(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].timestep, 21000);
  EXPECT_EQ(rows[0].force, (std::array<double, 3>{0.25, -2.5, 0.0}));
  EXPECT_EQ(rows[1].force, (std::array<double, 3>{1.0, -4.0, 0.125}));
  std::ofstream(path) << "# no wall\n100 1 2 3\n";
  EXPECT_EQ(read_lammps_basal_force(path).at(0).force, (std::array<double, 3>{1.0, 2.0, 3.0}));
}

TEST(LammpsContacts, BadBasalForceFilesAreRefusedWithTheLine) {
  TempDir tmp;
  auto refused = [&](const std::string& text, const std::string& words) {
    expect_refused(tmp, read_lammps_basal_force, text, words);
  };
  refused("# header\n100 1 2\n", "3 or 6 numbers");
  refused("100 1 2 3\n100 1 2 3\n", ":2: the timesteps do not increase");
  refused("100 1 x 3\n", "'x' is not a number");
  refused("1.5 1 2 3\n", "is not an integer");
  refused("# only comments\n", "no row");
  refused("100 1 2 3\n200 1 2 3 4 5 6\n", "after rows of 4");
}

}  // namespace
}  // namespace dem
