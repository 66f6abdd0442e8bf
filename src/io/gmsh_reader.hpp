#pragma once
// Reading gmsh meshes (MSH 4.1 ASCII, as written by gmsh 4.8 with Mesh.MshFileVersion = 4.1)
// of the flexible components: nodes, the cells of supported types, physical groups by name
// (through $PhysicalNames and the entities of $Entities). Every defect is an InputError naming
// the file, the line and what is wrong with which entity, element or group: a format other
// than 4.1 ASCII, an unsupported element type, a node tag that does not exist, an inverted
// element (negative area or Jacobian at a corner), a 2-D mesh off the x-y plane, a required
// physical group that is missing, of the wrong dimension or empty, a truncated file.
#include <string>
#include <utility>
#include <vector>

#include "model/solid_mesh.hpp"

namespace hygear::io {

struct GmshRequirements {
  int dimension = 0;  ///< 2 (plane stress, in the x-y plane) or 3; 0: whatever the file has
  /// Physical groups that must exist, with their dimension (e.g. {"flanks", 1} in 2-D).
  std::vector<std::pair<std::string, int>> groups;
};

/// Reads the file (InputError when it cannot be read or has a defect).
SolidMesh read_gmsh(const std::string& path, const GmshRequirements& requirements = {});

/// The same from the file's text; path only names it in errors.
SolidMesh parse_gmsh(const std::string& text, const std::string& path,
                     const GmshRequirements& requirements = {});

}  // namespace hygear::io
