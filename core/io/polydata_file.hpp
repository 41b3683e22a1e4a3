#pragma once
/** @file
 * @brief Writing VTK PolyData as an XML `.vtp` file, atomically: the one
 *  writer behind the base, void and particle-snapshot files.
 */
#include <string>

class vtkPolyData;

namespace dem {

/** @brief Writes `data` with VTK's XML writer (appended raw data) to a
 *  temporary file and renames it to `path`. @throws IoError. */
void write_polydata(vtkPolyData* data, const std::string& path);

}  // namespace dem
