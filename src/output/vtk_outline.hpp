#pragma once
// Drawing shapes of the VTK scene (doc/paraview.md): a body's outline in its own plane and its
// extrusion into a closed surface across the face width. Pictures, not tooth profiles.
#include <vector>

#include "core/types.hpp"

namespace hygear::output {

struct BodyShape;

/// Outline of a body about its centre, before its rotation, counter-clockwise: a gear is 4
/// points per tooth (root, tip, tip, root; tooth 0 on the x axis), an internal gear a keyhole
/// polygon (an outer rim, a hair-wide radial slit in to its teeth, the teeth clockwise), a body
/// without teeth a 48-point disc.
std::vector<Eigen::Vector2d> body_outline(const BodyShape& s);

/// Cells of an outline of n points extruded into a closed surface over points 0..n-1 (bottom
/// face) and n..2n-1 (top face): the bottom polygon (clockwise seen from +z: outward), the top
/// polygon, then the side as one triangle strip (t_0, b_0, t_1, b_1, ..., t_0, b_0: its first
/// triangle outward, as VTK orients a strip's triangles alternately). Every edge of the
/// triangulated side and the faces is shared by exactly two of them. Point indices start at
/// first. (A strip rather than n quadrangles: the file of a step holds 3 cells a body, not n + 2.)
std::vector<std::vector<long long>> extrusion_cells(long long n, long long first);

}  // namespace hygear::output
