#include "model/solid_rim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace hygear {

namespace {

using FacetKey = std::array<int, 4>;  // sorted node indices, -1 padded (edges)

FacetKey facet_key(const std::vector<int>& nodes) {
  FacetKey k{-1, -1, -1, -1};
  const std::size_t n = std::min<std::size_t>(nodes.size(), 4);
  for (std::size_t i = 0; i < n; ++i) {  // insertion sort of at most four
    std::size_t j = i;
    for (; j > 0 && k[j - 1] > nodes[i]; --j) k[j] = k[j - 1];
    k[j] = nodes[i];
  }
  return k;
}

// The faces (3-D, gmsh hexahedron order) or edges (2-D) of a rim cell.
std::vector<std::vector<int>> cell_facets(const MeshCell& cell) {
  const std::vector<int>& n = cell.nodes;
  if (cell.type == CellType::Hex8)
    return {{n[0], n[1], n[2], n[3]}, {n[4], n[5], n[6], n[7]}, {n[0], n[1], n[5], n[4]},
            {n[1], n[2], n[6], n[5]}, {n[2], n[3], n[7], n[6]}, {n[3], n[0], n[4], n[7]}};
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back({n[i], n[(i + 1) % n.size()]});
  return out;
}

// A boundary facet (2-node line in 2-D, 4-node quadrangle in 3-D): its measure (length or
// area), the integral of each node's shape function over it, its (unnormalised) normal and
// its centre. A quadrangle by 2 x 2 Gauss on the bilinear map (exact for flat faces).
struct Facet {
  double measure = 0;
  std::vector<double> share;
  Vec3 normal = Vec3::Zero(), centre = Vec3::Zero();
};

Facet facet_geometry(const SolidMesh& mesh, const MeshCell& cell) {
  Facet f;
  const auto x = [&](int i) -> const Vec3& { return mesh.nodes[cell.nodes[i]]; };
  if (cell.type == CellType::Line2) {
    f.measure = (x(1) - x(0)).norm();
    f.share = {f.measure / 2, f.measure / 2};
    f.normal = Vec3(x(1).y() - x(0).y(), x(0).x() - x(1).x(), 0);
    f.centre = 0.5 * (x(0) + x(1));
    return f;
  }
  static constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};
  const double g = 1 / std::sqrt(3.0);
  f.share.assign(4, 0.0);
  for (const double xi : {-g, g})
    for (const double eta : {-g, g}) {
      Vec3 dxi = Vec3::Zero(), deta = Vec3::Zero();
      for (int i = 0; i < 4; ++i) {
        dxi += 0.25 * kXi[i] * (1 + eta * kEta[i]) * x(i);
        deta += 0.25 * kEta[i] * (1 + xi * kXi[i]) * x(i);
      }
      const Vec3 n = dxi.cross(deta);
      const double dA = n.norm();
      f.measure += dA, f.normal += n;
      for (int i = 0; i < 4; ++i) f.share[i] += 0.25 * (1 + xi * kXi[i]) * (1 + eta * kEta[i]) * dA;
    }
  for (int i = 0; i < 4; ++i) f.centre += f.share[i] / f.measure * x(i);
  return f;
}

const MeshCell& facet_cell(const SolidMesh& mesh, int c, const std::string& group) {
  const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
  const bool solid = mesh.dimension == 3;
  if (cell.type != (solid ? CellType::Quad4 : CellType::Line2))
    throw std::invalid_argument("group '" + group + "': element " + std::to_string(cell.tag) +
                                " is a " + cell_name(cell.type) + "; the rim's boundary needs " +
                                (solid ? "4-node quadrangles (with 8-node hexahedra)"
                                       : "2-node lines (with 4-node quadrangles)"));
  return cell;
}

BoundaryNodes boundary_nodes(const SolidRim& rim, const std::string& name) {
  BoundaryNodes out;
  const PhysicalGroup* g = rim.mesh.group(name);
  if (!g) return out;
  // 3-D: area per unit axial length, a length of circumference like the 2-D rim's.
  const double per = rim.is_3d() ? 1 / rim.thickness : 1.0;
  std::map<int, double> share;
  for (const int c : g->cells) {
    const MeshCell& cell = facet_cell(rim.mesh, c, name);
    const Facet f = facet_geometry(rim.mesh, cell);
    for (std::size_t i = 0; i < cell.nodes.size(); ++i) share[cell.nodes[i]] += per * f.share[i];
  }
  for (const auto& [node, length] : share) out.nodes.push_back(node), out.length.push_back(length);
  return out;
}

// Axial extent of a 3-D mesh, which must be centred on z = 0 (the ring body's mid-plane, where
// the contacts' pitch points lie).
double axial_extent(const SolidMesh& mesh) {
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : mesh.nodes) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  if (!(hi > lo)) throw std::invalid_argument("the 3-D mesh has no axial extent");
  if (std::abs(hi + lo) > 1e-6 * (hi - lo))
    throw std::invalid_argument(
        "the 3-D mesh spans z = " + std::to_string(lo) + " .. " + std::to_string(hi) +
        " m: centre it axially on the ring's mid-plane z = 0 (meshes/make_ring_mesh.py --dim 3 "
        "does)");
  return hi - lo;
}

// Trilinear hexahedron volume by 2 x 2 x 2 Gauss (exact: det J is of degree 2 per variable).
double hex_volume(const SolidMesh& mesh, const MeshCell& cell) {
  static constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
  static constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
  static constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
  const double g = 1 / std::sqrt(3.0);
  double v = 0;
  for (const double xi : {-g, g})
    for (const double eta : {-g, g})
      for (const double zeta : {-g, g}) {
        Mat3 J = Mat3::Zero();
        for (int i = 0; i < 8; ++i) {
          const Vec3& x = mesh.nodes[cell.nodes[i]];
          J.col(0) += 0.125 * kXi[i] * (1 + eta * kEta[i]) * (1 + zeta * kZeta[i]) * x;
          J.col(1) += 0.125 * kEta[i] * (1 + xi * kXi[i]) * (1 + zeta * kZeta[i]) * x;
          J.col(2) += 0.125 * kZeta[i] * (1 + xi * kXi[i]) * (1 + eta * kEta[i]) * x;
        }
        v += J.determinant();
      }
  return v;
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

double SolidRim::volume() const {
  if (!is_3d()) return area() * thickness;
  double v = 0;
  for (const int c : cells) v += hex_volume(mesh, mesh.cells[static_cast<std::size_t>(c)]);
  return v;
}

void prepare_solid_rim(SolidRim& rim) {
  const SolidMesh& mesh = rim.mesh;
  if (rim.is_3d()) rim.thickness = axial_extent(mesh);
  // The centroid of the rim cell on each flank facet: the outward normal points away from it.
  std::map<FacetKey, Vec3> inside;
  const PhysicalGroup* flanks = mesh.group("flanks");
  if (!flanks || flanks->cells.empty())
    throw std::invalid_argument("the mesh has no 'flanks' group for the planets to mesh on");
  for (const int c : flanks->cells)
    inside.emplace(facet_key(facet_cell(mesh, c, "flanks").nodes), Vec3(NAN, 0, 0));
  for (const int c : rim.cells) {
    const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
    Vec3 centre = Vec3::Zero();
    for (const int n : cell.nodes) centre += mesh.nodes[n] / static_cast<double>(cell.nodes.size());
    for (const std::vector<int>& facet : cell_facets(cell)) {
      auto it = inside.find(facet_key(facet));
      if (it != inside.end()) it->second = centre;
    }
  }
  // One patch per flank curve or surface (gmsh entity).
  struct Accumulator {
    std::map<int, double> share;
    double facing = 0, measure = 0;
  };
  std::map<int, Accumulator> entities;
  for (const int c : flanks->cells) {
    const MeshCell& cell = mesh.cells[static_cast<std::size_t>(c)];
    const Vec3 centre = inside.at(facet_key(cell.nodes));
    if (std::isnan(centre.x()))
      throw std::invalid_argument("flank element " + std::to_string(cell.tag) + " is not " +
                                  (rim.is_3d() ? "a face" : "an edge") + " of the rim's cells");
    const Facet f = facet_geometry(mesh, cell);
    Vec3 normal = f.normal.normalized();
    if (normal.dot(f.centre - centre) < 0) normal = -normal;
    const double t = polar_angle(f.centre);
    Accumulator& acc = entities[cell.entity];
    acc.facing += normal.dot(Vec3(-std::sin(t), std::cos(t), 0)) * f.measure;
    acc.measure += f.measure;
    for (std::size_t i = 0; i < cell.nodes.size(); ++i) acc.share[cell.nodes[i]] += f.share[i];
  }
  rim.flanks[0].clear(), rim.flanks[1].clear();
  for (const auto& [entity, acc] : entities) {
    FlankPatch p;
    p.side = acc.facing > 0 ? 1 : -1;
    Vec3 mean = Vec3::Zero();
    for (const auto& [node, share] : acc.share) {
      p.nodes.push_back(node);
      p.weights.push_back(share / acc.measure);
      mean += share / acc.measure * mesh.nodes[node].normalized();
    }
    p.theta = polar_angle(mean);
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      p.centre += p.weights[i] * mesh.nodes[p.nodes[i]];
    Mat3 J = Mat3::Zero();
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const Vec3 r = mesh.nodes[p.nodes[i]] - p.centre;
      p.spread += p.weights[i] * r.squaredNorm();
      J += p.weights[i] * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    if (rim.is_3d()) {
      // A flank surface spans the profile and the face: J is positive definite.
      const Eigen::LDLT<Mat3> ldlt(J);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * J.trace()))
        throw std::invalid_argument("flank surface " + std::to_string(entity) +
                                    " is degenerate (its nodes lie on a line)");
      p.spread_inverse = J.inverse();
    }
    rim.flanks[p.side > 0 ? 1 : 0].push_back(std::move(p));
  }
  for (auto& side : rim.flanks)
    std::sort(side.begin(), side.end(),
              [](const FlankPatch& x, const FlankPatch& y) { return x.theta < y.theta; });
  const char* what = rim.is_3d() ? "surfaces" : "curves";
  if (rim.flanks[0].empty() || rim.flanks[0].size() != rim.flanks[1].size())
    throw std::invalid_argument("the 'flanks' group has " + std::to_string(rim.flanks[1].size()) +
                                " flank " + what + " facing counter-clockwise and " +
                                std::to_string(rim.flanks[0].size()) +
                                " facing clockwise: give both flanks of every tooth space, "
                                "one " +
                                std::string(rim.is_3d() ? "surface" : "curve") + " per flank");
  rim.outer = boundary_nodes(rim, "outer");
  rim.supports = boundary_nodes(rim, "supports");
  rim.outer_radius = 0;
  for (const int n : rim.outer.nodes)
    rim.outer_radius +=
        mesh.nodes[n].head<2>().norm() / static_cast<double>(rim.outer.nodes.size());
}

}  // namespace hygear
