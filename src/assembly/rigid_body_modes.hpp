#pragma once
// The six rigid-body motions of the whole model as DOF vectors: translations t = e_x, e_y, e_z
// and rotations omega = e_x, e_y, e_z about the origin, u(p) = t + omega x p at every point p.
// Algebraic multigrid for elasticity needs them as the near-null space of K (Vanek, Mandel &
// Brezina, Computing 56, 1996: smoothed aggregation reproduces these modes on coarse grids);
// linsolve's PETSc backend hands them to GAMG. Rigid bodies: their translations and rotations;
// FE rings: a solid rim's node motions, a beam rim's (w, u, psi) in the node's polar frame;
// modal coordinates (reduced rings, the housing's inner modes) get 0.
#include "core/types.hpp"
#include "model/dof_map.hpp"
#include "model/model.hpp"

namespace hygear {

/// n x 6 matrix (columns: tx, ty, tz, rx, ry, rz); columns that are zero for this DOF set
/// (e.g. tz of a planar model) are dropped, so the result has 3 columns for a planar model.
Mat rigid_body_modes(const Model& model, const DofMap& dofs);

/// 3 when the model's unknowns group into (x, y, z) triples node by node (a 3-D solid rim whose
/// block starts at a multiple of 3, and the total a multiple of 3), else 1: the block size that
/// lets multigrid aggregate nodes rather than single unknowns.
int node_block_size(const Model& model, const DofMap& dofs);

}  // namespace hygear
