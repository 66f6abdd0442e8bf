#pragma once
// Plane-stress solid elements for 2-D meshes of the ring (model/solid_mesh.hpp): the four-node
// quadrilateral with Wilson's incompatible bending modes in Taylor's form (QM6: Taylor,
// Beresford & Wilson, Int. J. Numer. Meth. Engng 10 (1976) 1211), so that rims a few elements
// thick bend without shear locking; the incompatible modes' derivatives use the Jacobian at the
// element centre, scaled by det J0 / det J, which passes the patch test on distorted elements.
// Stiffness by 2 x 2 Gauss, the four internal modes condensed out; consistent mass. SI units.
#include <vector>

#include "assembly/cell_assembly.hpp"
#include "core/types.hpp"
#include "model/solid_mesh.hpp"

namespace hygear {

struct PlaneStressMaterial {
  double youngs_modulus = 0;  ///< [Pa]
  double poisson_ratio = 0;   ///< [-]
  double density = 0;         ///< [kg/m^3]
  double thickness = 0;       ///< out of plane (the face width) [m]
};

using Mat8 = Eigen::Matrix<double, 8, 8>;

struct QuadMatrices {
  Mat8 K, M;  ///< DOFs (x1, y1, x2, y2, x3, y3, x4, y4), nodes counter-clockwise
};

/// The element of corners x (x-y coordinates, counter-clockwise) [m].
QuadMatrices plane_stress_quad(const Eigen::Matrix<double, 4, 2>& x,
                               const PlaneStressMaterial& material);

/// Strain and stress at the element's centre for its corner displacements u (x1, y1, ...): the
/// bilinear part alone, the incompatible modes' derivatives vanishing there.
struct PlaneStressPoint {
  Eigen::Vector3d strain;  ///< eps_xx, eps_yy, gamma_xy [-]
  Eigen::Vector3d stress;  ///< sigma_xx, sigma_yy, tau_xy [Pa]
};
PlaneStressPoint plane_stress_centre(const Eigen::Matrix<double, 4, 2>& x,
                                     const PlaneStressMaterial& material,
                                     const Eigen::Matrix<double, 8, 1>& u);

/// K and M of the given cells of a 2-D mesh (4-node quadrangles; others are refused with
/// std::invalid_argument naming the cell).
SolidMatrices plane_stress_matrices(const SolidMesh& mesh, const std::vector<int>& cells,
                                    const PlaneStressMaterial& material);

}  // namespace hygear
