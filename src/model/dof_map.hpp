#pragma once
// Global numbering of the model's degrees of freedom: body by body, axes in DofSet order, then
// the nodes of every FE ring (3 per node: w radial, u tangential, psi rotation; ring_fe.hpp).
// Fixed (grounded) bodies carry none; a body with an FE ring keeps only its out-of-plane axes
// (z, rx, ry), its in-plane motion being the ring's; with a 3-D solid rim it keeps none. The
// nodes of FE shafts are bodies (model/shaft.hpp), each with its axes in axis order.
#include <string>
#include <vector>

#include "model/model.hpp"

namespace hygear {

class DofMap {
 public:
  explicit DofMap(const Model& model);

  int size() const { return static_cast<int>(body_of_.size()); }
  /// Global index of (body, axis), or -1 when the axis is not active or the body is fixed.
  int index(int body, Axis axis) const;
  /// For an FE ring DOF: its body; axis_of gives X, Y, RZ for w, u, psi (the node's polar
  /// frame, as a planet's x, y are its carrier frame).
  int body_of(int dof) const { return body_of_[dof]; }
  Axis axis_of(int dof) const { return axis_of_[dof]; }
  /// The DOF set's axes (a shaft node may carry rx, ry beyond them: see carries()).
  const std::vector<Axis>& axes() const { return axes_; }
  /// Whether a (non-fixed, rigid) body of this role carries axis a: the DOF set's axes, and
  /// for an FE shaft's node (BodyRole::ShaftNode) also the slopes rx, ry of its bending planes.
  bool carries(const Body& body, Axis a) const;
  /// "sun.x", "planet2.rz", "ring.n012.w", ...
  std::string label(int dof) const;
  /// The coordinate's name within its body: "x", "rz", "n012.w", ...
  std::string coordinate(int dof) const;
  /// A rotation [rad] rather than a displacement [m].
  bool is_rotation(int dof) const;

  /// First DOF of FE ring r (index into model.flexible_rings); node j's are first + 3 j + 0..2,
  /// or for a reduced ring its modal coordinates first + 0 .. m - 1 [sqrt(kg) m].
  int ring_first(int ring) const { return ring_first_[ring]; }
  /// FE ring of a DOF, or -1 for a rigid body's DOF.
  int ring_of(int dof) const { return ring_of_[dof]; }
  /// Number of rigid-body DOFs (they come first).
  int lumped_size() const { return lumped_; }
  /// First DOF of the housing superelement (its rows in order, after the FE rings), or -1.
  /// Labels: housing.<bearing>.<direction> for interface rows, housing.q001, ... otherwise.
  int housing_first() const { return housing_first_; }

 private:
  std::vector<Axis> axes_;
  std::vector<std::string> body_names_;
  std::vector<int> index_;  ///< body * 6 + axis -> global DOF or -1
  std::vector<int> body_of_;
  std::vector<Axis> axis_of_;
  std::vector<int> ring_first_, ring_of_;
  std::vector<bool> reduced_;  ///< per ring: modal coordinates (named mode001, ...)
  std::vector<int> solid_;     ///< per ring: 2 plane stress (x, y), 3 solid (x, y, z), 0 beam
  int lumped_ = 0;
  int housing_first_ = -1;
  std::vector<std::string> housing_names_;
};

}  // namespace hygear
