#include "core/io/particle_files/vtk_particles.hpp"

#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetReader.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/io/particle_files/text_file.hpp"
#include "core/io/vtk_errors.hpp"

namespace dem {

namespace {

template <class Reader>
vtkSmartPointer<vtkDataSet> read_with(const std::string& path, VtkErrors& errors) {
  vtkNew<Reader> reader;
  errors.watch(reader, true);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkDataSet> out = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  return out;
}

/// The numeric array of the first of `names` there is with `components`
/// components and a value for each point; one of those names holding
/// strings, or too few values, is refused (a value read past its end would
/// be memory that is not the file's).
vtkDataArray* find_array(const std::string& path, vtkFieldData* pd, std::initializer_list<const char*> names,
                         int components, vtkIdType n_tuples) {
  for (const char* n : names) {
    vtkAbstractArray* any = pd->GetAbstractArray(n);
    if (!any) continue;
    vtkDataArray* a = vtkDataArray::SafeDownCast(any);
    if (!a)
      throw InputError(path + ": the array '" + n + "' holds " + (any->GetDataTypeAsString() ? any->GetDataTypeAsString() : "?") +
                       " values, not numbers");
    if (a->GetNumberOfComponents() != components) continue;
    if (a->GetNumberOfTuples() < n_tuples)
      throw InputError(path + ": the array '" + n + "' has " + std::to_string(a->GetNumberOfTuples()) +
                       " values for " + std::to_string(n_tuples) + " points");
    return a;
  }
  return nullptr;
}

/// VTK's XML readers crash (SIGSEGV in vtkXMLDataReader::ReadPieceData,
/// VTK 9.1) on a String DataArray stored binary or appended: such a file is
/// refused from its XML header before VTK reads it.
void refuse_binary_strings(const std::string& path, std::string_view text) {
  const std::size_t end = std::min(text.find("<AppendedData"), text.size());
  const std::string_view header = text.substr(0, end);
  for (std::size_t at = header.find("<DataArray"); at != std::string_view::npos;
       at = header.find("<DataArray", at + 1)) {
    const std::size_t close = header.find('>', at);
    const std::string_view tag = header.substr(at, close == std::string_view::npos ? header.size() - at : close - at);
    if (tag.find("type=\"String\"") == std::string_view::npos) continue;
    if (tag.find("format=\"ascii\"") != std::string_view::npos) continue;
    std::string name = "?";
    if (const std::size_t q = tag.find("Name=\""); q != std::string_view::npos) {
      const std::size_t e = tag.find('"', q + 6);
      name = std::string(tag.substr(q + 6, e == std::string_view::npos ? 0 : e - q - 6));
    }
    throw InputError(path + ": the array '" + name +
                     "' holds strings in binary form, which VTK cannot read safely; write it as numbers (or ascii)");
  }
}

}  // namespace

bool looks_like_vtk(std::string_view head) {
  const std::string_view h = trim(head.substr(0, std::min<std::size_t>(head.size(), 512)));
  return h.rfind("# vtk DataFile", 0) == 0 || h.rfind("<?xml", 0) == 0 || h.rfind("<VTKFile", 0) == 0;
}

namespace {

/// The data set of a VTK file, legacy or XML PolyData/UnstructuredGrid, as points; VTK's error said.
vtkSmartPointer<vtkDataSet> read_points(const std::string& path, vtkPointSet*& points) {
  VtkErrors errors;
  vtkSmartPointer<vtkDataSet> data;
  {
    // The kind of file from its first bytes (VTK's XML readers are picky
    // about the type they read).
    const TextFile head(path);
    const std::string_view text = head.text();
    if (text.rfind("# vtk DataFile", 0) == 0 || trim(text.substr(0, 64)).rfind("# vtk DataFile", 0) == 0)
      data = read_with<vtkDataSetReader>(path, errors);
    else if (refuse_binary_strings(path, text); text.find("type=\"PolyData\"") != std::string_view::npos)
      data = read_with<vtkXMLPolyDataReader>(path, errors);
    else if (text.find("type=\"UnstructuredGrid\"") != std::string_view::npos)
      data = read_with<vtkXMLUnstructuredGridReader>(path, errors);
    else
      throw InputError(path + ": a VTK file of a kind that holds no particles (expected PolyData or UnstructuredGrid)");
  }
  points = vtkPointSet::SafeDownCast(data);
  if (!errors.first.empty() || !points || !points->GetPoints()) {
    std::string why = errors.first;
    if (const auto nl = why.find_last_not_of("\n "); nl != std::string::npos) why.resize(nl + 1);
    if (const auto colon = why.rfind(": "); colon != std::string::npos && why.size() - colon < 400)
      why = why.substr(colon + 2);
    throw InputError(path + ": VTK could not read the file" + (why.empty() ? "" : ": " + why));
  }
  return data;
}

/// The point arrays a particle table takes (any may be missing, but a size).
struct VtkColumns {
  vtkDataArray *radius, *diameter, *id, *type, *fixed, *velocity, *omega, *omega_z, *layer;
};

VtkColumns find_columns(const std::string& path, vtkPointData* pd, vtkIdType n, bool project_frame) {
  VtkColumns c{};
  c.radius = find_array(path, pd, {"radius", "radii", "Radius"}, 1, n);
  c.diameter = find_array(path, pd, {"diameter", "Diameter"}, 1, n);
  if (n > 0 && !c.radius && !c.diameter) {
    std::string names;
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
      names += std::string(i ? ", " : "") + (pd->GetArrayName(i) ? pd->GetArrayName(i) : "?");
    throw InputError(path + ": no point array 'radius', 'radii' or 'diameter' (the file has: " +
                     (names.empty() ? "no point arrays" : names) + ")");
  }
  c.id = find_array(path, pd, {"id", "ID"}, 1, n);
  c.type = find_array(path, pd, {"type", "Type"}, 1, n);
  c.fixed = find_array(path, pd, {"fixed", "frozen"}, 1, n);
  c.velocity = find_array(path, pd, {"velocity", "v", "vel", "linVelVec"}, 3, n);
  c.omega = find_array(path, pd, {"angular_velocity", "omega", "angVelVec"}, 3, n);
  c.omega_z = c.omega ? nullptr : find_array(path, pd, {"angular_velocity", "omega"}, 1, n);  // 2D
  c.layer = project_frame ? find_array(path, pd, {"layer"}, 1, n) : nullptr;
  return c;
}

/// Point i into the table. @throws InputError for a bad size or coordinate, or a radius and diameter that disagree.
void add_point(ParticleTable& t, vtkPointSet* points, const VtkColumns& c, vtkIdType i) {
  const std::string& path = t.path;
  double p[3];
  points->GetPoint(i, p);
  const double size = c.radius ? 2.0 * c.radius->GetTuple1(i) : c.diameter->GetTuple1(i);
  if (c.radius && c.diameter) {  // both given: they must agree (as the dump reader asks)
    const double d = c.diameter->GetTuple1(i);
    if (!(std::abs(size - d) <= 1e-6 * std::max(std::abs(size), std::abs(d))))
      throw InputError(path + ": point " + std::to_string(i) + ": the radius " + std::to_string(size / 2.0) +
                       " and the diameter " + std::to_string(d) + " disagree");
  }
  for (double x : p)
    if (!std::isfinite(x)) throw InputError(path + ": point " + std::to_string(i) + ": a coordinate is not finite");
  if (!(size > 0.0) || !std::isfinite(size))
    throw InputError(path + ": point " + std::to_string(i) + ": the " + (c.radius ? "radius" : "diameter") + " " +
                     std::to_string(c.radius ? size / 2.0 : size) + " must be positive and finite");
  t.position.push_back({p[0], p[1], p[2]});
  t.diameter.push_back(size);
  if (c.id) t.id.push_back(static_cast<long long>(std::llround(c.id->GetTuple1(i))));
  if (c.type) t.type.push_back(static_cast<int>(std::lround(c.type->GetTuple1(i))));
  if (c.fixed) t.fixed.push_back(c.fixed->GetTuple1(i) != 0.0 ? 1 : 0);
  if (c.velocity) {
    const double* v = c.velocity->GetTuple3(i);
    t.velocity.push_back({v[0], v[1], v[2]});
  }
  if (c.omega) {
    const double* w = c.omega->GetTuple3(i);
    t.omega.push_back({w[0], w[1], w[2]});
  } else if (c.omega_z) {
    t.omega.push_back({0.0, 0.0, c.omega_z->GetTuple1(i)});
  }
  if (c.layer) t.label.push_back(static_cast<int>(std::lround(c.layer->GetTuple1(i))) - 2);
}

/// This project's field data (a base written by it): the box, the wall, the critical model.
void read_project_fields(ParticleTable& t, vtkFieldData* fd, vtkDataArray* box) {
  for (vtkIdType k = 0; k < box->GetNumberOfTuples(); ++k) t.lateral_lengths.push_back(box->GetTuple1(k));
  if (vtkDataArray* wall = fd->GetArray("wall")) t.wall = wall->GetTuple1(0);
  auto* model = vtkStringArray::SafeDownCast(fd->GetAbstractArray("critical_model"));
  vtkDataArray* delta = fd->GetArray("critical_delta");
  if (model && delta && model->GetNumberOfValues() > 0) {
    CriticalModel m;
    m.kind = parse_critical_kind(model->GetValue(0), t.path + ": field data 'critical_model'");
    m.delta = delta->GetTuple1(0);
    t.critical = m;
  }
  // 2D bases are written with z = 0.
  t.n_coords = box->GetNumberOfTuples() == 1 ? 2 : 3;
}

}  // namespace

ParticleTable read_vtk_particles(const std::string& path) {
  ParticleTable t;
  t.path = path;
  t.format = "vtk";
  vtkPointSet* points = nullptr;
  const vtkSmartPointer<vtkDataSet> data = read_points(path, points);
  const vtkIdType n = points->GetNumberOfPoints();
  vtkFieldData* fd = points->GetFieldData();
  vtkDataArray* box = fd ? fd->GetArray("periodic_box") : nullptr;
  t.project_frame = box != nullptr;
  const VtkColumns columns = find_columns(path, points->GetPointData(), n, t.project_frame);
  for (vtkIdType i = 0; i < n; ++i) add_point(t, points, columns, i);
  if (std::any_of(t.label.begin(), t.label.end(), [](int l) { return l < 0; }))
    t.label.clear();  // a base written without its layers
  if (box) read_project_fields(t, fd, box);
  return t;
}

}  // namespace dem
