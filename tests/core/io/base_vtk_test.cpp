/** @file
 * @brief ParaView output read back with VTK's own XML reader.
 */
#include <gtest/gtest.h>

#include "core/io/atomic_file.hpp"
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>

#include "core/bases/lattice.hpp"
#include "core/io/base_file.hpp"
#include "core/io/base_vtk.hpp"
#include "core/io/particles_vtk.hpp"
#include "core/roughness/roughness.hpp"
#include "dims.hpp"

namespace dem {
namespace {


template <int Dim>
RoughnessReport<Dim> report_of(const Base<Dim>& base) {
  RoughnessOptions o;
  o.phi = 1.0;
  o.keep_voids = true;
  return compute_roughness(base, 0.005, o, load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"));
}

vtkSmartPointer<vtkPolyData> read(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

DEM_TYPED_SUITE(BaseVtk);

TYPED_TEST(BaseVtk, ParticlesReadBackWithTheirArrays) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> base = example_base<Dim>();
  const auto report = report_of(base);
  const std::string path = ::testing::TempDir() + "/base_" + std::to_string(Dim) + ".vtp";
  write_base_vtp(base, report, path);
  EXPECT_FALSE(std::filesystem::exists(dem::temporary_path(path)));
  auto data = read(path);
  ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(base.n_particles()));
  EXPECT_EQ(data->GetNumberOfVerts(), static_cast<vtkIdType>(base.n_particles()));
  auto* diameter = data->GetPointData()->GetArray("diameter");
  auto* layer = data->GetPointData()->GetArray("layer");
  auto* fixed = data->GetPointData()->GetArray("fixed");
  auto* ra = data->GetPointData()->GetArray("Ra_mean");
  ASSERT_TRUE(diameter && layer && fixed && ra);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    const auto& c = base.particles[i].centre;
    EXPECT_DOUBLE_EQ(x[0], c[0]);
    EXPECT_DOUBLE_EQ(x[1], c[1]);
    EXPECT_DOUBLE_EQ(x[2], Dim == 3 ? c[Dim - 1] : 0.0);
    EXPECT_DOUBLE_EQ(diameter->GetTuple1(i), 0.005);
    EXPECT_EQ(layer->GetTuple1(i), c[1] > 0.005 ? 3 : 2);
    EXPECT_EQ(fixed->GetTuple1(i), 1);
    // The example's layers are regular: every void of a layer has its R_aij.
    const int j = c[1] > 0.005 ? 2 : 1;
    EXPECT_NEAR(ra->GetTuple1(i), report.layers[j].ra_mean, 1e-12);
  }
}

TEST(BaseVtk3D, VoidsReadBackWithRoughnessAndWeight) {
  const Base<3> base = example_base<3>();
  const auto report = report_of(base);
  const std::string path = ::testing::TempDir() + "/voids.vtp";
  write_voids_vtp(base, report, path);
  auto data = read(path);
  const std::size_t n_voids = report.layers[1].n_voids + report.layers[2].n_voids;
  ASSERT_EQ(data->GetNumberOfPolys(), static_cast<vtkIdType>(n_voids));
  auto* ra = data->GetCellData()->GetArray("Ra");
  auto* w = data->GetCellData()->GetArray("w");
  auto* area = data->GetCellData()->GetArray("area");
  auto* layer = data->GetCellData()->GetArray("layer");
  ASSERT_TRUE(ra && w && area && layer);
  double total = 0.0;
  for (vtkIdType c = 0; c < data->GetNumberOfPolys(); ++c) {
    const int j = static_cast<int>(layer->GetTuple1(c)) - 1;  // index into report.layers
    EXPECT_NEAR(ra->GetTuple1(c), report.layers[j].ra_mean, 1e-12);
    EXPECT_NEAR(w->GetTuple1(c), report.layers[j].w, 1e-12);
    total += area->GetTuple1(c);
  }
  // The voids of each of the two layers tile the base once.
  EXPECT_NEAR(total, 2.0 * base.box.lateral_measure(), 1e-9 * base.box.lateral_measure());
  // Unwrapped triangles: no edge longer than the widest void.
  for (vtkIdType p = 0; p + 1 < data->GetNumberOfPoints(); p += 3) {
    double a[3], b[3];
    data->GetPoint(p, a);
    data->GetPoint(p + 1, b);
    EXPECT_LT(std::hypot(a[0] - b[0], a[2] - b[2]), 2.0 * 0.005);
  }
}

/// A written base VTP with one array's declaration edited (`from` -> `to`).
std::string edited_vtp(const std::string& name, const std::string& from, const std::string& to) {
  const Base<3> base = example_base<3>();
  const std::string path = ::testing::TempDir() + "/" + name;
  write_base_vtp(base, report_of(base), path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  std::string text = all.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// A String array where numbers belong: VTK's reader crashes on it in
/// binary form (SIGSEGV); it is refused first, naming the array.
// A snapshot opened alone in ParaView knows its time, its time after the
// tilt, its periodic box and its wall (field data), and the .pvd says when
// the chute tilted.
TYPED_TEST(BaseVtk, SnapshotCarriesTimeBoxAndWall) {
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  Vec lengths = Vec::Ones();
  lengths[0] = 0.05;
  if constexpr (Dim == 3) lengths[2] = 0.03;
  PairProperties pair;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(lengths), InteractionTable(1, Material{}, pair), SimulationConfig{});
  sim.add_wall(PlaneWall{1, -0.002, 1, 0});
  Vec x = Vec::Zero();
  x[1] = 0.01;
  sim.add_particle(x, Vec::Zero(), 0.005, 0);
  for (int k = 0; k < 3; ++k) sim.step();
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "snapshot_field_data.vtp").string();
  write_particles_vtp(sim, path, SnapshotInfo{0.25});
  const auto data = read(path);
  vtkFieldData* fd = data->GetFieldData();
  ASSERT_NE(fd->GetArray("TimeValue"), nullptr);
  EXPECT_DOUBLE_EQ(fd->GetArray("TimeValue")->GetTuple1(0), sim.time());
  EXPECT_DOUBLE_EQ(fd->GetArray("time_after_tilt")->GetTuple1(0), 0.25);
  vtkDataArray* box = fd->GetArray("box_length");
  ASSERT_NE(box, nullptr);
  ASSERT_EQ(box->GetNumberOfTuples() * box->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(box->GetComponent(0, 0), 0.05);
  EXPECT_DOUBLE_EQ(box->GetComponent(1, 0), 0.0) << "the vertical axis is open";
  EXPECT_DOUBLE_EQ(box->GetComponent(2, 0), Dim == 3 ? 0.03 : 0.0);
  vtkDataArray* periodic = fd->GetArray("periodic");
  ASSERT_NE(periodic, nullptr);
  EXPECT_EQ(periodic->GetComponent(0, 0), 1.0);
  EXPECT_EQ(periodic->GetComponent(1, 0), 0.0);
  EXPECT_EQ(periodic->GetComponent(2, 0), Dim == 3 ? 1.0 : 0.0);
  ASSERT_NE(fd->GetArray("wall_y"), nullptr);
  EXPECT_DOUBLE_EQ(fd->GetArray("wall_y")->GetTuple1(0), -0.002);
  // Before the tilt: NaN.
  write_particles_vtp(sim, path);
  EXPECT_TRUE(std::isnan(read(path)->GetFieldData()->GetArray("time_after_tilt")->GetTuple1(0)));
  const std::string pvd = (std::filesystem::path(::testing::TempDir()) / "snapshot_series.pvd").string();
  write_pvd(pvd, {{0.0, "a.vtp"}, {0.5, "b.vtp"}}, 0.25);
  std::ifstream in(pvd);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("the chute tilts at 0.25 s"), std::string::npos) << text;
  EXPECT_NE(text.find("timestep=\"0.5\""), std::string::npos) << text;
}

TEST(BaseVtkErrors, StringSizeArrayIsRefusedNotACrash) {
  for (const std::string name : {"diameter", "layer"}) {
    const std::string path = edited_vtp("string_" + name + ".vtp", "type=\"" + std::string(name == "layer" ? "Int32" : "Float64") +
                                                                       "\" Name=\"" + name + "\"",
                                        "type=\"String\" Name=\"" + name + "\"");
    try {
      read_base_file<3>(path);
      ADD_FAILURE() << name << ": read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "' holds strings"), std::string::npos) << e.what();
    }
  }
}

/// A radius beside the diameter that disagrees with it is refused (as the dump reader does).
TEST(BaseVtkErrors, RadiusAndDiameterMustAgree) {
  // The layer's ids as a second size column named radius: 2 r = 2 * 2 = 4 m against d = 5 mm.
  const std::string path = edited_vtp("radius.vtp", "Name=\"layer\"", "Name=\"radius\"");
  try {
    read_base_file<3>(path);
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disagree"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dem
