#pragma once
// A finite-element mesh of a component (the toothed ring, later shafts and the housing) as
// read from a gmsh file (io/gmsh_reader.hpp): nodes, cells and named physical groups. SI units:
// coordinates in m. Description only; elements are built from it in assembly/.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hygear {

/// (The order is that of the table in solid_mesh.cpp.)
enum class CellType { Point, Line2, Line3, Tri3, Quad4, Tri6, Quad8, Tet4, Hex8, Tet10 };

/// Dimension of a cell type (0 point, 1 line, 2 surface, 3 volume) and its node count.
int cell_dimension(CellType t);
int cell_node_count(CellType t);
const char* cell_name(CellType t);

struct MeshCell {
  CellType type = CellType::Point;
  int tag = 0;                     ///< the file's element tag
  int entity_dim = 0, entity = 0;  ///< the gmsh entity holding it
  std::vector<int> nodes;          ///< indices into SolidMesh::nodes
};

struct PhysicalGroup {
  std::string name;
  int dim = 0, tag = 0;
  std::vector<int> cells;  ///< indices into SolidMesh::cells (of dimension dim)
};

struct SolidMesh {
  std::string file;
  int dimension = 0;  ///< the highest cell dimension (2: plane stress, 3: solid)
  std::vector<Vec3> nodes;
  std::vector<int> node_tags;
  std::vector<MeshCell> cells;
  std::vector<PhysicalGroup> groups;

  /// The group of that name, or nullptr.
  const PhysicalGroup* group(const std::string& name) const;
};

}  // namespace hygear
