#include "core/io/polydata_file.hpp"

#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/vtk_errors.hpp"

namespace dem {

namespace {

/// Whether the file ends as a complete VTK XML file does.
bool complete(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::string end = "</VTKFile>";
  if (size < static_cast<std::streamoff>(end.size() + 1)) return false;
  in.seekg(size - static_cast<std::streamoff>(end.size() + 1));
  std::string tail(end.size() + 1, '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return tail.find(end) != std::string::npos;
}

}  // namespace

void write_polydata(vtkPolyData* data, const std::string& path) {
  const std::string tmp = temporary_path(path);
  {
    // The folder must take the file: say why not (VTK's message would not).
    std::FILE* probe = std::fopen(tmp.c_str(), "wb");
    if (!probe) throw IoError(path + ": cannot write: " + std::strerror(errno));
    std::fclose(probe);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  VtkErrors errors;
  errors.watch(writer);
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // VTK can report success on a short write (a full disk): the error code
  // and the file's end are checked before it is renamed into place.
  // The reason is reported here, not in VTK's log on standard error.
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  const int ok = writer->Write();
  vtkObject::SetGlobalWarningDisplay(display);
  if (ok != 1 || writer->GetErrorCode() != 0 || !errors.first.empty() || !complete(tmp)) {
    std::remove(tmp.c_str());
    std::string why = writer->GetErrorCode() != 0 ? vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) : "";
    if (why.empty() && !errors.first.empty()) why = "VTK: " + errors.first.substr(0, 200);
    throw IoError(path + ": writing the file failed" + (why.empty() ? " (incomplete: disk full?)" : " (" + why + ")"));
  }
  commit_temporary(path);
}

}  // namespace dem
