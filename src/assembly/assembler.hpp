#pragma once
// Assembly of the global M, C, K on one sparsity pattern, built once from the element
// connectivity and shared by all three matrices (and by every later re-assembly: meshes turn
// with the carrier and change stiffness in time, but never change the pattern, and explicit
// zeros are kept).
#include <vector>

#include "assembly/element.hpp"
#include "assembly/mesh_coupling.hpp"

namespace hygear {

/// mesh_factor of a separated mesh: a residual share of its stiffness, so that a planet that
/// loses both contacts does not make K singular (it transmits ~1e-9 of a loaded mesh's force,
/// and analyses report a separated mesh's force as exactly 0).
constexpr double kSeparatedMeshFactor = 1e-9;

class Assembler {
 public:
  Assembler(const Model& model, const DofMap& dofs);

  const Model& model() const { return model_; }
  const DofMap& dofs() const { return dofs_; }

  /// Constant mass matrix: body masses and inertias (local axes) plus lumped shaft mass.
  const SpMat& mass() const { return mass_; }

  /// Line-of-action couplings of every mesh at a configuration.
  std::vector<MeshCoupling> mesh_couplings(const Configuration& config) const;

  /// Every element at a configuration. mesh_factor (empty = all 1) scales each mesh's
  /// stiffness and damping: 1 in contact, ~0 separated, or k(t)/k_m for time-varying stiffness.
  std::vector<Element> elements(const Configuration& config,
                                const std::vector<double>& mesh_factor = {}) const;

  /// One element of elements(config), by its position in that list (meshes, bearings, shafts,
  /// carrier-frame terms, per FE ring its beam elements, supports and foundation shares, then
  /// the housing superelement),
  /// without building the others.
  Element element(int index, const Configuration& config) const;

  /// Scatters elements (as returned by elements()) onto the pattern. C may be null.
  void assemble(const std::vector<Element>& elements, SpMat& K, SpMat* C) const;

  /// The fixed pattern (every structural entry, values zero) shared by K, C and mass_on_pattern().
  const SpMat& pattern() const { return pattern_; }
  /// The mass matrix with the pattern's structure (explicit zeros kept).
  SpMat mass_on_pattern() const;
  /// Positions in the pattern's value array of element `index`'s (dofs x dofs) block,
  /// column-major: slots(e)[j * d + i] for row dofs[i], column dofs[j].
  /// A mesh on an FE ring: the slots of its block at the initial contact (see mesh_slots).
  const std::vector<int>& slots(int index) const { return slots_[index]; }
  /// Slots of a mesh's block for its coupling at any instant: on an FE ring they depend on the
  /// element under the contact (the pattern holds every ring DOF's entries with the mesh's
  /// rigid-body DOFs). The reference stays valid until the next call for the same mesh.
  const std::vector<int>& mesh_slots(int mesh, const MeshCoupling& coupling) const;

  /// Effective mass of a mesh coordinate: m_eq = 1 / (g^T M^-1 g).
  double mesh_effective_mass(const MeshCoupling& coupling) const;
  /// Mean mesh damping [N s/m]: the given value, or c = 2 zeta sqrt(k_m m_eq).
  double mesh_damping(int mesh, const MeshCoupling& coupling) const;

  /// Stiffness of a mesh along g [N/m]: k_m factor, in series with an FE ring's bubble.
  double mesh_stiffness(int mesh, const MeshCoupling& coupling, double factor = 1.0) const;

  /// Resolved flank of a mesh (model value, or +1 when it is left to auto).
  int flank(int mesh) const;

  /// The mesh's element (stiffness k (g g^T + b^2/12 h h^T) factor, damping) for its coupling.
  Element mesh_element(int mesh, const MeshCoupling& mc, double factor) const;

 private:
  Element bearing_element(int bearing, const Configuration& config) const;
  Element shaft_element(int shaft, const Configuration& config) const;
  void add_carrier_frame_terms(const Configuration& config, std::vector<Element>& out) const;
  /// Beam elements, supports and foundation shares of every FE ring (constant).
  void add_ring_elements(std::vector<Element>& out) const;
  /// The housing superelement's M, K, C as one (constant) element.
  void add_housing_element(std::vector<Element>& out) const;
  int inertial_count() const;
  /// Slot positions of a (dofs x dofs) block in the pattern.
  std::vector<int> block_slots(const std::vector<int>& dofs) const;
  void build_pattern();

  const Model& model_;
  const DofMap& dofs_;
  SpMat pattern_;  ///< all structural entries, values zero
  SpMat mass_;
  std::vector<Element> ring_elements_;   ///< the FE rings' and the housing's (constant) elements
  std::vector<std::vector<int>> slots_;  ///< per element: value index of each (i, j)
  /// Slots of a mesh on an FE ring over dofs (its coupling at ring_element), cached per mesh.
  const std::vector<int>& ring_block_slots(int mesh, int ring_element,
                                           const std::vector<int>& dofs) const;
  /// per mesh: the slots of its block at the ring element last asked for (mutable cache: a
  /// moving contact changes element rarely; one Assembler serves one thread)
  mutable std::vector<std::vector<int>> ring_slots_;
  mutable std::vector<int> ring_slots_element_;
};

}  // namespace hygear
