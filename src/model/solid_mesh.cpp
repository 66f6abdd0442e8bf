#include "model/solid_mesh.hpp"

namespace hygear {

int cell_dimension(CellType t) {
  switch (t) {
    case CellType::Point:
      return 0;
    case CellType::Line2:
    case CellType::Line3:
      return 1;
    case CellType::Tri3:
    case CellType::Quad4:
    case CellType::Tri6:
    case CellType::Quad8:
      return 2;
    default:
      return 3;
  }
}

int cell_node_count(CellType t) {
  switch (t) {
    case CellType::Point:
      return 1;
    case CellType::Line2:
      return 2;
    case CellType::Line3:
    case CellType::Tri3:
      return 3;
    case CellType::Quad4:
    case CellType::Tet4:
      return 4;
    case CellType::Tri6:
      return 6;
    case CellType::Quad8:
    case CellType::Hex8:
      return 8;
    case CellType::Tet10:
      return 10;
  }
  return 0;
}

const char* cell_name(CellType t) {
  switch (t) {
    case CellType::Point:
      return "point";
    case CellType::Line2:
      return "2-node line";
    case CellType::Line3:
      return "3-node line";
    case CellType::Tri3:
      return "3-node triangle";
    case CellType::Quad4:
      return "4-node quadrangle";
    case CellType::Tri6:
      return "6-node triangle";
    case CellType::Quad8:
      return "8-node quadrangle";
    case CellType::Tet4:
      return "4-node tetrahedron";
    case CellType::Hex8:
      return "8-node hexahedron";
    case CellType::Tet10:
      return "10-node tetrahedron";
  }
  return "?";
}

const PhysicalGroup* SolidMesh::group(const std::string& name) const {
  for (const PhysicalGroup& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace hygear
