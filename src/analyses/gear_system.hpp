#pragma once
// A model made ready for analysis: DOF numbering, assembler, nominal kinematics, carrier
// speeds and loaded flanks. Static, modal and (later) transient analyses share one GearSystem,
// so they all see the same flanks: meshes left to "auto" take the flank that the loads press
// (from an error-free linear static solution) as soon as the system is built.
#include <memory>

#include "assembly/assembler.hpp"
#include "model/dof_map.hpp"

namespace hygear {

class GearSystem {
 public:
  /// resolve_flanks = false keeps "auto" meshes on the positive flank (used by the probe).
  explicit GearSystem(Model model, bool resolve_flanks = true);
  GearSystem(const GearSystem&) = delete;
  GearSystem& operator=(const GearSystem&) = delete;

  const Model& model() const { return model_; }
  const DofMap& dofs() const { return *dofs_; }
  const Assembler& assembler() const { return *assembler_; }

  /// True when the loads name an input body and the train moves as one mechanism.
  bool has_kinematics() const { return kinematics_.size() > 0; }
  /// The weight of the model under loads.gravity: f = M u_g, u_g the DOFs of a uniform
  /// translation by g (planets' in their carrier frame at config; the housing's interface
  /// translations, its internal coordinates 0: a Craig-Bampton basis holds the rigid motions).
  /// FE ring DOFs get none (their weight goes through their supports). Zero without gravity.
  Vec gravity_load(const Configuration& config) const;
  /// Rigid motion per unit input rotation (K v = 0, v[input.rz] = 1) [per rad].
  const Vec& kinematics() const { return kinematics_; }
  /// Nominal rotation of every body for an input rotation [rad] (zeros without kinematics).
  std::vector<double> body_rotations(double input_angle) const;
  /// Configuration when the first stage's carrier has turned by carrier_angle [rad].
  Configuration configuration_at(double carrier_angle) const;
  /// The same into c (sized for the model's stages; no allocation).
  void configuration_at(double carrier_angle, Configuration& c) const;

  /// DOF of a body's rotation about its axis, or -1.
  int rotation_dof(int body) const { return dofs_->index(body, Axis::RZ); }

 private:
  void compute_kinematics();
  /// InputError when an FE ring turns with the train.
  void check_fe_rings_held() const;
  void resolve_loaded_flanks();

  Model model_;
  std::unique_ptr<DofMap> dofs_;
  std::unique_ptr<Assembler> assembler_;
  Vec kinematics_;
};

/// Names the DOFs taking part in the null space of K (the "free" components), for messages.
std::string describe_null_space(const SpMat& K, const DofMap& dofs);

}  // namespace hygear
