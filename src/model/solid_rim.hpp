#pragma once
// A ring gear's rim as a finite-element mesh of the toothed ring (issue 10), read from a gmsh
// file (io/gmsh_reader.hpp): the alternative to the beam rim of ring_fe.hpp for a flexible ring.
// Either 2-D plane stress (quadrangles in the x-y plane, the face width as thickness; 2 DOFs
// per node) or a 3-D solid (hexahedra, axially centred on the ring's mid-plane z = 0; 3 DOFs
// per node). The mesh's nodes carry (x, y, z) in the fixed frame [m]; the teeth are part of the
// mesh (no added mass). A planet meshes on the tooth flanks: the flank curves (2-D) or surfaces
// (3-D) of the mesh become flank patches, each with consistent weights over its nodes
// (doc/theory.md §14, "Solid rims"), from which the contact row of a moving mesh is
// interpolated (assembly/solid_rim_elements.hpp). SI units.
#include <cmath>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/solid_mesh.hpp"

namespace hygear {

/// Angle of x about the z axis in [0, 2 pi) [rad].
inline double polar_angle(const Vec3& x) {
  const double a = std::atan2(x.y(), x.x());
  return a < 0 ? a + 2 * kPi : a;
}

/// One tooth flank of the mesh (a curve or surface of the `flanks` group): its nodes with the
/// weights of a uniform load over the flank (the integral of the shape functions, summing to 1),
/// its angle (weight-averaged node direction) and its side: the sign of the flank's outward
/// normal (out of the material) along e_theta, +1 facing counter-clockwise. The patch moves at a
/// point c as the weighted rigid-body fit of its nodes (RBE3-like, exact for a rigid rim):
/// 2-D about z with the polar spread J = sum w_i |x_i - x_f|^2, 3-D with the 3 x 3 spread
/// J = sum w_i (|r_i|^2 I - r_i r_i^T), r_i = x_i - x_f.
struct FlankPatch {
  double theta = 0;  ///< [rad], in [0, 2 pi)
  int side = 0;      ///< +1 / -1
  std::vector<int> nodes;
  std::vector<double> weights;
  Vec3 centre = Vec3::Zero();          ///< x_f = sum w_i x_i [m]
  double spread = 0;                   ///< sum w_i |x_i - centre|^2 [m^2]
  Mat3 spread_inverse = Mat3::Zero();  ///< 3-D: J^-1 [1/m^2]
};

/// Nodes of a boundary group with the share of the group's length each carries (consistent
/// weights of a uniform load; they sum to the group's length [m]). On a 3-D mesh the share is
/// the node's area over the mesh's axial extent, so that a load per unit circumference [N/m^2]
/// means the same on every rim.
struct BoundaryNodes {
  std::vector<int> nodes;
  std::vector<double> length;  ///< [m]
};

struct SolidRim {
  SolidMesh mesh;
  double youngs_modulus = 0;  ///< [Pa]
  double poisson_ratio = 0;   ///< [-]
  double density = 0;         ///< [kg/m^3]
  /// The face width: out of plane (2-D) or the mesh's axial extent (3-D) [m].
  double thickness = 0;
  std::vector<int> cells;  ///< the `rim` group's quadrangles (2-D) or hexahedra (3-D)
  /// Flank patches of each side, sorted by angle: [0] side -1, [1] side +1.
  std::vector<FlankPatch> flanks[2];
  BoundaryNodes outer;      ///< the `outer` group (foundation)
  BoundaryNodes supports;   ///< the `supports` group (may be empty)
  double outer_radius = 0;  ///< mean radius of the outer nodes [m]

  /// 2 (plane stress) or 3 (solid): DOFs per node, x, y (, z).
  int dimension() const { return mesh.dimension == 3 ? 3 : 2; }
  bool is_3d() const { return mesh.dimension == 3; }
  int dof_count() const { return dimension() * static_cast<int>(mesh.nodes.size()); }
  double area() const;    ///< 2-D: of the rim's cells (teeth included) [m^2]
  double volume() const;  ///< of the rim's cells (2-D: area times thickness) [m^3]
  double mass() const { return density * volume(); }  ///< [kg]
  /// Patches of the side facing +1 / -1.
  const std::vector<FlankPatch>& side(int s) const { return flanks[s > 0 ? 1 : 0]; }
};

/// Builds the flank patches, boundary weights, outer radius and (3-D) thickness of rim (its
/// mesh, cells read). Throws std::invalid_argument naming what is wrong (no flank facing a side,
/// a flank not on the boundary of the rim's cells, patches of one side not matching the other's
/// count, a 3-D mesh not centred axially on z = 0).
void prepare_solid_rim(SolidRim& rim);

}  // namespace hygear
