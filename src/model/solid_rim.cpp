#include "model/solid_rim.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace hygear {

namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

const MeshCell& line_cell(const SolidMesh& mesh, int c, const std::string& group) {
  const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
  if (cell.type != CellType::Line2)
    throw std::invalid_argument(
        "group '" + group + "': element " + std::to_string(cell.tag) + " is a " +
        cell_name(cell.type) + "; the rim's boundary needs 2-node lines (with 4-node quadrangles)");
  return cell;
}

BoundaryNodes boundary_nodes(const SolidMesh& mesh, const std::string& name) {
  BoundaryNodes out;
  const PhysicalGroup* g = mesh.group(name);
  if (!g) return out;
  std::map<int, double> share;
  for (const int c : g->cells) {
    const MeshCell& cell = line_cell(mesh, c, name);
    const double L = (mesh.nodes[cell.nodes[1]] - mesh.nodes[cell.nodes[0]]).norm();
    share[cell.nodes[0]] += L / 2, share[cell.nodes[1]] += L / 2;
  }
  for (const auto& [node, length] : share) out.nodes.push_back(node), out.length.push_back(length);
  return out;
}

}  // namespace

double SolidRim::area() const {
  double a = 0;
  for (const int c : cells) {
    const std::vector<int>& n = mesh.cells[static_cast<std::size_t>(c)].nodes;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Vec3 &p = mesh.nodes[n[i]], &q = mesh.nodes[n[(i + 1) % n.size()]];
      a += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
  }
  return a;
}

void prepare_solid_rim(SolidRim& rim) {
  const SolidMesh& mesh = rim.mesh;
  // The centroid of the rim cell on each flank edge: the outward normal points away from it.
  std::unordered_map<std::uint64_t, Vec3> inside;
  const PhysicalGroup* flanks = mesh.group("flanks");
  if (!flanks || flanks->cells.empty())
    throw std::invalid_argument("the mesh has no 'flanks' group for the planets to mesh on");
  for (const int c : flanks->cells) {
    const MeshCell& cell = line_cell(mesh, c, "flanks");
    inside.emplace(edge_key(cell.nodes[0], cell.nodes[1]), Vec3(NAN, 0, 0));
  }
  for (const int c : rim.cells) {
    const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
    Vec3 centre = Vec3::Zero();
    for (const int n : cell.nodes) centre += mesh.nodes[n] / static_cast<double>(cell.nodes.size());
    for (std::size_t i = 0; i < cell.nodes.size(); ++i) {
      auto it = inside.find(edge_key(cell.nodes[i], cell.nodes[(i + 1) % cell.nodes.size()]));
      if (it != inside.end()) it->second = centre;
    }
  }
  // One patch per flank curve (gmsh entity).
  struct Accumulator {
    std::map<int, double> share;
    double facing = 0, length = 0;
  };
  std::map<int, Accumulator> curves;
  for (const int c : flanks->cells) {
    const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
    const Vec3 &a = mesh.nodes[cell.nodes[0]], &b = mesh.nodes[cell.nodes[1]];
    const Vec3 centre = inside.at(edge_key(cell.nodes[0], cell.nodes[1]));
    if (std::isnan(centre.x()))
      throw std::invalid_argument("flank element " + std::to_string(cell.tag) +
                                  " is not an edge of the rim's cells");
    const double L = (b - a).norm();
    const Vec3 mid = 0.5 * (a + b);
    Vec3 normal(b.y() - a.y(), a.x() - b.x(), 0);
    if (normal.dot(mid - centre) < 0) normal = -normal;
    const double t = polar_angle(mid);
    Accumulator& acc = curves[cell.entity];
    acc.facing += normal.normalized().dot(Vec3(-std::sin(t), std::cos(t), 0)) * L;
    acc.length += L;
    acc.share[cell.nodes[0]] += L / 2, acc.share[cell.nodes[1]] += L / 2;
  }
  rim.flanks[0].clear(), rim.flanks[1].clear();
  for (const auto& [entity, acc] : curves) {
    FlankPatch p;
    p.side = acc.facing > 0 ? 1 : -1;
    Vec3 mean = Vec3::Zero();
    for (const auto& [node, share] : acc.share) {
      p.nodes.push_back(node);
      p.weights.push_back(share / acc.length);
      mean += share / acc.length * mesh.nodes[node].normalized();
    }
    p.theta = polar_angle(mean);
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      p.centre += p.weights[i] * mesh.nodes[p.nodes[i]];
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      p.spread += p.weights[i] * (mesh.nodes[p.nodes[i]] - p.centre).squaredNorm();
    rim.flanks[p.side > 0 ? 1 : 0].push_back(std::move(p));
  }
  for (auto& side : rim.flanks)
    std::sort(side.begin(), side.end(),
              [](const FlankPatch& x, const FlankPatch& y) { return x.theta < y.theta; });
  if (rim.flanks[0].empty() || rim.flanks[0].size() != rim.flanks[1].size())
    throw std::invalid_argument("the 'flanks' group has " + std::to_string(rim.flanks[1].size()) +
                                " flank curves facing counter-clockwise and " +
                                std::to_string(rim.flanks[0].size()) +
                                " facing clockwise: give both flanks of every tooth space, "
                                "one curve per flank");
  rim.outer = boundary_nodes(mesh, "outer");
  rim.supports = boundary_nodes(mesh, "supports");
  rim.outer_radius = 0;
  for (const int n : rim.outer.nodes)
    rim.outer_radius +=
        mesh.nodes[n].head<2>().norm() / static_cast<double>(rim.outer.nodes.size());
}

}  // namespace hygear
