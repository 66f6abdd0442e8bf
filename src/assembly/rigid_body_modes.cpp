#include "assembly/rigid_body_modes.hpp"

#include <cmath>

#include "assembly/ring_beam.hpp"

namespace hygear {

namespace {

// Column c of the rigid motion at point p: translation (c < 3) or rotation about axis c - 3.
Vec3 motion_at(int c, const Vec3& p) {
  if (c < 3) return Vec3::Unit(c);
  return Vec3::Unit(c - 3).cross(p);
}

}  // namespace

Mat rigid_body_modes(const Model& model, const DofMap& dofs) {
  const int n = dofs.size();
  Mat modes = Mat::Zero(n, 6);
  // Rigid bodies (their centres at the origin in-plane, as the lumped model's frames): the
  // translation and rotation axes they carry.
  for (int i = 0; i < dofs.lumped_size(); ++i) {
    const int a = static_cast<int>(dofs.axis_of(i));
    const Vec3 centre(0, 0, model.bodies[dofs.body_of(i)].axial_position);
    for (int c = 0; c < 6; ++c)
      modes(i, c) = a < 3 ? motion_at(c, centre)(a) : (c == a ? 1.0 : 0.0);
  }
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r) {
    const FlexibleRing& ring = model.flexible_rings[r];
    if (ring.reduced()) continue;
    const int first = dofs.ring_first(static_cast<int>(r));
    if (ring.solid) {  // x, y (, z) of every mesh node
      const int d = ring.solid->dimension();
      const auto& nodes = ring.solid->mesh.nodes;
      for (std::size_t j = 0; j < nodes.size(); ++j)
        for (int c = 0; c < 6; ++c) {
          const Vec3 u = motion_at(c, nodes[j]);
          for (int a = 0; a < d; ++a) modes(first + d * static_cast<int>(j) + a, c) = u(a);
        }
      continue;
    }
    // Beam rim: node j on the circle at phi_j; w radial, u tangential, psi the in-plane
    // rotation (ring_fe.hpp).
    const RingMesh& mesh = ring.mesh;
    for (int j = 0; j < mesh.elements; ++j) {
      const double phi = ring_node_angle(mesh, j);
      const Vec3 p(mesh.radius * std::cos(phi), mesh.radius * std::sin(phi), 0);
      const Vec3 er(std::cos(phi), std::sin(phi), 0), et(-std::sin(phi), std::cos(phi), 0);
      for (int c = 0; c < 6; ++c) {
        const Vec3 u = motion_at(c, p);
        modes(first + 3 * j, c) = u.dot(er);
        modes(first + 3 * j + 1, c) = u.dot(et);
        modes(first + 3 * j + 2, c) = c == 5 ? 1.0 : 0.0;
      }
    }
  }
  // Keep the columns the DOF set can carry.
  std::vector<int> keep;
  for (int c = 0; c < 6; ++c)
    if (modes.col(c).squaredNorm() > 0) keep.push_back(c);
  Mat kept(n, static_cast<int>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) kept.col(static_cast<int>(k)) = modes.col(keep[k]);
  return kept;
}

int node_block_size(const Model& model, const DofMap& dofs) {
  if (dofs.size() % 3 != 0) return 1;
  bool any_solid = false;
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r) {
    const FlexibleRing& ring = model.flexible_rings[r];
    if (ring.reduced()) continue;
    if (!ring.is_3d() || dofs.ring_first(static_cast<int>(r)) % 3 != 0) return 1;
    any_solid = true;
  }
  return any_solid ? 3 : 1;
}

}  // namespace hygear
