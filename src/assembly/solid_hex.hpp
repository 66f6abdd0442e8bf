#pragma once
// The eight-node hexahedron with incompatible modes (Wilson's nine bubble modes 1 - xi^2,
// 1 - eta^2, 1 - zeta^2 per displacement, derivatives from the centre Jacobian scaled by
// det J0 / det J as in Taylor, Beresford & Wilson 1976, condensed out): the 3-D counterpart of
// plane_stress.hpp for solid ring meshes, free of shear locking in bending. Isotropic linear
// elasticity, 2 x 2 x 2 Gauss, consistent mass. gmsh node order. SI units.
#include <vector>

#include "assembly/cell_assembly.hpp"
#include "core/types.hpp"
#include "model/solid_mesh.hpp"

namespace hygear {

struct SolidMaterial {
  double youngs_modulus = 0;  ///< [Pa]
  double poisson_ratio = 0;   ///< [-]
  double density = 0;         ///< [kg/m^3]
};

using Mat24 = Eigen::Matrix<double, 24, 24>;

struct HexMatrices {
  Mat24 K, M;  ///< DOFs (x1, y1, z1, ..., x8, y8, z8)
};

/// The element of corners x (gmsh order: bottom face counter-clockwise seen from +zeta, then
/// the top face) [m].
HexMatrices solid_hex(const Eigen::Matrix<double, 8, 3>& x, const SolidMaterial& material);

/// Strain and stress at the element's centre for its corner displacements u (x1, y1, z1, ...):
/// the trilinear part alone, the incompatible modes' derivatives vanishing there. Voigt order
/// xx, yy, zz, xy, yz, zx, engineering shear strains.
struct SolidPoint {
  Eigen::Matrix<double, 6, 1> strain;  ///< [-]
  Eigen::Matrix<double, 6, 1> stress;  ///< [Pa]
};
SolidPoint solid_hex_centre(const Eigen::Matrix<double, 8, 3>& x, const SolidMaterial& material,
                            const Eigen::Matrix<double, 24, 1>& u);

/// Von Mises stress of a Voigt stress (xx, yy, zz, xy, yz, zx) [Pa].
double von_mises(const Eigen::Matrix<double, 6, 1>& stress);

/// K and M of the given cells of a 3-D mesh (8-node hexahedra; others are refused with
/// std::invalid_argument naming the cell); node i's DOFs 3 i + (0, 1, 2).
SolidMatrices solid_matrices(const SolidMesh& mesh, const std::vector<int>& cells,
                             const SolidMaterial& material);

}  // namespace hygear
