#include "core/io/base_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <filesystem>

#include "core/common/errors.hpp"
#include "core/io/polydata_file.hpp"

namespace dem {

namespace {

vtkNew<vtkDoubleArray> double_array(const char* name, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

vtkNew<vtkIntArray> int_array(const char* name, vtkIdType n) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(n);
  return a;
}

}  // namespace

template <int Dim>
void write_base_vtp(const Base<Dim>& base, const RoughnessReport<Dim>& report,
                    const std::string& path) {
  const vtkIdType n = static_cast<vtkIdType>(base.n_particles());
  // Mean capped local roughness of the voids each particle spans.
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const auto& layer : report.voids)
    for (std::size_t v = 0; v < layer.voids.n_voids(); ++v)
      for (int k : layer.voids.vertices[v]) {
        sum[layer.particles[k]] += layer.roughness[v];
        ++count[layer.particles[k]];
      }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  auto diameter = double_array("diameter", n);
  auto ra = double_array("Ra_mean", n);
  auto layer = int_array("layer", n);
  auto fixed = int_array("fixed", n);
  for (vtkIdType i = 0; i < n; ++i) {
    const auto& c = base.particles[i].centre;
    points->InsertNextPoint(c[0], c[1], Dim == 3 ? c[Dim - 1] : 0.0);
    verts->InsertNextCell(1, &i);
    diameter->SetValue(i, base.particles[i].diameter);
    ra->SetValue(i, count[i] > 0 ? sum[i] / count[i] : 0.0);
    layer->SetValue(i, i < static_cast<vtkIdType>(report.particle_layer.size())
                           ? report.particle_layer[i] + 2
                           : 0);
    fixed->SetValue(i, 1);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  data->GetPointData()->AddArray(diameter);
  data->GetPointData()->AddArray(layer);
  data->GetPointData()->AddArray(fixed);
  data->GetPointData()->AddArray(ra);
  // What read_vtk_particles takes back (core/io/particle_files/): the box,
  // the flat plane and the critical model, so that a base read from its
  // .vtp is the base written.
  vtkNew<vtkDoubleArray> box;
  box->SetName("periodic_box");
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) box->InsertNextValue(base.box.length[k]);
  data->GetFieldData()->AddArray(box);
  if (base.wall) {
    vtkNew<vtkDoubleArray> wall;
    wall->SetName("wall");
    wall->InsertNextValue(*base.wall);
    data->GetFieldData()->AddArray(wall);
  }
  if (base.critical) {
    vtkNew<vtkStringArray> model;
    model->SetName("critical_model");
    model->InsertNextValue(to_string(base.critical->kind));
    vtkNew<vtkDoubleArray> delta;
    delta->SetName("critical_delta");
    delta->InsertNextValue(base.critical->delta);
    data->GetFieldData()->AddArray(model);
    data->GetFieldData()->AddArray(delta);
  }
  write_polydata(data, path);
}

void write_voids_vtp(const Base<3>& base, const RoughnessReport<3>& report, const std::string& path) {
  vtkIdType n_voids = 0;
  for (const auto& layer : report.voids) n_voids += static_cast<vtkIdType>(layer.voids.n_voids());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  auto ra = double_array("Ra", n_voids);
  auto w = double_array("w", n_voids);
  auto area = double_array("area", n_voids);
  auto layer_id = int_array("layer", n_voids);
  vtkIdType cell = 0;
  for (std::size_t j = 0; j < report.voids.size(); ++j) {
    const auto& layer = report.voids[j];
    for (std::size_t v = 0; v < layer.voids.n_voids(); ++v, ++cell) {
      // Vertices unwrapped to the periodic image nearest the first one.
      const auto& first = base.particles[layer.particles[layer.voids.vertices[v][0]]].centre;
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d c = base.particles[layer.particles[layer.voids.vertices[v][k]]].centre;
        c[0] = first[0] + base.box.minimum_image(c[0] - first[0], 0);
        c[2] = first[2] + base.box.minimum_image(c[2] - first[2], 1);
        ids[k] = points->InsertNextPoint(c[0], c[1], c[2]);
      }
      triangles->InsertNextCell(3, ids);
      ra->SetValue(cell, layer.roughness[v]);
      w->SetValue(cell, layer.weight[v]);
      area->SetValue(cell, layer.voids.size[v]);
      layer_id->SetValue(cell, static_cast<int>(j) + 2);
    }
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(triangles);
  data->GetCellData()->AddArray(ra);
  data->GetCellData()->AddArray(w);
  data->GetCellData()->AddArray(area);
  data->GetCellData()->AddArray(layer_id);
  write_polydata(data, path);
}

template <int Dim>
void write_base_vtk_files(const Base<Dim>& base, const RoughnessReport<Dim>& report, const std::string& path) {
  write_base_vtp(base, report, path);
  if constexpr (Dim == 3)
    if (!base.particles.empty()) {
      const std::string stem = path.size() >= 4 && path.ends_with(".vtp") ? path.substr(0, path.size() - 4) : path;
      write_voids_vtp(base, report, stem + "_voids.vtp");
    }
}

template void write_base_vtk_files<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
template void write_base_vtk_files<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);
template void write_base_vtp<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
template void write_base_vtp<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);

}  // namespace dem
