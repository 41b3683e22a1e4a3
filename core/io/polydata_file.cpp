#include "core/io/polydata_file.hpp"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"

namespace dem {

void write_polydata(vtkPolyData* data, const std::string& path) {
  const std::string tmp = temporary_path(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) {
    std::remove(tmp.c_str());
    throw IoError(path + ": VTK could not write the file");
  }
  commit_temporary(path);
}

}  // namespace dem
