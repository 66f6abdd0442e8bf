// The gmsh reader (src/io/gmsh_reader.hpp): a small 2-D mesh with physical groups read
// completely, a hexahedron and a tetrahedron in 3-D, and every defect the issue names (bad or
// missing physical groups, wrong element types, inverted elements, plus format, unknown nodes,
// truncation) as an InputError naming the file, the line and the entity, element or group.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/gmsh_reader.hpp"

using namespace hygear;
using io::GmshRequirements;
using io::parse_gmsh;

namespace {

// Two quadrangles side by side (surface 1, group "rim"), their bottom edges (curve 1,
// "supports") and top edges (curve 2, "flanks").
const std::string kPlane = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
1 20 "supports"
1 30 "flanks"
2 10 "rim"
$EndPhysicalNames
$Entities
0 2 1 0
1 0 0 0 2 0 0 1 20 0
2 0 1 0 2 1 0 1 30 0
1 0 0 0 2 1 0 1 10 0
$EndEntities
$Nodes
1 6 1 6
2 1 0 6
1
2
3
4
5
6
0 0 0
1 0 0
1 1 0
0 1 0
2 0 0
2 1 0
$EndNodes
$Elements
3 6 1 6
1 1 1 2
1 1 2
2 2 5
1 2 1 2
3 6 3
4 3 4
2 1 3 2
5 1 2 3 4
6 2 5 6 3
$EndElements
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// 1-based line of the first occurrence of what.
int line_of(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The error the text gives: message checked for the file, the line (0: not checked) and what.
void expect_error(const std::string& text, int line, const std::string& what,
                  const GmshRequirements& req = {}) {
  try {
    parse_gmsh(text, "meshes/ring.msh", req);
    FAIL("no error for: " << what);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == "meshes/ring.msh");
    if (line > 0) CHECK(e.line() == line);
    CHECK(std::string(e.what()).find(what) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("a 2-D gmsh mesh is read with its physical groups", "[io][gmsh]") {
  GmshRequirements req;
  req.dimension = 2;
  req.groups = {{"rim", 2}, {"supports", 1}, {"flanks", 1}};
  const SolidMesh m = parse_gmsh(kPlane, "ring.msh", req);
  CHECK(m.dimension == 2);
  REQUIRE(m.nodes.size() == 6);
  CHECK(m.nodes[4].x() == 2.0);
  REQUIRE(m.cells.size() == 6);
  CHECK(m.cells[4].type == CellType::Quad4);
  CHECK(m.cells[4].tag == 5);
  CHECK(m.cells[5].nodes == std::vector<int>{1, 4, 5, 2});  // node indices, not tags
  REQUIRE(m.group("rim"));
  CHECK(m.group("rim")->cells == std::vector<int>{4, 5});
  CHECK(m.group("supports")->cells == std::vector<int>{0, 1});
  CHECK(m.group("flanks")->cells == std::vector<int>{2, 3});
  CHECK(m.group("outer") == nullptr);
}

TEST_CASE("a hexahedron and a tetrahedron are read in 3-D; inverted ones are refused",
          "[io][gmsh]") {
  const std::string hex = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 8 1 8
3 1 0 8
1
2
3
4
5
6
7
8
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
$EndNodes
$Elements
2 2 1 2
3 1 5 1
1 1 2 3 4 5 6 7 8
3 2 4 1
2 1 2 4 5
$EndElements
)";
  const SolidMesh m = parse_gmsh(hex, "box.msh");
  CHECK(m.dimension == 3);
  CHECK(m.cells[0].type == CellType::Hex8);
  CHECK(m.cells[1].type == CellType::Tet4);
  expect_error(replaced(hex, "1 1 2 3 4 5 6 7 8", "1 5 6 7 8 1 2 3 4"),
               line_of(hex, "1 1 2 3 4 5 6 7 8"),
               "volume 1: element 1 (8-node hexahedron) is inverted");
  expect_error(replaced(hex, "2 1 2 4 5", "2 1 4 2 5"), line_of(hex, "2 1 2 4 5"),
               "volume 2: element 2 (4-node tetrahedron) is inverted");
}

TEST_CASE("gmsh format defects are input errors naming the file and the line", "[io][gmsh]") {
  expect_error(replaced(kPlane, "4.1 0 8", "2.2 0 8"), 2, "MSH version 2.2 is not supported");
  expect_error(replaced(kPlane, "4.1 0 8", "4.1 1 8"), 2, "binary MSH is not supported");
  expect_error("$Nodes\n0 0 0 0\n$EndNodes\n", 1, "must start with $MeshFormat");
  expect_error(kPlane.substr(0, kPlane.find("$EndElements")), 0, "the file ends inside $Elements");
  expect_error(replaced(kPlane, "3 6 1 6", "3 7 1 7"), 0,
               "announces 7 elements, the blocks hold 6");
  expect_error(replaced(kPlane, "2 1 0\n$EndNodes", "2 1 0.5\n$EndNodes"), 0, "node 6 has z = 0.5");
  expect_error(replaced(kPlane, "\n2 2 5\n", "\n2 x 5\n"), line_of(kPlane, "\n2 2 5\n") + 1,
               "node tag 'x' is not an integer");
}

TEST_CASE("unsupported element types, unknown nodes and inverted elements are named",
          "[io][gmsh]") {
  expect_error(replaced(kPlane, "2 1 3 2", "2 1 7 2"), line_of(kPlane, "2 1 3 2"),
               "surface 1: element type 5-node pyramid is not supported");
  expect_error(replaced(kPlane, "6 2 5 6 3", "6 2 5 9 3"), line_of(kPlane, "6 2 5 6 3"),
               "surface 1: element 6 uses node 9, which $Nodes does not define");
  expect_error(replaced(kPlane, "6 2 5 6 3", "6 2 5 6"), line_of(kPlane, "6 2 5 6 3"),
               "element 6 (4-node quadrangle) lists 3 nodes, expected 4");
  expect_error(replaced(kPlane, "5 1 2 3 4", "5 1 4 3 2"), line_of(kPlane, "5 1 2 3 4"),
               "surface 1: element 5 (4-node quadrangle) is inverted");
}

TEST_CASE("missing, mis-dimensioned and empty physical groups are named", "[io][gmsh]") {
  GmshRequirements req;
  req.groups = {{"outer", 1}};
  expect_error(kPlane, 0, "physical group 'outer' (1-D) is missing; the file has 'supports'", req);
  req.groups = {{"rim", 1}};
  expect_error(kPlane, 0, "physical group 'rim' is 2-D, 1-D is needed", req);
  req.groups = {{"outer", 1}};
  expect_error(replaced(kPlane, "3\n1 20", "4\n1 40 \"outer\"\n1 20"), 0,
               "physical group 'outer' holds no elements", req);
  req = {};
  req.dimension = 3;
  expect_error(kPlane, 0, "a 3-D mesh is needed, the file's cells are 2-D", req);
}

TEST_CASE("an unreadable mesh file is an input error naming it", "[io][gmsh]") {
  try {
    io::read_gmsh("/nonexistent/ring.msh");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/ring.msh") != std::string::npos);
  }
}
