#include "core/io/polydata_file.hpp"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <filesystem>

#include "core/common/errors.hpp"

namespace dem {

void write_polydata(vtkPolyData* data, const std::string& path) {
  const std::string tmp = path + ".tmp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) {
    std::remove(tmp.c_str());
    throw IoError(path + ": VTK could not write the file");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename the temporary file into place: " + ec.message());
  }
}

}  // namespace dem
