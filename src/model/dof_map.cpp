#include "model/dof_map.hpp"

#include <algorithm>
#include <cstdio>

namespace hygear {

namespace {
bool in_plane(Axis a) {
  return a == Axis::X || a == Axis::Y || a == Axis::RZ;
}
}  // namespace

bool DofMap::carries(const Body& body, Axis a) const {
  const bool in_set = std::find(axes_.begin(), axes_.end(), a) != axes_.end();
  if (in_set || body.role != BodyRole::ShaftNode) return in_set;
  // An FE shaft's own nodes bend: slopes rx, ry wherever their plane's translation is a DOF.
  const auto has = [&](Axis t) { return std::find(axes_.begin(), axes_.end(), t) != axes_.end(); };
  return (a == Axis::RX && has(Axis::Y)) || (a == Axis::RY && has(Axis::X));
}

DofMap::DofMap(const Model& model) : axes_(active_axes(model.dof_set)) {
  index_.assign(model.bodies.size() * 6, -1);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    body_names_.push_back(model.bodies[b].name);
    if (model.bodies[b].fixed) continue;
    const int r = model.flexible_ring_of(static_cast<int>(b));
    const bool flexible = r >= 0, solid_3d = flexible && model.flexible_rings[r].is_3d();
    if (model.bodies[b].role == BodyRole::Housing) continue;  // its DOFs: the superelement's
    for (int k = 0; k < 6; ++k) {
      const Axis a = static_cast<Axis>(k);
      if (!carries(model.bodies[b], a)) continue;
      if (solid_3d || (flexible && in_plane(a))) continue;
      index_[b * 6 + static_cast<int>(a)] = size();
      body_of_.push_back(static_cast<int>(b));
      axis_of_.push_back(a);
    }
  }
  lumped_ = size();
  ring_of_.assign(size(), -1);
  for (std::size_t r = 0; r < model.flexible_rings.size(); ++r) {
    const FlexibleRing& ring = model.flexible_rings[r];
    ring_first_.push_back(size());
    reduced_.push_back(ring.reduced());
    solid_.push_back(ring.is_solid() ? ring.solid->dimension() : 0);
    for (int i = 0; i < ring.dof_count(); ++i) {
      static const Axis polar[3] = {Axis::X, Axis::Y, Axis::RZ};
      static const Axis cartesian[3] = {Axis::X, Axis::Y, Axis::Z};
      body_of_.push_back(ring.body);
      axis_of_.push_back(ring.reduced()    ? Axis::X
                         : ring.is_3d()    ? cartesian[i % 3]
                         : ring.is_solid() ? polar[i % 2]
                                           : polar[i % 3]);
      ring_of_.push_back(static_cast<int>(r));
    }
  }
  if (model.housing) {
    const Housing& h = *model.housing;
    housing_first_ = size();
    housing_names_.assign(h.size(), "");
    std::vector<Axis> axis(h.size(), Axis::X);
    for (const HousingInterface& i : h.interface) {
      housing_names_[i.row] = model.bearings[i.bearing].name + "." + axis_name(i.direction);
      axis[i.row] = i.direction;
    }
    for (int i = 0; i < h.size(); ++i) {
      if (housing_names_[i].empty()) {
        char q[16];
        std::snprintf(q, sizeof q, "q%03d", i + 1);
        housing_names_[i] = q;
      }
      body_of_.push_back(h.body);
      axis_of_.push_back(axis[i]);
      ring_of_.push_back(-1);
    }
  }
}

int DofMap::index(int body, Axis axis) const {
  if (body < 0) return -1;
  return index_[static_cast<std::size_t>(body) * 6 + static_cast<int>(axis)];
}

std::string DofMap::label(int dof) const {
  return body_names_[body_of_[dof]] + "." + coordinate(dof);
}

std::string DofMap::coordinate(int dof) const {
  if (housing_first_ >= 0 && dof >= housing_first_) return housing_names_[dof - housing_first_];
  const int r = ring_of_[dof];
  if (r < 0) return axis_name(axis_of_[dof]);
  const int local = dof - ring_first_[r];
  char node[16];
  if (reduced_[r]) {
    std::snprintf(node, sizeof node, "mode%03d", local + 1);
    return node;
  }
  if (const int d = solid_[r]) {  // a plane-stress or 3-D rim: x, y (, z) of mesh node n
    std::snprintf(node, sizeof node, "n%05d.", local / d);
    static const char* names[] = {"x", "y", "z"};
    return node + std::string(names[local % d]);
  }
  std::snprintf(node, sizeof node, "n%03d.", local / 3);
  static const char* names[] = {"w", "u", "psi"};
  return node + std::string(names[local % 3]);
}

bool DofMap::is_rotation(int dof) const {
  // (A housing's internal coordinates have axis X: not rotations.)
  if (ring_of_[dof] >= 0 && reduced_[ring_of_[dof]]) return false;
  const Axis a = axis_of_[dof];
  return a == Axis::RX || a == Axis::RY || a == Axis::RZ;
}

}  // namespace hygear
