#pragma once
// A housing superelement: M, K (and optionally C) over its own coordinates, as produced by an
// FE code's reduction (Craig-Bampton, Guyan; meshes/make_housing.py, doc/housing.md), and the
// interface map naming, for some of its rows, the bearing and the direction (gearbox frame)
// that the row is the seat motion of. Those bearings' springs in those directions act between
// the shaft and the housing instead of the ground; every other row is an internal coordinate.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "model/dof.hpp"

namespace hygear {

struct HousingInterface {
  int row = -1;  ///< 0-based row of the superelement's matrices
  int bearing = -1;
  Axis direction = Axis::X;
};

struct Housing {
  int body = -1;  ///< the body that stands for it (named "housing"; its DOFs are the rows)
  std::string stiffness_file, mass_file, damping_file, interface_file;
  Mat stiffness, mass, damping;  ///< dense (superelements are small), damping may be empty
  std::vector<HousingInterface> interface;
  /// Row of the seat motion of bearing b in direction a, or -1 (that spring goes to ground).
  int row(int bearing, Axis a) const {
    for (const HousingInterface& i : interface)
      if (i.bearing == bearing && i.direction == a) return i.row;
    return -1;
  }
  int size() const { return static_cast<int>(stiffness.rows()); }
};

}  // namespace hygear
