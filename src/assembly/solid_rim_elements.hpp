#pragma once
// The plane-stress or 3-D rim of an FE ring (model/solid_rim.hpp) as elements of the global
// model and its side of a moving ring-planet mesh (doc/theory.md §14, "Solid rims").
//
// Elements: one QM6 quadrilateral (plane_stress.hpp, thickness the face width) or one
// incompatible-mode hexahedron (solid_hex.hpp) per cell of the `rim` group; a discrete support
// k (angle theta_k) acts on the nodes of the `supports` group nearest theta_k, its radial,
// tangential (and, 3-D, axial) springs and dampers shared by the nodes' shares of the group
// (consistent weights of a uniform traction); the foundation acts on the `outer` group, per
// unit length of circumference.
//
// Contact: a planet at angle theta meshes on the flanks facing the mesh normal n (the side
// s = sign(n . e_theta)), at the pitch point c = r_P e_r(theta) (z = 0, the mid-plane). Each
// flank patch moves at c as the weighted rigid-body fit of its nodes (consistent weights w_i of
// a uniform flank load, centre x_f = sum w_i x_i, r_i = x_i - x_f):
//   d_f(c) = sum w_i u_i + omega_f x (c - x_f),  omega_f = J^-1 sum w_i r_i x u_i,
// J = sum w_i (|r_i|^2 I - r_i r_i^T) in 3-D; in 2-D omega_f = z sum w_i (z x r_i) . u_i / J_zz.
// Exact for a rigid rim (a very stiff rim reproduces the rigid ring). In 3-D the patch's
// rotation also gives the twist row of the contact line, h . q = omega_f . (z x n)
// (mesh_coupling.hpp). With the patches of that side sorted by angle,
// theta_j <= theta < theta_{j+1}, the contact is shared between the two,
//   delta_ring = n . [(1 - s) d_j(c) + s d_{j+1}(c)],  s = 3 t^2 - 2 t^3,
//   t = (theta - theta_j) / (theta_{j+1} - theta_j),
// so the mesh force spreads over the two flanks nearest the contact, never one node, and the
// row is C1 in theta (smoothstep).
#include <string>
#include <vector>

#include "assembly/element.hpp"
#include "model/ring_fe.hpp"

namespace hygear {

/// Appends the rim's elements (K, M and the supports' C) over the ring's block of global DOFs
/// starting at first; names are body + ".cNNNNN" (cell tag), ".supportK", ".foundation".
void add_solid_rim_elements(const FlexibleRing& ring, int ring_index, int first,
                            const std::string& body, std::vector<Element>& out);

/// Entries a contact on the rim takes: 2 (3-D: 3) DOFs for every node of the largest pair of
/// adjacent flank patches (the row is padded with zero entries).
int solid_contact_size(const SolidRim& rim);

/// The ring's part of a contact at angle theta (pitch point at pitch_radius [m]) along the
/// mesh normal n (fixed frame; a plane-stress rim uses its in-plane part): writes size global
/// DOFs (block start first), their coefficients g and, when h is not null, the twist row (zero
/// on a plane-stress rim), and returns the pair's index (the lower patch, sides numbered apart):
/// constant while the contact stays between the same two flanks. No allocation.
int solid_contact_row(const SolidRim& rim, double theta, double pitch_radius, const Vec3& n,
                      int first, int size, int* dofs, double* g, double* h);

/// Every pair of adjacent flank patches as global DOFs (for the matrix pattern).
std::vector<std::vector<int>> solid_contact_blocks(const SolidRim& rim, int first);

}  // namespace hygear
