#pragma once
// An element's contribution to the global matrices over a few DOFs. Meshes, bearings, shafts
// and inertial terms all reduce to this; modal strain energies are computed per element.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hygear {

/// Ring: a beam element of an FE ring; RingSupport: a rim support or the foundation's share
/// over one element; Housing: the housing superelement.
enum class ElementKind { Mesh, Bearing, Shaft, Inertial, Ring, RingSupport, Housing };
const char* element_kind_name(ElementKind kind);

struct Element {
  ElementKind kind = ElementKind::Mesh;
  int source = -1;  ///< index into model.meshes / bearings / shafts / bodies
  std::string name;
  std::vector<int> dofs;  ///< global DOFs
  Mat k;                  ///< stiffness over dofs
  Mat c;                  ///< damping over dofs (may be empty)
  Mat m;                  ///< mass over dofs (may be empty; shaft lumped mass)
  /// A mesh on an FE ring: the ring element under its contact (selects the pattern slots).
  int ring_element = -1;
};

}  // namespace hygear
