#include "core/io/particles_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <filesystem>
#include <iomanip>

#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/polydata_file.hpp"

namespace dem {

namespace {

void omega3(double w, double out[3]) { out[0] = 0.0, out[1] = 0.0, out[2] = w; }
void omega3(const Eigen::Vector3d& w, double out[3]) { out[0] = w[0], out[1] = w[1], out[2] = w[2]; }

}  // namespace

template <int Dim>
void write_particles_vtp(const Simulation<Dim>& sim, const std::string& path, const SnapshotInfo& info) {
  const Particles<Dim>& p = sim.particles();
  const vtkIdType n = static_cast<vtkIdType>(p.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> velocity, omega, diameter;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  omega->SetName("angular_velocity");
  omega->SetNumberOfComponents(3);
  omega->SetNumberOfTuples(n);
  diameter->SetName("diameter");
  diameter->SetNumberOfValues(n);
  vtkNew<vtkIntArray> species, fixed, id;
  species->SetName("species");
  species->SetNumberOfValues(n);
  fixed->SetName("fixed");
  fixed->SetNumberOfValues(n);
  id->SetName("id");
  id->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, w[3];
    for (int a = 0; a < Dim; ++a) x[a] = p.x[i][a], v[a] = p.v[i][a];
    omega3(p.w[i], w);
    points->SetPoint(i, x);
    velocity->SetTuple(i, v);
    omega->SetTuple(i, w);
    diameter->SetValue(i, 2.0 * p.radius[i]);
    species->SetValue(i, p.species[i]);
    fixed->SetValue(i, p.fixed[i]);
    id->SetValue(i, static_cast<int>(p.id[i]));
    verts->InsertNextCell(1);
    verts->InsertCellPoint(i);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetPointData()->AddArray(velocity);
  data->GetPointData()->AddArray(omega);
  data->GetPointData()->AddArray(diameter);
  data->GetPointData()->AddArray(species);
  data->GetPointData()->AddArray(fixed);
  data->GetPointData()->AddArray(id);
  auto field = [&](const char* name, std::initializer_list<double> values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    vtkIdType k = 0;
    for (const double v : values) a->SetValue(k++, v);
    data->GetFieldData()->AddArray(a);
  };
  field("TimeValue", {sim.time()});
  field("time_after_tilt", {info.time_after_tilt});
  const SimulationBox<Dim>& box = sim.box();
  double length[3] = {0, 0, 0}, periodic[3] = {0, 0, 0};
  for (int a = 0; a < Dim; ++a)
    if (box.periodic[a]) length[a] = box.length[a], periodic[a] = 1.0;
  field("box_length", {length[0], length[1], length[2]});
  vtkNew<vtkIntArray> periodic_axes;
  periodic_axes->SetName("periodic");
  periodic_axes->SetNumberOfValues(3);
  for (int a = 0; a < 3; ++a) periodic_axes->SetValue(a, static_cast<int>(periodic[a]));
  data->GetFieldData()->AddArray(periodic_axes);
  vtkNew<vtkDoubleArray> walls;
  walls->SetName("wall_y");
  for (const PlaneWall& w : sim.walls())
    if (w.axis == DimTraits<Dim>::vertical_axis) walls->InsertNextValue(w.position);
  data->GetFieldData()->AddArray(walls);
  write_polydata(data, path);
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& snapshots,
               double tilt_time) {
  write_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<!-- times: simulated time from the insertion, s; the chute tilts at "
        << (std::isfinite(tilt_time) ? number_text(tilt_time) + " s" : std::string("the end of the settling")) <<
           " (each snapshot's field data time_after_tilt) -->\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    out << std::setprecision(10);
    for (const auto& [t, file] : snapshots)
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  });
}

template void write_particles_vtp<2>(const Simulation<2>&, const std::string&, const SnapshotInfo&);
template void write_particles_vtp<3>(const Simulation<3>&, const std::string&, const SnapshotInfo&);

}  // namespace dem
