#pragma once
// Excitation orders of the train: the frequencies, proportional to the input speed, at which it
// drives the structure: every mesh's tooth-passing frequency and its harmonics, and every
// shaft's rotation (1x). Meshes (and bodies) that run at the same frequency form one order: the
// sun-planet and ring-planet meshes of a stage are its "planet meshes". For resonance views
// (Campbell diagram, modes near a mesh harmonic at the case's speed; doc/campbell.md).
#include <string>
#include <vector>

#include "analyses/gear_system.hpp"
#include "modal/mode_classification.hpp"

namespace hygear {

struct ExcitationOrder {
  std::string name;                  ///< e.g. "stage1 planet meshes", "h1-h2", "carrier"
  std::string kind;                  ///< "mesh" (tooth passing) or "rotation" (1x a shaft)
  int harmonic = 1;                  ///< multiple of the base frequency
  double hz_per_rpm = 0;             ///< frequency [Hz] per input speed [rpm]
  std::vector<std::string> sources;  ///< the meshes, or the bodies turning at this speed
  /// Mode types a planet-mesh harmonic can excite with equally spaced, phased planets (Parker
  /// 2000, J. Sound Vib. 236:561): l z_s = 0 (mod N) rotational, = +-1 translational, else
  /// planet modes. Empty: no such rule (parallel meshes, rotations, unequal spacing).
  std::vector<std::string> excitable_types;
  int stage = -1;  ///< the planetary stage of planet meshes, -1 for others
  /// The phase-residue class r in 0..N/2 of the nodal diameters n this planet-mesh harmonic
  /// excites, n = +-r (mod N) (phasing_residue); -1 where no phasing rule applies.
  int residue = -1;

  double frequency_hz(double input_rpm) const { return harmonic * hz_per_rpm * input_rpm; }
  std::string label() const;  ///< "h1-h2 mesh x2", "carrier rotation x1"
  /// False when the phasing rule above rules out a mode of this type.
  bool can_excite(const std::string& mode_type) const;
};

/// The folded residue of n modulo N: the r in 0..N/2 with n = +-r (mod N). Nodal diameters
/// (circumferential harmonics) n and n' belong to one class of an N-fold cyclic structure when
/// their residues agree.
int folded_residue(long n, int planets);

/// Planet phasing (Parker 2000, J. Sound Vib. 236:561; for an elastic ring Parker & Wu 2010,
/// J. Sound Vib. 329:2265): the l-th harmonic of N equally spaced planets' meshes, the phased
/// gear having z teeth, excites the nodal diameters n with l z +- n = 0 (mod N), i.e. the
/// residue class folded_residue(l z, N). z = z_s or z_r gives the same class, because the
/// assembly condition makes z_s + z_r a multiple of N (doc/campbell.md, "Interference diagram").
int phasing_residue(int harmonic, int teeth, int planets);

/// The residue classes of a mode type of the isolated-planetary classification (Lin & Parker
/// 1999; Parker 2000): rotational {0}, translational {1}, planet {2..N/2}; empty for ring,
/// other and anything else (no class implied by the type).
std::vector<int> type_residues(const std::string& mode_type, int planets);

/// Mesh orders with harmonics 1..mesh_harmonics, then the rotations (1x). Empty without
/// kinematics (no input body, or a train that does not move as one mechanism).
std::vector<ExcitationOrder> excitation_orders(const GearSystem& system, int mesh_harmonics = 3);

/// A mode group within `tolerance` (relative) of a mesh harmonic at input_rpm.
struct NearResonance {
  const ModeGroup* mode = nullptr;
  const ExcitationOrder* order = nullptr;
  double excitation_hz = 0;
  double separation = 0;  ///< (f_mode - f_excitation) / f_excitation
};

/// Every (mode group, mesh order) pair closer than tolerance, nearest first; rigid-body modes
/// (0 Hz) and rotation orders are left out.
std::vector<NearResonance> near_resonances(const std::vector<ModeGroup>& modes,
                                           const std::vector<ExcitationOrder>& orders,
                                           double input_rpm, double tolerance = 0.05);

}  // namespace hygear
