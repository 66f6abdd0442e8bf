#pragma once
// Reading back what the VTK writer wrote, for the output tests: a file, a point, a cell's point
// ids, the polygons a cell draws.
#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>

#include <vtkCellType.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include "core/types.hpp"

namespace hygear::test {

/// A .vtp read back with VTK's own reader (the test fails if it cannot).
inline vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  REQUIRE(pd != nullptr);
  return pd;
}

inline Vec3 point(vtkPolyData* pd, vtkIdType i) {
  double x[3];
  pd->GetPoint(i, x);
  return Vec3(x[0], x[1], x[2]);
}

inline std::vector<vtkIdType> cell_points(vtkPolyData* pd, vtkIdType cell) {
  vtkNew<vtkIdList> ids;
  pd->GetCellPoints(cell, ids);
  std::vector<vtkIdType> out;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) out.push_back(ids->GetId(i));
  return out;
}

/// A cell as the polygons it draws: a triangle strip as its triangles (VTK orients them
/// alternately, so that all face the way the first does), any other cell as itself.
inline std::vector<std::vector<vtkIdType>> cell_faces(vtkPolyData* pd, vtkIdType cell) {
  const std::vector<vtkIdType> ids = cell_points(pd, cell);
  if (pd->GetCellType(cell) != VTK_TRIANGLE_STRIP) return {ids};
  std::vector<std::vector<vtkIdType>> tris;
  for (std::size_t k = 0; k + 2 < ids.size(); ++k)
    tris.push_back(k % 2 == 0 ? std::vector<vtkIdType>{ids[k], ids[k + 1], ids[k + 2]}
                              : std::vector<vtkIdType>{ids[k + 1], ids[k], ids[k + 2]});
  return tris;
}

}  // namespace hygear::test
