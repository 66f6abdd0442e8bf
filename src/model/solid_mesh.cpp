#include "model/solid_mesh.hpp"

namespace hygear {

namespace {

struct CellInfo {
  int dimension, nodes;
  const char* name;
};

// In the order of CellType.
constexpr CellInfo kCells[] = {{0, 1, "point"},
                               {1, 2, "2-node line"},
                               {1, 3, "3-node line"},
                               {2, 3, "3-node triangle"},
                               {2, 4, "4-node quadrangle"},
                               {2, 6, "6-node triangle"},
                               {2, 8, "8-node quadrangle"},
                               {3, 4, "4-node tetrahedron"},
                               {3, 8, "8-node hexahedron"},
                               {3, 10, "10-node tetrahedron"}};

const CellInfo& info(CellType t) {
  return kCells[static_cast<int>(t)];
}

}  // namespace

int cell_dimension(CellType t) {
  return info(t).dimension;
}

int cell_node_count(CellType t) {
  return info(t).nodes;
}

const char* cell_name(CellType t) {
  return info(t).name;
}

const PhysicalGroup* SolidMesh::group(const std::string& name) const {
  for (const PhysicalGroup& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace hygear
