#include "io/gmsh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <unordered_map>

#include "core/errors.hpp"
#include "io/input_file.hpp"

namespace hygear::io {

namespace {

const char* kEntityKind[4] = {"point", "curve", "surface", "volume"};

// gmsh element type numbers (the MSH format's table) of the supported cell types.
bool cell_type_of(int gmsh_type, CellType& t) {
  static const std::map<int, CellType> types = {
      {1, CellType::Line2},  {2, CellType::Tri3},  {3, CellType::Quad4}, {4, CellType::Tet4},
      {5, CellType::Hex8},   {8, CellType::Line3}, {9, CellType::Tri6},  {11, CellType::Tet10},
      {15, CellType::Point}, {16, CellType::Quad8}};
  const auto it = types.find(gmsh_type);
  if (it == types.end()) return false;
  t = it->second;
  return true;
}

std::string unsupported_name(int gmsh_type) {
  static const std::map<int, std::string> names = {
      {6, "6-node prism"},        {7, "5-node pyramid"}, {10, "9-node quadrangle"},
      {12, "27-node hexahedron"}, {13, "18-node prism"}, {14, "14-node pyramid"},
      {17, "20-node hexahedron"}, {18, "15-node prism"}, {19, "13-node pyramid"}};
  const auto it = names.find(gmsh_type);
  return it != names.end() ? it->second : "type " + std::to_string(gmsh_type);
}

class Reader {
 public:
  Reader(const std::string& text, std::string path) : path_(std::move(path)) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_, current_, section_, what);
  }

  /// Only blank lines (or nothing) left.
  bool at_end() const {
    for (std::size_t i = pos_; i < lines_.size(); ++i)
      if (lines_[i].find_first_not_of(" \t") != std::string::npos) return false;
    return true;
  }
  int line_number() const { return current_; }

  /// The next line's tokens (blank lines skipped).
  std::vector<std::string> next() {
    while (pos_ < lines_.size()) {
      current_ = static_cast<int>(++pos_);
      std::vector<std::string> tokens;
      std::istringstream s(lines_[pos_ - 1]);
      std::string tok;
      while (s >> tok) tokens.push_back(tok);
      if (!tokens.empty()) return tokens;
    }
    fail("the file ends inside " + (section_.empty() ? std::string("the mesh") : section_) +
         " (truncated?)");
  }
  /// The raw text of the line just read.
  const std::string& raw() const { return lines_[static_cast<std::size_t>(current_ - 1)]; }

  void enter(const std::string& section) { section_ = section; }

  long integer(const std::vector<std::string>& t, std::size_t i, const char* what) {
    if (i >= t.size()) fail(std::string("missing ") + what);
    char* end = nullptr;
    const long v = std::strtol(t[i].c_str(), &end, 10);
    if (end == t[i].c_str() || *end != '\0')
      fail(std::string(what) + " '" + t[i] + "' is not an integer");
    return v;
  }
  double real(const std::vector<std::string>& t, std::size_t i, const char* what) {
    if (i >= t.size()) fail(std::string("missing ") + what);
    char* end = nullptr;
    const double v = std::strtod(t[i].c_str(), &end);
    if (end == t[i].c_str() || *end != '\0' || !std::isfinite(v))
      fail(std::string(what) + " '" + t[i] + "' is not a finite number");
    return v;
  }

 private:
  std::string path_;
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
  int current_ = 0;
  std::string section_;
};

struct Entity {
  std::vector<int> physical;
};

void expect_end(Reader& r, const std::string& name) {
  const std::vector<std::string> t = r.next();
  if (t[0] != "$End" + name) r.fail("expected $End" + name + ", found '" + t[0] + "'");
}

void read_format(Reader& r) {
  const std::vector<std::string> t = r.next();
  if (t.size() < 3) r.fail("expected 'version file-type data-size'");
  if (t[0] != "4.1")
    r.fail("MSH version " + t[0] +
           " is not supported: save as 4.1 (gmsh -format msh41, or "
           "Mesh.MshFileVersion = 4.1)");
  if (t[1] != "0") r.fail("binary MSH is not supported: save as ASCII (Mesh.Binary = 0)");
  if (t[2] != "8") r.fail("data size " + t[2] + " is not supported (expected 8)");
  expect_end(r, "MeshFormat");
}

void read_physical_names(Reader& r, std::vector<PhysicalGroup>& groups) {
  const long n = r.integer(r.next(), 0, "number of physical names");
  for (long i = 0; i < n; ++i) {
    const std::vector<std::string> t = r.next();
    PhysicalGroup g;
    g.dim = static_cast<int>(r.integer(t, 0, "physical dimension"));
    g.tag = static_cast<int>(r.integer(t, 1, "physical tag"));
    const std::string& raw = r.raw();
    const std::size_t a = raw.find('"'), b = raw.rfind('"');
    if (a == std::string::npos || b == a) r.fail("physical name must be in double quotes");
    g.name = raw.substr(a + 1, b - a - 1);
    if (g.dim < 0 || g.dim > 3) r.fail("physical group '" + g.name + "' has dimension " + t[0]);
    groups.push_back(g);
  }
  expect_end(r, "PhysicalNames");
}

void read_entities(Reader& r, std::map<std::pair<int, int>, Entity>& entities) {
  const std::vector<std::string> head = r.next();
  long count[4];
  for (int d = 0; d < 4; ++d)
    count[d] = r.integer(head, static_cast<std::size_t>(d), "entity count");
  for (int d = 0; d < 4; ++d)
    for (long i = 0; i < count[d]; ++i) {
      const std::vector<std::string> t = r.next();
      const int tag = static_cast<int>(r.integer(t, 0, "entity tag"));
      const std::size_t at = d == 0 ? 4 : 7;  // point: x y z; others: bounding box
      const long np = r.integer(t, at, "number of physical tags");
      if (np < 0 || at + 1 + static_cast<std::size_t>(np) > t.size())
        r.fail(std::string(kEntityKind[d]) + " " + std::to_string(tag) + ": physical tags missing");
      Entity e;
      for (long k = 0; k < np; ++k)
        e.physical.push_back(std::abs(
            static_cast<int>(r.integer(t, at + 1 + static_cast<std::size_t>(k), "physical tag"))));
      entities[{d, tag}] = e;
    }
  expect_end(r, "Entities");
}

void read_nodes(Reader& r, SolidMesh& mesh, std::unordered_map<long, int>& index) {
  const std::vector<std::string> head = r.next();
  const long blocks = r.integer(head, 0, "number of entity blocks");
  const long total = r.integer(head, 1, "number of nodes");
  if (blocks < 0 || total < 0) r.fail("negative counts");
  mesh.nodes.reserve(static_cast<std::size_t>(total));
  for (long b = 0; b < blocks; ++b) {
    const std::vector<std::string> t = r.next();
    const long dim = r.integer(t, 0, "entity dimension");
    const long parametric = r.integer(t, 2, "parametric flag");
    const long n = r.integer(t, 3, "number of nodes in the block");
    std::vector<long> tags;
    for (long i = 0; i < n; ++i) tags.push_back(r.integer(r.next(), 0, "node tag"));
    for (long i = 0; i < n; ++i) {
      const std::vector<std::string> c = r.next();
      const Vec3 x(r.real(c, 0, "x"), r.real(c, 1, "y"), r.real(c, 2, "z"));
      if (parametric != 0 && c.size() < 3 + static_cast<std::size_t>(dim))
        r.fail("parametric coordinates missing");
      if (!index.emplace(tags[static_cast<std::size_t>(i)], static_cast<int>(mesh.nodes.size()))
               .second)
        r.fail("node " + std::to_string(tags[static_cast<std::size_t>(i)]) + " is defined twice");
      mesh.node_tags.push_back(static_cast<int>(tags[static_cast<std::size_t>(i)]));
      mesh.nodes.push_back(x);
    }
  }
  if (static_cast<long>(mesh.nodes.size()) != total)
    r.fail("the header announces " + std::to_string(total) + " nodes, the blocks hold " +
           std::to_string(mesh.nodes.size()));
  expect_end(r, "Nodes");
}

void read_elements(Reader& r, SolidMesh& mesh, const std::unordered_map<long, int>& index,
                   std::vector<int>& cell_lines) {
  const std::vector<std::string> head = r.next();
  const long blocks = r.integer(head, 0, "number of entity blocks");
  const long total = r.integer(head, 1, "number of elements");
  long read = 0;
  for (long b = 0; b < blocks; ++b) {
    const std::vector<std::string> t = r.next();
    const int dim = static_cast<int>(r.integer(t, 0, "entity dimension"));
    const int entity = static_cast<int>(r.integer(t, 1, "entity tag"));
    const int type = static_cast<int>(r.integer(t, 2, "element type"));
    const long n = r.integer(t, 3, "number of elements in the block");
    const std::string where = std::string(dim >= 0 && dim <= 3 ? kEntityKind[dim] : "entity") +
                              " " + std::to_string(entity);
    CellType ct;
    if (!cell_type_of(type, ct))
      r.fail(where + ": element type " + unsupported_name(type) +
             " is not supported (points, 2- and 3-node lines, 3- and 6-node triangles, 4- and "
             "8-node quadrangles, 4- and 10-node tetrahedra, 8-node hexahedra)");
    if (cell_dimension(ct) != dim)
      r.fail(where + ": a " + cell_name(ct) + " on an entity of dimension " + std::to_string(dim));
    for (long i = 0; i < n; ++i, ++read) {
      const std::vector<std::string> e = r.next();
      MeshCell c;
      c.type = ct;
      c.tag = static_cast<int>(r.integer(e, 0, "element tag"));
      c.entity_dim = dim, c.entity = entity;
      const int nn = cell_node_count(ct);
      if (static_cast<int>(e.size()) != 1 + nn)
        r.fail(where + ": element " + std::to_string(c.tag) + " (" + cell_name(ct) + ") lists " +
               std::to_string(e.size() - 1) + " nodes, expected " + std::to_string(nn));
      for (int k = 0; k < nn; ++k) {
        const long tag = r.integer(e, static_cast<std::size_t>(1 + k), "node tag");
        const auto it = index.find(tag);
        if (it == index.end())
          r.fail(where + ": element " + std::to_string(c.tag) + " uses node " +
                 std::to_string(tag) + ", which $Nodes does not define");
        c.nodes.push_back(it->second);
      }
      mesh.cells.push_back(std::move(c));
      cell_lines.push_back(r.line_number());
    }
  }
  if (read != total)
    r.fail("the header announces " + std::to_string(total) + " elements, the blocks hold " +
           std::to_string(read));
  expect_end(r, "Elements");
}

// Orientation: signed area (2-D, in the x-y plane) or the Jacobian at every corner (3-D).
bool inverted(const SolidMesh& m, const MeshCell& c) {
  auto p = [&](int k) {
    return m.nodes[static_cast<std::size_t>(c.nodes[static_cast<std::size_t>(k)])];
  };
  auto cross_z = [](const Vec3& a, const Vec3& b) { return a.x() * b.y() - a.y() * b.x(); };
  switch (c.type) {
    case CellType::Tri3:
    case CellType::Tri6:
      return !(cross_z(p(1) - p(0), p(2) - p(0)) > 0);
    case CellType::Quad4:
    case CellType::Quad8:
      for (int i = 0; i < 4; ++i)
        if (!(cross_z(p((i + 1) % 4) - p(i), p((i + 3) % 4) - p(i)) > 0)) return true;
      return false;
    case CellType::Tet4:
    case CellType::Tet10:
      return !((p(1) - p(0)).cross(p(2) - p(0)).dot(p(3) - p(0)) > 0);
    case CellType::Hex8: {
      static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                   {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
      for (int i = 0; i < 8; ++i)
        if (!((p(nb[i][0]) - p(i)).cross(p(nb[i][1]) - p(i)).dot(p(nb[i][2]) - p(i)) > 0))
          return true;
      return false;
    }
    default:
      return false;
  }
}

}  // namespace

SolidMesh parse_gmsh(const std::string& text, const std::string& path,
                     const GmshRequirements& req) {
  Reader r(text, path);
  SolidMesh mesh;
  mesh.file = path;
  std::map<std::pair<int, int>, Entity> entities;
  std::unordered_map<long, int> index;
  std::vector<int> cell_lines;
  bool format = false, nodes = false, elements = false, have_entities = false;
  while (!r.at_end()) {
    const std::vector<std::string> t = r.next();
    const std::string& s = t[0];
    if (s.empty() || s[0] != '$')
      r.fail("expected a section ($MeshFormat, $Nodes, ...), found '" + s + "'");
    const std::string name = s.substr(1);
    r.enter(s);
    if (!format && name != "MeshFormat") r.fail("the file must start with $MeshFormat");
    if (name == "MeshFormat") {
      read_format(r), format = true;
    } else if (name == "PhysicalNames") {
      read_physical_names(r, mesh.groups);
    } else if (name == "Entities") {
      read_entities(r, entities), have_entities = true;
    } else if (name == "Nodes") {
      read_nodes(r, mesh, index), nodes = true;
    } else if (name == "Elements") {
      if (!nodes) r.fail("$Elements before $Nodes");
      read_elements(r, mesh, index, cell_lines), elements = true;
    } else {  // other sections ($Periodic, $NodeData, ...): skipped
      std::vector<std::string> u;
      do u = r.next();
      while (u[0] != "$End" + name);
    }
    r.enter("");
  }
  if (!format) throw InputError(path, 0, "", "not a gmsh file (no $MeshFormat)");
  if (!nodes || !elements)
    throw InputError(path, r.line_number(), "",
                     std::string("no ") + (nodes ? "$Elements" : "$Nodes") + " section");
  for (const MeshCell& c : mesh.cells)
    mesh.dimension = std::max(mesh.dimension, cell_dimension(c.type));
  if (req.dimension != 0 && mesh.dimension != req.dimension)
    throw InputError(path, 0, "",
                     "a " + std::to_string(req.dimension) +
                         "-D mesh is needed, the file's cells are " +
                         std::to_string(mesh.dimension) + "-D");
  if (mesh.dimension == 2)
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
      if (std::abs(mesh.nodes[i].z()) > 1e-9 * (1 + mesh.nodes[i].head<2>().norm()))
        throw InputError(path, 0, "$Nodes",
                         "node " + std::to_string(mesh.node_tags[i]) +
                             " has z = " + std::to_string(mesh.nodes[i].z()) +
                             ": a 2-D mesh must lie in the x-y plane (z = 0)");
  for (std::size_t i = 0; i < mesh.cells.size(); ++i) {
    const MeshCell& c = mesh.cells[i];
    if (cell_dimension(c.type) == mesh.dimension && inverted(mesh, c))
      throw InputError(path, cell_lines[i], "$Elements",
                       std::string(kEntityKind[c.entity_dim]) + " " + std::to_string(c.entity) +
                           ": element " + std::to_string(c.tag) + " (" + cell_name(c.type) +
                           ") is inverted or degenerate (" +
                           (mesh.dimension == 2 ? "clockwise in the x-y plane: reverse the "
                                                  "surface's orientation"
                                                : "non-positive Jacobian at a corner") +
                           ")");
  }
  // Physical groups: the cells of the entities that carry each group's tag.
  if (!mesh.groups.empty() && !have_entities)
    throw InputError(path, 0, "$Entities", "physical groups need the $Entities section");
  for (PhysicalGroup& g : mesh.groups)
    for (std::size_t i = 0; i < mesh.cells.size(); ++i) {
      const MeshCell& c = mesh.cells[i];
      if (c.entity_dim != g.dim) continue;
      const auto it = entities.find({c.entity_dim, c.entity});
      if (it == entities.end()) continue;
      for (int tag : it->second.physical)
        if (tag == g.tag) g.cells.push_back(static_cast<int>(i));
    }
  for (const auto& [name, dim] : req.groups) {
    const PhysicalGroup* g = mesh.group(name);
    std::string known;
    for (const PhysicalGroup& h : mesh.groups)
      known += (known.empty() ? "" : ", ") + ("'" + h.name + "' (" + std::to_string(h.dim) + "-D)");
    if (!g)
      throw InputError(path, 0, "$PhysicalNames",
                       "physical group '" + name + "' (" + std::to_string(dim) + "-D) is missing" +
                           (known.empty() ? " (the file names none)" : "; the file has " + known));
    if (g->dim != dim)
      throw InputError(path, 0, "$PhysicalNames",
                       "physical group '" + name + "' is " + std::to_string(g->dim) + "-D, " +
                           std::to_string(dim) + "-D is needed");
    if (g->cells.empty())
      throw InputError(path, 0, "$PhysicalNames",
                       "physical group '" + name + "' holds no elements");
  }
  return mesh;
}

SolidMesh read_gmsh(const std::string& path, const GmshRequirements& requirements) {
  return parse_gmsh(read_input_file(path, "mesh file"), path, requirements);
}

}  // namespace hygear::io
