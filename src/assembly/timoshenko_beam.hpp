#pragma once
// Two-node Timoshenko beam along +z (12 x 12), node DOFs (x, y, z, rx, ry, rz).
// Bending in x-z uses (x, ry) with slope dx/dz = ry; bending in y-z uses (y, rx) with
// dy/dz = -rx. Shear parameter phi = 12 E I / (kappa G A L^2), kappa of a hollow circle
// 6(1+nu)(1+m^2)^2 / ((7+6nu)(1+m^2)^2 + (20+12nu)m^2), m = d_i / d_o (Cowper 1966, Table 1;
// the solid circle's 6(1+nu)/(7+6nu) at m = 0).
// Przemieniecki, Theory of Matrix Structural Analysis (1968), eq 5.116.
#include "core/types.hpp"
#include "model/shaft.hpp"

namespace hygear {

using Mat12 = Eigen::Matrix<double, 12, 12>;

Mat12 timoshenko_beam_stiffness(const BeamSection& section);
/// The beam's mass rho A L [kg].
double beam_mass(const BeamSection& section);
/// Lumped mass: half the shaft's mass and inertias at each node.
Mat12 lumped_beam_mass(const BeamSection& section);

}  // namespace hygear
